// arges/draw/correspondence_svg.hpp: a picture of why two objects match: both side by side,
// each pair of corresponding parts in one colour (matching/correspondence.hpp), the parts matched
// to a delete node hatched grey.
//
// The colours follow the first object's part labels (its part i in `part_colour(i)`), so the
// first object looks as in its segmentation picture, and each part of the second takes the
// colour of the part of the first it received most weight from (a solver may split a part's
// weight where optima tie). The cores always correspond and keep the core's grey.
#pragma once

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "arges/draw/orthographic_svg.hpp"
#include "arges/draw/segmentation_svg.hpp"
#include "arges/matching/correspondence.hpp"

namespace arges {

/// The grey of a part without a counterpart (drawn hatched).
inline constexpr std::array<int, 3> unmatched_grey = {150, 150, 150};

/// The part styles of both objects of the match `c` between graphs of `a_parts` and `b_parts`
/// nodes (see the header comment).
inline std::pair<std::vector<part_style>, std::vector<part_style>> match_styles(
    const correspondence& c, std::size_t a_parts, std::size_t b_parts) {
  std::vector<part_style> a(a_parts, {unmatched_grey, true}), b(b_parts, {unmatched_grey, true});
  std::vector<double> a_best(a_parts, 0), b_best(b_parts, 0);
  for (const part_pair& p : c.matched) {
    const auto i = static_cast<std::size_t>(p.a), j = static_cast<std::size_t>(p.b);
    if (i >= a_parts || j >= b_parts) continue;
    const part_style s{part_colour(static_cast<int>(i)), false};
    if (p.flow > a_best[i]) a_best[i] = p.flow, a[i] = s;
    if (p.flow > b_best[j]) b_best[j] = p.flow, b[j] = s;
  }
  return {std::move(a), std::move(b)};
}

struct match_svg_options {
  int view_size = 360;  // pixels per view
  int views = 2;        // per object: 1 or 2
  std::string title_a, title_b;
};

/// Writes the picture of the match `c` between the meshes `a` and `b` (face labels = node
/// indices of the graphs matched): both objects side by side, the pairs listed below with
/// their ground distance and share of the distance.
inline void write_match_svg(std::ostream& out, const picture_mesh& a, const picture_mesh& b,
                            std::size_t a_parts, std::size_t b_parts, const correspondence& c,
                            const match_svg_options& opt = {}) {
  const auto styles = match_styles(c, a_parts, b_parts);
  const std::vector<part_style> &sa = styles.first, &sb = styles.second;
  const int size = opt.view_size, top = 28, gap = 20;
  const orthographic_views va(a.bounding_box(), size, opt.views, 0, top);
  const orthographic_views vb(b.bounding_box(), size, opt.views, va.width() + gap, top);
  const int width = va.width() + gap + vb.width();
  const int rows = static_cast<int>(c.matched.size() + c.deleted.size());
  const int legend_top = top + size + 16, height = legend_top + 18 * (rows + 1) + 10;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height
      << "\" font-family=\"sans-serif\" font-size=\"13\">\n<defs>" << hatch_pattern("match-hatch")
      << "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"18\">" << xml_text(opt.title_a) << "</text>\n<text x=\""
      << va.width() + gap + 10 << "\" y=\"18\">" << xml_text(opt.title_b) << "</text>\n";
  const auto style_in = [](const std::vector<part_style>& s) {
    return [&s](int label) {
      const auto i = static_cast<std::size_t>(label);
      return i < s.size() ? s[i] : part_style{unmatched_grey, true};
    };
  };
  va.draw(out, a, style_in(sa), "match-hatch");
  vb.draw(out, b, style_in(sb), "match-hatch");
  // Columns: the pair, its ground distance, its share of the distance.
  const auto columns = [&](int y, const std::string& pair, const std::string& cost,
                           const std::string& share, const char* weight) {
    out << "<text y=\"" << y << "\" font-weight=\"" << weight << "\"><tspan x=\"32\">"
        << pair << "</tspan><tspan x=\"200\">" << cost << "</tspan><tspan x=\"330\">" << share
        << "</tspan></text>\n";
  };
  char buf[64];
  std::snprintf(buf, sizeof buf, "share of %.4f", c.distance);
  columns(legend_top + 4, "A \xe2\x86\x92 B", "ground distance", buf, "bold");
  int y = legend_top + 22;
  const auto row = [&](const part_pair& p, const part_style& s) {
    out << "<rect x=\"10\" y=\"" << y - 11 << "\" width=\"14\" height=\"14\" fill=\""
        << css_colour(s.rgb) << "\" stroke=\"#333\" stroke-width=\"0.5\"/>";
    if (s.hatched)
      out << "<rect x=\"10\" y=\"" << y - 11
          << "\" width=\"14\" height=\"14\" fill=\"url(#match-hatch)\"/>";
    char cost[32], share[32];
    std::snprintf(cost, sizeof cost, "%.4f", p.cost);
    std::snprintf(share, sizeof share, "%.1f%%", 100 * p.share);
    columns(y, part_name(p.a, "(none)") + " \xe2\x86\x92 " + part_name(p.b, "(none)"), cost,
            share, "normal");
    y += 18;
  };
  for (const part_pair& p : c.matched) row(p, sa[static_cast<std::size_t>(p.a)]);
  for (const part_pair& p : c.deleted)
    row(p, p.a != part_pair::unmatched ? sa[static_cast<std::size_t>(p.a)]
                                       : sb[static_cast<std::size_t>(p.b)]);
  out << "</svg>\n";
}

}  // namespace arges
