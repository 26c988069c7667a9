// Plots of `ics bench` (see bench_plots.hpp).
#include "ics/figures/bench_plots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ics/figures/svg.hpp"

namespace ics::figures {

std::string plot_svg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                     const std::map<std::string, std::vector<std::pair<double, double>>>& series, bool logy) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& [name, pts] : series)
    for (const auto& [x, y] : pts) {
      const double yy = logy ? std::log10(std::max(y, 1e-9)) : y;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, yy), y1 = std::max(y1, yy);
    }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  const double pad = 0.08 * (y1 - y0);
  size_t longest = 0;
  for (const auto& [name, pts] : series) longest = std::max(longest, name.size());
  const double legend_width = 60 + 6.5 * static_cast<double>(longest);  // 11 px text, and the line
  Svg svg(700 + legend_width, 460, x0, x1, y0 - pad, y1 + pad, 70, legend_width);
  const char* colours[] = {"#d62728", "#2ca02c", "#1f77b4", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};
  const char* dashes[] = {"", ";stroke-dasharray:6,3", ";stroke-dasharray:2,2", ";stroke-dasharray:8,2,2,2"};
  std::vector<Svg::LegendEntry> legend;
  int c = 0;
  svg.begin_clip();
  for (const auto& [name, pts] : series) {
    std::vector<std::pair<double, double>> p;
    for (const auto& [x, y] : pts) p.emplace_back(x, logy ? std::log10(std::max(y, 1e-9)) : y);
    // Colour and dash both differ between neighbours, so lines on top of each other stay apart.
    const std::string col = colours[c % 7], style = "stroke:" + col + ";stroke-width:2" + dashes[c % 4];
    svg.polyline(p, style);
    for (const auto& q : p) svg.dot(q.first, q.second, 3 + (c % 3), "fill:none;stroke:" + col);
    legend.push_back({style, name});
    ++c;
  }
  svg.end_clip();
  svg.legend(legend);
  svg.axes(xlabel, logy ? "log10 " + ylabel : ylabel);
  svg.text_px(80, 16, title, "font-size:14px");
  return svg.str();
}

std::string small_multiples_svg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                                const std::map<std::string, std::vector<std::pair<double, double>>>& series) {
  double x0 = INFINITY, x1 = -INFINITY, y1 = 0;
  for (const auto& [name, pts] : series)
    for (const auto& [x, y] : pts) x0 = std::min(x0, x), x1 = std::max(x1, x), y1 = std::max(y1, y);
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > 0)) y1 = 1;
  const double pw = 390, ph = 250;
  const int cols = 3, rows = (static_cast<int>(series.size()) + cols - 1) / cols;
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << cols * pw << "\" height=\"" << rows * ph + 36
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"22\" style=\"font-family:sans-serif;font-size:14px\">" << title << "</text>\n";
  int p = 0;
  for (const auto& [name, pts] : series) {
    Svg svg(pw, ph, x0, x1, -0.05 * y1, 1.08 * y1, 48);
    std::vector<std::pair<double, double>> line(pts.begin(), pts.end());
    svg.begin_clip();
    svg.polyline(line, "stroke:#1f77b4;stroke-width:2");
    for (const auto& q : line) svg.dot(q.first, q.second, 3, "fill:#1f77b4");
    svg.end_clip();
    svg.axes(xlabel, ylabel);
    svg.text_px(12, 30, name, "font-size:11px;font-weight:bold");
    out << svg.embedded((p % cols) * pw, 36 + (p / cols) * ph);
    ++p;
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace ics::figures
