// SVG writer implementation.
#include "svg.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace ics::apps {
namespace {
std::string f(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}
}  // namespace

Svg::Svg(double width, double height, double x0, double x1, double y0, double y1, double margin)
    : w_(width), h_(height), x0_(x0), x1_(x1), y0_(y0), y1_(y1), m_(margin) {}

double Svg::px(double x) const { return m_ + (x - x0_) / (x1_ - x0_) * (w_ - 2 * m_); }
double Svg::py(double y) const { return h_ - m_ - (y - y0_) / (y1_ - y0_) * (h_ - 2 * m_); }

void Svg::line(double xa, double ya, double xb, double yb, const std::string& style) {
  body_ << "<line x1=\"" << f(px(xa)) << "\" y1=\"" << f(py(ya)) << "\" x2=\"" << f(px(xb)) << "\" y2=\""
        << f(py(yb)) << "\" style=\"" << style << "\"/>\n";
}
void Svg::polyline(const std::vector<std::pair<double, double>>& pts, const std::string& style) {
  if (pts.size() < 2) return;
  body_ << "<polyline fill=\"none\" style=\"" << style << "\" points=\"";
  for (const auto& p : pts) body_ << f(px(p.first)) << "," << f(py(p.second)) << " ";
  body_ << "\"/>\n";
}
void Svg::polygon(const std::vector<std::pair<double, double>>& pts, const std::string& style) {
  body_ << "<polygon style=\"" << style << "\" points=\"";
  for (const auto& p : pts) body_ << f(px(p.first)) << "," << f(py(p.second)) << " ";
  body_ << "\"/>\n";
}
void Svg::circle(double x, double y, double r, const std::string& style) {
  const double rp = std::abs(px(x + r) - px(x));
  body_ << "<circle cx=\"" << f(px(x)) << "\" cy=\"" << f(py(y)) << "\" r=\"" << f(rp) << "\" style=\"" << style
        << "\"/>\n";
}
void Svg::dot(double x, double y, double r, const std::string& style) {
  body_ << "<circle cx=\"" << f(px(x)) << "\" cy=\"" << f(py(y)) << "\" r=\"" << f(r) << "\" style=\"" << style
        << "\"/>\n";
}
void Svg::text(double x, double y, const std::string& s, const std::string& style) { text_px(px(x), py(y), s, style); }
void Svg::text_px(double x, double y, const std::string& s, const std::string& style) {
  body_ << "<text x=\"" << f(x) << "\" y=\"" << f(y) << "\" style=\"font-family:sans-serif;" << style << "\">"
        << esc(s) << "</text>\n";
}
void Svg::arrow(double xa, double ya, double xb, double yb, const std::string& colour) {
  line(xa, ya, xb, yb, "stroke:" + colour + ";stroke-width:1.5");
  const double ax = px(xa), ay = py(ya), bx = px(xb), by = py(yb);
  const double len = std::hypot(bx - ax, by - ay);
  if (len == 0) return;
  const double ux = (bx - ax) / len, uy = (by - ay) / len, s = 7;
  body_ << "<polygon style=\"fill:" << colour << "\" points=\"" << f(bx) << "," << f(by) << " "
        << f(bx - s * ux - 0.5 * s * uy) << "," << f(by - s * uy + 0.5 * s * ux) << " " << f(bx - s * ux + 0.5 * s * uy)
        << "," << f(by - s * uy - 0.5 * s * ux) << "\"/>\n";
}
void Svg::begin_clip() {
  body_ << "<clipPath id=\"plotbox\"><rect x=\"" << f(m_) << "\" y=\"" << f(m_) << "\" width=\"" << f(w_ - 2 * m_)
        << "\" height=\"" << f(h_ - 2 * m_) << "\"/></clipPath>\n<g clip-path=\"url(#plotbox)\">\n";
}

void Svg::axes(const std::string& xlabel, const std::string& ylabel, double xtick, double ytick) {
  const std::string ax = "stroke:#333;stroke-width:1";
  body_ << "<rect x=\"" << f(m_) << "\" y=\"" << f(m_) << "\" width=\"" << f(w_ - 2 * m_) << "\" height=\""
        << f(h_ - 2 * m_) << "\" style=\"fill:none;" << ax << "\"/>\n";
  for (double x = std::ceil(x0_ / xtick) * xtick; x <= x1_ + 1e-12; x += xtick) {
    body_ << "<line x1=\"" << f(px(x)) << "\" y1=\"" << f(h_ - m_) << "\" x2=\"" << f(px(x)) << "\" y2=\""
          << f(h_ - m_ + 5) << "\" style=\"" << ax << "\"/>\n";
    char b[32];
    std::snprintf(b, sizeof b, "%g", std::abs(x) < 1e-12 ? 0.0 : x);
    text_px(px(x) - 10, h_ - m_ + 20, b, "font-size:12px");
  }
  for (double y = std::ceil(y0_ / ytick) * ytick; y <= y1_ + 1e-12; y += ytick) {
    body_ << "<line x1=\"" << f(m_ - 5) << "\" y1=\"" << f(py(y)) << "\" x2=\"" << f(m_) << "\" y2=\"" << f(py(y))
          << "\" style=\"" << ax << "\"/>\n";
    char b[32];
    std::snprintf(b, sizeof b, "%g", std::abs(y) < 1e-12 ? 0.0 : y);
    text_px(m_ - 8, py(y) + 4, b, "font-size:12px;text-anchor:end");
  }
  text_px(w_ / 2 - 40, h_ - 15, xlabel, "font-size:14px");
  body_ << "<text transform=\"translate(16," << f(h_ / 2) << ") rotate(-90)\" style=\"font-family:sans-serif;font-size:14px;text-anchor:middle\">"
        << esc(ylabel) << "</text>\n";
}
std::string Svg::str() const {
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w_ << "\" height=\"" << h_ << "\" viewBox=\"0 0 "
    << w_ << " " << h_ << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body_.str() << "</svg>\n";
  return o.str();
}
void Svg::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << str();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace ics::apps
