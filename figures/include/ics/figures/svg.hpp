// A minimal SVG writer for the tool's pictures: world-to-pixel mapping, shapes, text.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace ics::figures {

class Svg {
 public:
  /// Maps [x0, x1] x [y0, y1] onto a width x height picture with a margin (y points up);
  /// right_margin (default: the margin) leaves room for a legend beside the plotting box.
  Svg(double width, double height, double x0, double x1, double y0, double y1, double margin = 60,
      double right_margin = -1);

  double px(double x) const;
  double py(double y) const;
  /// The plotting box's left and right ends, in pixels.
  double box_left() const { return m_; }
  double box_right() const { return w_ - mr_; }
  void line(double xa, double ya, double xb, double yb, const std::string& style);
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& style);
  void polygon(const std::vector<std::pair<double, double>>& pts, const std::string& style);
  void circle(double x, double y, double r_world, const std::string& style);
  void dot(double x, double y, double r_px, const std::string& style);
  void text(double x, double y, const std::string& s, const std::string& style = "font-size:13px");
  void text_px(double x, double y, const std::string& s, const std::string& style = "font-size:13px");
  void arrow(double xa, double ya, double xb, double yb, const std::string& colour);
  /// Axes with ticks and labels along the bottom and left of the plotting box: 4 to 8 ticks of
  /// step 1, 2 or 5 x 10^k whatever the range, labelled with the digits that tell them apart.
  void axes(const std::string& xlabel, const std::string& ylabel);
  /// The tick values nice_ticks chooses for [lo, hi].
  static std::vector<double> nice_ticks(double lo, double hi);
  /// A legend in the right margin, from the top of the plotting box: (style of a short line or,
  /// with `dot`, of a marker; label).
  struct LegendEntry {
    std::string style, label;
    bool dot = false;
  };
  void legend(const std::vector<LegendEntry>& entries, const std::string& title = "");
  /// A scale bar of a round length at the lower left of the plotting box.
  void scale_bar();
  /// Every text's box (pixels, estimated from the font size): tests check none overlaps another.
  struct Box {
    double x0, y0, x1, y1;
  };
  const std::vector<Box>& text_boxes() const { return boxes_; }
  void raw(const std::string& s) { body_ << s; }
  /// Everything drawn between these two calls is clipped to the plotting box.
  void begin_clip();
  void end_clip() { body_ << "</g>\n"; }
  std::string str() const;
  /// The picture as a group placed at (dx, dy) of a larger one (its text boxes moved with it).
  std::string embedded(double dx, double dy) const;
  /// Writes to path; throws std::runtime_error naming the path on failure.
  void save(const std::string& path) const;

 private:
  double w_, h_, x0_, x1_, y0_, y1_, m_, mr_;
  std::ostringstream body_;
  std::vector<Box> boxes_;
  void text_box(double x, double y, const std::string& s, const std::string& style);
};

}  // namespace ics::figures
