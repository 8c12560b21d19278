// arges/draw/precision_recall_svg.hpp: the precision-recall plot of retrieval evaluations
// (retrieval/measures.hpp): one polyline per curve, recall on x, precision on y, both [0, 1],
// a legend on the right; ten colours, then the same dashed.
#pragma once

#include <iomanip>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "arges/draw/segmentation_svg.hpp"
#include "arges/retrieval/measures.hpp"

namespace arges {

/// A named curve of the plot.
using precision_recall_curve = std::pair<std::string, std::vector<precision_recall_point>>;

/// Writes the plot of `curves` titled `title` as one <svg> element.
inline void write_precision_recall_svg(std::ostream& out, const std::vector<precision_recall_curve>& curves,
                                       const std::string& title) {
  static constexpr const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                            "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                            "#bcbd22", "#17becf"};
  const double left = 60, top = 40, size = 400, legend = 280;
  std::ostringstream svg;
  svg << std::fixed << std::setprecision(1);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + size + legend + 20
      << "\" height=\"" << top + size + 60 << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"24\" font-size=\"14\">" << xml_text(title)
      << "</text>\n";
  for (int k = 0; k <= 10; ++k) {
    const double x = left + size * k / 10, y = top + size - size * k / 10;
    svg << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\""
        << top + size << "\" stroke=\"#ddd\"/>\n<line x1=\"" << left << "\" y1=\"" << y
        << "\" x2=\"" << left + size << "\" y2=\"" << y << "\" stroke=\"#ddd\"/>\n"
        << "<text x=\"" << x << "\" y=\"" << top + size + 16 << "\" text-anchor=\"middle\">"
        << k / 10.0 << "</text>\n<text x=\"" << left - 6 << "\" y=\"" << y + 4
        << "\" text-anchor=\"end\">" << k / 10.0 << "</text>\n";
  }
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << size << "\" height=\""
      << size << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<text x=\"" << left + size / 2 << "\" y=\"" << top + size + 36
      << "\" text-anchor=\"middle\">recall</text>\n<text transform=\"translate(18,"
      << top + size / 2 << ") rotate(-90)\" text-anchor=\"middle\">precision</text>\n";
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const std::string colour = colours[c % std::size(colours)];
    const char* dash = c / std::size(colours) ? " stroke-dasharray=\"6 3\"" : "";
    svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"" << dash
        << " points=\"";
    for (const auto& p : curves[c].second)
      svg << left + size * p.recall << ',' << top + size - size * p.precision << ' ';
    svg << "\"/>\n";
    const double y = top + 10 + 16 * static_cast<double>(c);
    svg << "<line x1=\"" << left + size + 16 << "\" y1=\"" << y << "\" x2=\"" << left + size + 40
        << "\" y2=\"" << y << "\" stroke=\"" << colour << "\" stroke-width=\"2\"" << dash
        << "/>\n<text x=\"" << left + size + 46 << "\" y=\"" << y + 4 << "\">"
        << xml_text(curves[c].first) << "</text>\n";
  }
  svg << "</svg>\n";
  out << svg.str();
}

}  // namespace arges
