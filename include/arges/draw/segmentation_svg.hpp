// arges/draw/segmentation_svg.hpp: a picture of a segmentation that needs no 3D viewer.
//
// Two orthographic views side by side, along the shortest and along the middle axis of the
// bounding box (so an object lying along any axis shows its largest silhouettes),
// flat shaded (Lambert, light from the viewer), faces coloured by part, drawn back to front
// (painter's algorithm). Salient points are drawn as dots (representatives larger, ringed),
// partitioning boundaries as polylines. The part colours are the ones `part_colour` gives,
// shared with the PLY writer (draw/ply.hpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

#include "arges/mesh/topology.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges {

/// The colour of part `label` (0 = core: a light grey), as 8-bit RGB; distinct for the first
/// twelve protrusions, then repeating.
inline std::array<int, 3> part_colour(int label) {
  static constexpr std::array<std::array<int, 3>, 12> palette = {{
      {228, 26, 28}, {55, 126, 184}, {77, 175, 74}, {152, 78, 163}, {255, 127, 0}, {166, 86, 40},
      {247, 129, 191}, {23, 190, 207}, {188, 189, 34}, {31, 64, 122}, {140, 20, 60}, {0, 120, 90}}};
  if (label <= 0) return {205, 205, 200};
  return palette[static_cast<std::size_t>(label - 1) % palette.size()];
}

struct svg_options {
  int view_size = 480;          // pixels per view (square)
  bool draw_salient = true;
  bool draw_boundaries = true;  // the contours before refinement
  std::string title;            // drawn above the views when not empty
};

/// Writes the SVG picture of `s` on `t` to `out`.
inline void write_segmentation_svg(std::ostream& out, const topology& t, const segmentation& s,
                                   const svg_options& opt = {}) {
  const int size = opt.view_size, margin = 10, top = opt.title.empty() ? 0 : 24;
  const Eigen::Vector3d lo = t.bounding_box.min(), hi = t.bounding_box.max();
  const double extent = (hi - lo).maxCoeff();
  const double scale = (size - 2 * margin) / extent;
  const Eigen::Vector3d mid = (lo + hi) / 2;
  // View v: screen x, screen y (up) and depth (towards the viewer) axes.
  struct view {
    int u, w, depth;
    double depth_sign;
  };
  std::array<int, 3> axis = {0, 1, 2};  // by increasing extent
  std::sort(axis.begin(), axis.end(), [&](int a, int b) { return hi[a] - lo[a] < hi[b] - lo[b]; });
  const std::array<view, 2> views = {
      {{axis[1], axis[2], axis[0], 1.0}, {axis[0], axis[2], axis[1], -1.0}}};
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                "viewBox=\"0 0 %d %d\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                2 * size, size + top, 2 * size, size + top);
  out << buf;
  if (!opt.title.empty())
    out << "<text x=\"" << margin << "\" y=\"18\" font-family=\"sans-serif\" font-size=\"14\">"
        << opt.title << "</text>\n";
  for (std::size_t vi = 0; vi < views.size(); ++vi) {
    const view& v = views[vi];
    const double ox = static_cast<double>(vi) * size + size / 2.0, oy = top + size / 2.0;
    const auto project = [&](const Eigen::Vector3d& p) {
      const double sign = v.depth_sign;
      const double x = sign * (p[v.u] - mid[v.u]);
      return std::array<double, 2>{ox + scale * x, oy - scale * (p[v.w] - mid[v.w])};
    };
    const auto depth = [&](const Eigen::Vector3d& p) { return v.depth_sign * p[v.depth]; };
    std::vector<std::size_t> order;
    for (std::size_t f = 0; f < t.face_count(); ++f)
      if (v.depth_sign * t.face_normal(static_cast<index_t>(f))[v.depth] > 0)
        order.push_back(f);  // facing the viewer
    std::vector<double> key(t.face_count());
    for (std::size_t f : order) {
      const auto& q = t.faces[f];
      key[f] = depth(t.positions[q[0]] + t.positions[q[1]] + t.positions[q[2]]);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    out << "<g stroke-width=\"0.3\" stroke-linejoin=\"round\">\n";
    for (std::size_t f : order) {
      const auto& q = t.faces[f];
      const double shade = 0.35 + 0.65 * std::abs(t.face_normal(static_cast<index_t>(f))[v.depth]);
      const auto c = part_colour(s.labels.empty() ? 0 : s.labels[f]);
      const int r = static_cast<int>(c[0] * shade), g = static_cast<int>(c[1] * shade),
                b = static_cast<int>(c[2] * shade);
      const auto a = project(t.positions[q[0]]), bb = project(t.positions[q[1]]),
                 cc = project(t.positions[q[2]]);
      std::snprintf(buf, sizeof buf,
                    "<path d=\"M%.1f %.1fL%.1f %.1fL%.1f %.1fZ\" fill=\"#%02x%02x%02x\" "
                    "stroke=\"#%02x%02x%02x\"/>\n",
                    a[0], a[1], bb[0], bb[1], cc[0], cc[1], r, g, b, r, g, b);
      out << buf;
    }
    out << "</g>\n";
    if (opt.draw_boundaries)
      for (const auto& bd : s.boundaries) {
        if (!bd.valid) continue;
        out << "<polygon fill=\"none\" stroke=\"#1030ff\" stroke-width=\"1.5\" points=\"";
        for (const auto& p : bd.contour.points) {
          const auto x = project(p);
          std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x[0], x[1]);
          out << buf;
        }
        out << "\"/>\n";
      }
    if (opt.draw_salient) {
      for (index_t p : s.salient.points) {
        const auto x = project(t.positions[p]);
        std::snprintf(buf, sizeof buf,
                      "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.5\" fill=\"black\"/>\n", x[0], x[1]);
        out << buf;
      }
      for (index_t p : s.salient.representatives) {
        const auto x = project(t.positions[p]);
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
