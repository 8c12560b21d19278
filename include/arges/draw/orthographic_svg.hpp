// arges/draw/orthographic_svg.hpp: flat-shaded orthographic views of a mesh as SVG paths, the
// drawing under every picture of the tool (segment --svg, match --svg, the HTML pages).
//
// A view looks along one axis of the bounding box: the first along the shortest, the second
// along the middle one, so an object lying along any axis shows its largest silhouettes. The
// faces facing the viewer are drawn back to front (painter's algorithm), each in the colour of
// its part, shaded by Lambert's law with the light at the viewer. A part's style may be
// hatched (a part without a counterpart in a match): its faces get a pattern of diagonal
// lines over their colour. No topology is needed: a mesh simplified for a picture
// (draw/vertex_clustering.hpp) need not be a manifold.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "arges/mesh/topology.hpp"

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

/// How the faces of one part are drawn.
struct part_style {
  std::array<int, 3> rgb{205, 205, 200};
  bool hatched = false;
};

/// "#rrggbb".
inline std::string css_colour(const std::array<int, 3>& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0] & 255, c[1] & 255, c[2] & 255);
  return buf;
}

/// A mesh as a picture draws it: vertices, faces (counter-clockwise seen from outside) and a
/// part label per face (empty: every face is the core's).
struct picture_mesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<index_t, 3>> faces;
  std::vector<int> labels;

  /// The mesh of `t` with the face labels `labels` (one per face, or none).
  static picture_mesh of(const topology& t, std::span<const int> labels) {
    picture_mesh m;
    m.positions.assign(t.positions.begin(), t.positions.end());
    m.faces.assign(t.faces.begin(), t.faces.end());
    m.labels.assign(labels.begin(), labels.end());
    return m;
  }
  int label(std::size_t f) const { return labels.empty() ? 0 : labels[f]; }
  Eigen::AlignedBox3d bounding_box() const {
    Eigen::AlignedBox3d box;
    for (const auto& p : positions) box.extend(p);
    return box;
  }
  /// Unit normal of face f (zero for a degenerate face).
  Eigen::Vector3d normal(std::size_t f) const {
    const auto& q = faces[f];
    const Eigen::Vector3d n =
        (positions[q[1]] - positions[q[0]]).cross(positions[q[2]] - positions[q[0]]);
    const double len = n.norm();
    return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  }
};

/// The SVG <pattern> of diagonal lines called `id`, for hatched parts (put it in a <defs>).
inline std::string hatch_pattern(const std::string& id) {
  return "<pattern id=\"" + id +
         "\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
         "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"none\"/>"
         "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#404040\" stroke-width=\"1.6\"/>"
         "</pattern>";
}

/// Where the views of an object go: `views` (1 or 2) squares of `size` pixels side by side,
/// the first's top left corner at (x, y), the object's bounding box `box` fitted in each.
class orthographic_views {
 public:
  orthographic_views(const Eigen::AlignedBox3d& box, int size, int views, double x, double y)
      : size_(size), views_(std::clamp(views, 1, 2)), x_(x), y_(y), mid_(box.center()) {
    const Eigen::Vector3d extent = box.sizes();
    const double largest = std::max(extent.maxCoeff(), 1e-300);
    scale_ = (size - 2.0 * margin) / largest;
    std::array<int, 3> axis = {0, 1, 2};  // by increasing extent
    std::sort(axis.begin(), axis.end(), [&](int a, int b) { return extent[a] < extent[b]; });
    frames_ = {{{axis[1], axis[2], axis[0], 1.0}, {axis[0], axis[2], axis[1], -1.0}}};
  }

  int count() const { return views_; }
  int width() const { return views_ * size_; }

  /// The picture coordinates of `p` in view `v`.
  std::array<double, 2> project(int v, const Eigen::Vector3d& p) const {
    const frame& fr = frames_[static_cast<std::size_t>(v)];
    const double ox = x_ + v * size_ + size_ / 2.0, oy = y_ + size_ / 2.0;
    return {ox + scale_ * fr.sign * (p[fr.u] - mid_[fr.u]), oy - scale_ * (p[fr.w] - mid_[fr.w])};
  }

