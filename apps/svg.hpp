// A minimal SVG writer for the tool's pictures: world-to-pixel mapping, shapes, text.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace ics::apps {

class Svg {
 public:
  /// Maps [x0, x1] x [y0, y1] onto a width x height picture with a margin (y points up).
  Svg(double width, double height, double x0, double x1, double y0, double y1, double margin = 60);

  double px(double x) const;
  double py(double y) const;
  void line(double xa, double ya, double xb, double yb, const std::string& style);
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& style);
  void polygon(const std::vector<std::pair<double, double>>& pts, const std::string& style);
  void circle(double x, double y, double r_world, const std::string& style);
  void dot(double x, double y, double r_px, const std::string& style);
  void text(double x, double y, const std::string& s, const std::string& style = "font-size:13px");
  void text_px(double x, double y, const std::string& s, const std::string& style = "font-size:13px");
  void arrow(double xa, double ya, double xb, double yb, const std::string& colour);
  /// Axes with ticks and labels along the bottom and left of the plotting box.
  void axes(const std::string& xlabel, const std::string& ylabel, double xtick, double ytick);
  void raw(const std::string& s) { body_ << s; }
  /// Everything drawn between these two calls is clipped to the plotting box.
  void begin_clip();
  void end_clip() { body_ << "</g>\n"; }
  std::string str() const;
  /// Writes to path; throws std::runtime_error naming the path on failure.
  void save(const std::string& path) const;

 private:
  double w_, h_, x0_, x1_, y0_, y1_, m_;
  std::ostringstream body_;
};

}  // namespace ics::apps
