// arges/draw/segmentation_svg.hpp: a picture of a segmentation that needs no 3D viewer.
//
// Two orthographic views side by side (draw/orthographic_svg.hpp), faces coloured by part,
// salient points drawn as dots (representatives larger, ringed), partitioning boundaries as
// polylines. The part colours are the ones `part_colour` gives, shared with the PLY writer
// (draw/ply.hpp).
#pragma once

#include <cstdio>
#include <ostream>
#include <string>

#include "arges/draw/orthographic_svg.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges {

struct svg_options {
  int view_size = 480;          // pixels per view (square)
  bool draw_salient = true;
  bool draw_boundaries = true;  // the contours before refinement
  std::string title;            // drawn above the views when not empty
};

/// Text for SVG and HTML: <, > and & escaped.
inline std::string xml_text(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

/// Writes the SVG picture of `s` on `t` to `out`.
inline void write_segmentation_svg(std::ostream& out, const topology& t, const segmentation& s,
                                   const svg_options& opt = {}) {
  const int size = opt.view_size, top = opt.title.empty() ? 0 : 24;
  const orthographic_views views(t.bounding_box, size, 2, 0, top);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                "viewBox=\"0 0 %d %d\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                views.width(), size + top, views.width(), size + top);
  out << buf;
  if (!opt.title.empty())
    out << "<text x=\"10\" y=\"18\" font-family=\"sans-serif\" font-size=\"14\">"
        << xml_text(opt.title) << "</text>\n";
  const picture_mesh m = picture_mesh::of(t, s.labels);
  for (int v = 0; v < views.count(); ++v) {
    views.draw_faces(out, m, segmentation_style, v);
    if (opt.draw_boundaries)
      for (const auto& bd : s.boundaries) {
        if (!bd.valid) continue;
        out << "<polygon fill=\"none\" stroke=\"#1030ff\" stroke-width=\"1.5\" points=\"";
        for (const auto& p : bd.contour.points) {
          const auto x = views.project(v, p);
          std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x[0], x[1]);
          out << buf;
        }
        out << "\"/>\n";
      }
    if (opt.draw_salient) {
      for (index_t p : s.salient.points) {
        const auto x = views.project(v, t.positions[p]);
        std::snprintf(buf, sizeof buf,
                      "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" fill=\"black\"/>\n", x[0], x[1]);
        out << buf;
      }
      for (index_t p : s.salient.representatives) {
        const auto x = views.project(v, t.positions[p]);
        std::snprintf(buf, sizeof buf,
                      "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"yellow\" "
                      "stroke=\"black\"/>\n",
                      x[0], x[1]);
        out << buf;
      }
    }
  }
  out << "</svg>\n";
}

}  // namespace arges