  /// Draws the faces of `m` that face the viewer in view `v`, back to front, faces of label l
  /// in `style(l)`; hatched ones get the pattern `hatch_id` (hatch_pattern) over their colour.
  void draw_faces(std::ostream& out, const picture_mesh& m,
                  const std::function<part_style(int)>& style, int v,
                  const std::string& hatch_id = "hatch") const {
    const frame& fr = frames_[static_cast<std::size_t>(v)];
    std::vector<std::size_t> order;
    std::vector<double> key(m.faces.size());
    std::vector<Eigen::Vector3d> normals(m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      normals[f] = m.normal(f);
      if (fr.sign * normals[f][fr.depth] <= 0) continue;  // facing away
      const auto& q = m.faces[f];
      key[f] = fr.sign * (m.positions[q[0]] + m.positions[q[1]] + m.positions[q[2]])[fr.depth];
      order.push_back(f);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    // Styles looked up once per label, not per face.
    std::vector<part_style> styles;
    const auto style_of = [&](int label) -> const part_style& {
      const auto i = static_cast<std::size_t>(std::max(label, 0));
      while (styles.size() <= i) styles.push_back(style(static_cast<int>(styles.size())));
      return styles[i];
    };
    char buf[256];
    out << "<g fill=\"currentColor\" stroke=\"currentColor\" stroke-width=\"0.3\" "
           "stroke-linejoin=\"round\">\n";
    for (const std::size_t f : order) {
      const auto& q = m.faces[f];
      const part_style& s = style_of(m.label(f));
      const double shade = 0.35 + 0.65 * std::abs(normals[f][fr.depth]);
      const std::array<int, 3> c = {static_cast<int>(s.rgb[0] * shade),
                                    static_cast<int>(s.rgb[1] * shade),
                                    static_cast<int>(s.rgb[2] * shade)};
      const auto a = project(v, m.positions[q[0]]), b = project(v, m.positions[q[1]]),
                 d = project(v, m.positions[q[2]]);
      // One colour for fill and stroke (the group's currentColor): the stroke closes the
      // hairline seams anti-aliasing leaves between faces, at no cost in size.
      std::snprintf(buf, sizeof buf, "<path color=\"%s\" d=\"M%.1f %.1fL%.1f %.1fL%.1f %.1fZ\"/>\n",
                    css_colour(c).c_str(), a[0], a[1], b[0], b[1], d[0], d[1]);
      out << buf;
      if (s.hatched) {
        std::snprintf(buf, sizeof buf, "<path fill=\"url(#%s)\" stroke=\"none\" d=\"M%.1f %.1fL%.1f %.1fL%.1f %.1fZ\"/>\n",
                      hatch_id.c_str(),
                      a[0], a[1], b[0], b[1], d[0], d[1]);
        out << buf;
      }
    }
    out << "</g>\n";
  }

  /// Every view of `m` (draw_faces for each).
  void draw(std::ostream& out, const picture_mesh& m, const std::function<part_style(int)>& style,
            const std::string& hatch_id = "hatch") const {
    for (int v = 0; v < views_; ++v) draw_faces(out, m, style, v, hatch_id);
  }

 private:
  static constexpr int margin = 10;
  // Screen x, screen y (up) and depth (towards the viewer) axes of a view.
  struct frame {
    int u, w, depth;
    double sign;
  };
  int size_, views_;
  double x_, y_, scale_ = 1;
  Eigen::Vector3d mid_;
  std::array<frame, 2> frames_{};
};

/// The style of part `label` in a picture of one segmentation: its `part_colour`.
inline part_style segmentation_style(int label) { return {part_colour(label), false}; }

/// One <svg> element of `views` views of `size` pixels of `m`, parts drawn in `style`; `id`
/// names its hatching pattern, unique in a page that holds several pictures.
inline void write_picture_svg(std::ostream& out, const picture_mesh& m,
                              const std::function<part_style(int)>& style, int size = 240,
                              int views = 1, const std::string& id = "hatch") {
  const orthographic_views v(m.bounding_box(), size, views, 0, 0);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << v.width() << "\" height=\""
      << size << "\" viewBox=\"0 0 " << v.width() << ' ' << size << "\"><defs>"
      << hatch_pattern(id) << "</defs>\n";
  v.draw(out, m, style, id);
  out << "</svg>";
}

}  // namespace arges
