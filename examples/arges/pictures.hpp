// examples/arges/pictures.hpp: the objects the tool draws beside its answers (match --svg,
// query --html, eval --html): each mesh segmented as its database segmented it, its parts
// coloured by their correspondence with the query's (draw/correspondence_svg.hpp), simplified
// for a page (draw/vertex_clustering.hpp); and the self-contained HTML pages.
//
// An answer's mesh is found through the labels file its database recorded (`arges index`
// records it) or one given with --labels, and segmented again rather than read back from the
// database: segmentation is deterministic, so the labels are the ones the graph was built from
// (checked: the part count must be the graph's), the database stays the size it is (face
// labels would add 4 bytes per face, ~30% to the PSB's), and ten answers take a few seconds.
// A mesh that is not where the labels file says, or that changed, gets a note in its cell
// instead of a picture; the page is written all the same.
#pragma once

#include <tbb/parallel_for.h>

#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/draw/correspondence_svg.hpp>
#include <arges/draw/orthographic_svg.hpp>
#include <arges/draw/precision_recall_svg.hpp>
#include <arges/draw/vertex_clustering.hpp>
#include <arges/matching/arg_ground_distance.hpp>
#include <arges/matching/correspondence.hpp>
#include <arges/retrieval/database.hpp>
#include <arges/retrieval/labels.hpp>
#include <arges/retrieval/measures.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "repair_choice.hpp"

namespace arges::cli {

/// The cells along the longest side of the box in which a page's pictures cluster their
/// vertices: at 240 pixels a cell is 6 pixels, so a limb keeps its outline while a PSB mesh
/// of 30k faces comes to about 2k drawn faces (docs/matching.md).
inline constexpr int page_cells = 40;
inline constexpr int page_picture_size = 240;
/// The same for `match --svg`'s larger views (360 pixels: a cell is under 4 pixels).
inline constexpr int match_picture_cells = 96;

/// The meshes of a database's objects, by name, as the labels file resolves them.
class mesh_finder {
 public:
  /// From the labels file `labels` (what the database recorded, or --labels); empty: none.
  explicit mesh_finder(const std::filesystem::path& labels) {
    if (labels.empty()) {
      problem_ = "the database records no labels file (give --labels LABELS)";
      return;
    }
    try {
      for (auto& m : read_labels(labels)) paths_.emplace(m.name, m.path);
    } catch (const std::exception& e) {
      problem_ = std::string("cannot read the labels file: ") + e.what();
    }
  }

  /// The mesh file of the object `name`, or a sentence saying why there is none.
  std::optional<std::filesystem::path> find(const std::string& name, std::string& why) const {
    if (!problem_.empty()) {
      why = problem_;
      return std::nullopt;
    }
    const auto it = paths_.find(name);
    if (it == paths_.end()) {
      why = "\"" + name + "\" is not in the labels file";
      return std::nullopt;
    }
    if (!std::filesystem::exists(it->second)) {
      why = it->second.string() + ": no such mesh (moved since indexing?)";
      return std::nullopt;
    }
    return it->second;
  }

 private:
  std::map<std::string, std::filesystem::path> paths_;
  std::string problem_;
};

/// An object ready to draw: its mesh with part labels (node indices of its graph), or why not.
struct drawn_object {
  picture_mesh mesh;
  std::size_t parts = 0;
  std::string problem;  // empty when drawn
};

/// The picture of `t` segmented as `s`, its parts those of its ARG (`arg_labels`: a body cut
/// at a neck is the core's colour), simplified to `cells` (0: not).
inline drawn_object draw_segmented(const topology& t, const segmentation& s, int cells) {
  drawn_object d;
  const std::vector<int> labels = arg_labels(s);
  d.parts = labels.empty() ? 0 : static_cast<std::size_t>(std::ranges::max(labels)) + 1;
  d.mesh = cluster_vertices(picture_mesh::of(t, labels), cells);
  return d;
}

/// The mesh at `path` read and repaired as `repair` says (or validated when `strict`),
/// segmented by `segment`, simplified to `cells` (0: not); `expected_parts` (0: any) is the
/// node count of the graph the database holds for it, which a changed mesh would not give.
template <class Segmentation>
drawn_object draw_object(const std::filesystem::path& path, const Segmentation& segment,
                         bool strict, const repair_options& repair, std::size_t expected_parts,
                         int cells) {
  drawn_object d;
  try {
    const topology t = strict ? read_topology(path) : read_repaired(path, repair).topo;
    d = draw_segmented(t, segment(t), cells);
    if (expected_parts && d.parts != expected_parts) {
      d.problem = path.string() + ": " + std::to_string(d.parts) + " parts now, " +
                  std::to_string(expected_parts) + " when indexed (the mesh changed?)";
      d.mesh = {};
    }
  } catch (const std::exception& e) {
    d.problem = e.what();
  }
  return d;
}

/// One cell of a page: a picture and what it shows.
struct page_cell {
  std::string heading;  // "query", "1", ...
  std::string name, label;
  std::optional<double> distance;
  drawn_object object;
  std::vector<part_style> styles;              // by label; empty: the segmentation's colours
  std::optional<correspondence> pairs;         // with the query, for an answer
};

/// The object `e` of `db` drawn from its mesh, found by `finder` and read as `reading` says,
/// simplified to `cells`; or why not.
template <class Database>
drawn_object draw_entry(const Database& db, const typename Database::entry& e,
                        const mesh_finder& finder, const mesh_reading& reading, int cells) {
  std::string why;
  if (const auto path = finder.find(e.name, why))
    return draw_object(*path, db.segmentation(), reading.strict, reading.repair,
                       e.graph.node_count(), cells);
  drawn_object d;
  d.problem = why;
  return d;
}

/// The cells of the answers `answers` (indices into `db`, best first) to the query graph `g`:
/// each object drawn from its mesh (found by `finder`, read as `reading` says), its parts
/// coloured by their correspondence with the query's under the ground distance `d`. The
/// meshes are segmented in parallel; the cells come in the order of `answers`.
template <class Database, class D>
std::vector<page_cell> answer_cells(const Database& db, const mesh_finder& finder,
                                    const typename Database::arg_type& g,
                                    const std::vector<match>& answers, const D& d,
                                    const mesh_reading& reading) {
  std::vector<page_cell> cells(answers.size());
  tbb::parallel_for(std::size_t{0}, answers.size(), [&](std::size_t i) {
    const auto& e = db[answers[i].index];
    page_cell& c = cells[i];
    c.heading = std::to_string(i + 1);
    c.name = e.name;
    c.label = e.label;
    c.distance = answers[i].distance;
    c.pairs = correspond(g, e.graph, d, arg_distance(g, e.graph, d));
    c.styles = match_styles(*c.pairs, g.node_count(), e.graph.node_count()).second;
    c.object = draw_entry(db, e, finder, reading, page_cells);
  });
  return cells;
}

namespace detail {

inline std::string html_number(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

inline std::string swatch(const part_style& s) {
  return "<span class=\"sw" + std::string(s.hatched ? " hatched" : "") +
         "\" style=\"background-color:" + css_colour(s.rgb) + "\"></span>";
}

}  // namespace detail

/// The style sheet and the hatching pattern of the pages (inline: a page needs no other file).
inline constexpr const char* page_style = R"(<style>
body { font-family: sans-serif; margin: 16px; color: #222; background: #fafafa; }
h1 { font-size: 20px; } h2 { font-size: 17px; margin-top: 28px; } h3 { font-size: 15px; }
.row { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; }
.cell { background: white; border: 1px solid #ccc; border-radius: 6px; padding: 6px; margin: 0;
        width: 250px; font-size: 12px; }
.cell.query { border: 2px solid #333; }
.pic { width: 240px; height: 240px; }
.missing { display: flex; align-items: center; justify-content: center; text-align: center;
           color: #a33; background: #f4eeee; font-size: 12px; padding: 8px; box-sizing: border-box; }
.cap b { font-size: 14px; } .cls { color: #555; } .name { word-break: break-all; color: #333; }
table.pairs { border-collapse: collapse; margin-top: 4px; width: 100%; }
table.pairs td, table.pairs th { padding: 1px 4px; text-align: right; font-size: 11px; }
table.pairs tr:hover { background: #ffe9a8; }
.sw { display: inline-block; width: 11px; height: 11px; border: 1px solid #555;
      vertical-align: middle; }
.sw.hatched { background-image: repeating-linear-gradient(45deg, #404040 0 1.5px, transparent 1.5px 5px); }
table.scores { border-collapse: collapse; font-size: 13px; }
table.scores td, table.scores th { border-bottom: 1px solid #ddd; padding: 2px 8px; text-align: right; }
table.scores td:first-child, table.scores th:first-child { text-align: left; }
table.scores tr.all td { font-weight: bold; border-top: 2px solid #888; }
.note { color: #555; font-size: 13px; }
</style>
)";

/// Writes one cell: its picture (or the reason there is none), caption and pair table.
inline void write_cell(std::ostream& out, const page_cell& c, const std::string& id) {
  out << "<figure class=\"cell" << (c.heading == "query" ? " query" : "") << "\" id=\"" << id
      << "\">\n";
  if (c.object.problem.empty()) {
    out << "<div class=\"pic\">";
    const auto& styles = c.styles;
    write_picture_svg(
        out, c.object.mesh,
        [&](int label) {
          const auto i = static_cast<std::size_t>(label);
          return styles.empty() ? segmentation_style(label)
                                : i < styles.size() ? styles[i] : part_style{unmatched_grey, true};
        },
        page_picture_size, 1, id + "-hatch");
    out << "</div>\n";
  } else {
    out << "<div class=\"pic missing\">" << xml_text(c.object.problem) << "</div>\n";
  }
  out << "<figcaption class=\"cap\"><b>" << xml_text(c.heading) << "</b>";
  if (c.distance) out << " &nbsp;distance " << detail::html_number(*c.distance, 6);
  out << "<br><span class=\"cls\">" << xml_text(c.label) << "</span> <span class=\"name\">"
      << xml_text(c.name) << "</span></figcaption>\n";
  if (c.pairs) {
    out << "<table class=\"pairs\"><tr><th>query</th><th>this</th><th>ground</th><th>share</th>"
           "</tr>\n";
    const auto row = [&](const part_pair& p) {
      const part_style none{unmatched_grey, true};
      // The query's part in its own colour (as the query's cell draws it), the answer's in
      // the colour of the query part it took most from.
      const auto b = static_cast<std::size_t>(p.b);
      const part_style left = p.a == part_pair::unmatched ? none : segmentation_style(p.a);
      const part_style& right =
          p.b == part_pair::unmatched || b >= c.styles.size() ? none : c.styles[b];
      out << "<tr title=\"query part " << part_name(p.a, "&mdash;") << " to part "
          << part_name(p.b, "&mdash;") << ": flow " << detail::html_number(p.flow, 3)
          << ", ground distance " << detail::html_number(p.cost, 4) << "\"><td>"
          << detail::swatch(left) << ' ' << part_name(p.a, "&mdash;") << "</td><td>"
          << detail::swatch(right) << ' ' << part_name(p.b, "&mdash;") << "</td><td>"
          << detail::html_number(p.cost, 4) << "</td><td>"
          << detail::html_number(100 * p.share, 1) << "%</td></tr>\n";
    };
    for (const part_pair& p : c.pairs->matched) row(p);
    for (const part_pair& p : c.pairs->deleted) row(p);
    out << "</table>\n";
  }
  out << "</figure>\n";
}

/// A row of cells: a query and its answers, ids `prefix`-0, -1, ...
inline void write_cells(std::ostream& out, const std::vector<page_cell>& cells,
                        const std::string& prefix) {
  out << "<div class=\"row\">\n";
  for (std::size_t i = 0; i < cells.size(); ++i)
    write_cell(out, cells[i], prefix + "-" + std::to_string(i));
  out << "</div>\n";
}

/// The opening of a page titled `title`.
inline void write_page_head(std::ostream& out, const std::string& title) {
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
      << xml_text(title) << "</title>\n"
      << page_style << "</head>\n<body>\n<h1>" << xml_text(title) << "</h1>\n";
}

inline void write_page_tail(std::ostream& out) {
  out << "<p class=\"note\">Colours: each part of an answer takes the colour of the query's part "
         "it corresponds to by the Earth Mover's Distance's flows; hatched grey parts went to a "
         "delete node (no counterpart). The cores always correspond. Pictures: one orthographic "
         "view along the object's shortest axis, simplified by vertex clustering.</p>\n"
         "</body></html>\n";
}

/// The Table 1 layout of one evaluation as an HTML table: per class and for all, NN, FT, ST,
/// E, DCG in percent.
inline void write_scores_table(std::ostream& out, const retrieval_evaluation& ev) {
  out << "<table class=\"scores\"><tr><th>class</th><th>queries</th><th>NN</th><th>FT</th>"
         "<th>ST</th><th>E</th><th>DCG</th></tr>\n";
  const auto row = [&](const std::string& name, int queries, const retrieval_scores& raw,
                       bool all) {
    const retrieval_scores s = percent(raw);
    out << "<tr" << (all ? " class=\"all\"" : "") << "><td>" << xml_text(name) << "</td><td>"
        << queries << "</td>";
    for (const double x : {s.nn, s.ft, s.st, s.e, s.dcg})
      out << "<td>" << detail::html_number(x, 1) << "</td>";
    out << "</tr>\n";
  };
  for (const auto& [c, sc] : ev.classes) row(c, ev.class_queries.at(c), sc, false);
  row("All", ev.queries, ev.all, true);
  out << "</table>\n";
}

}  // namespace arges::cli
