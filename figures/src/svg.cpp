// SVG writer implementation.
#include "ics/figures/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace ics::figures {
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

Svg::Svg(double width, double height, double x0, double x1, double y0, double y1, double margin, double right_margin)
    : w_(width), h_(height), x0_(x0), x1_(x1), y0_(y0), y1_(y1), m_(margin), mr_(right_margin < 0 ? margin : right_margin) {}

double Svg::px(double x) const { return m_ + (x - x0_) / (x1_ - x0_) * (w_ - m_ - mr_); }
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
void Svg::text_box(double x, double y, const std::string& s, const std::string& style) {
  double size = 13;
  const size_t at = style.find("font-size:");
  if (at != std::string::npos) size = std::atof(style.c_str() + at + 10);
  size_t chars = 0;  // UTF-8 characters
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  const double width = 0.56 * size * static_cast<double>(chars);
  double x0 = x;
  if (style.find("text-anchor:end") != std::string::npos) x0 = x - width;
  else if (style.find("text-anchor:middle") != std::string::npos) x0 = x - width / 2;
  // Leading spaces push the visible text right.
  size_t lead = 0;
  while (lead < s.size() && s[lead] == ' ') ++lead;
  x0 += 0.56 * size * static_cast<double>(lead);
  boxes_.push_back({x0, y - 0.8 * size, x0 + width - 0.56 * size * static_cast<double>(lead), y + 0.2 * size});
}
void Svg::text_px(double x, double y, const std::string& s, const std::string& style) {
  text_box(x, y, s, style);
  const Box& b = boxes_.back();
  body_ << "<text x=\"" << f(x) << "\" y=\"" << f(y) << "\" data-box=\"" << f(b.x0) << "," << f(b.y0) << "," << f(b.x1)
        << "," << f(b.y1) << "\" style=\"font-family:sans-serif;" << style << "\">" << esc(s) << "</text>\n";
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
  body_ << "<clipPath id=\"plotbox\"><rect x=\"" << f(m_) << "\" y=\"" << f(m_) << "\" width=\"" << f(w_ - m_ - mr_)
        << "\" height=\"" << f(h_ - 2 * m_) << "\"/></clipPath>\n<g clip-path=\"url(#plotbox)\">\n";
}

std::vector<double> Svg::nice_ticks(double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  // From the largest step down: the first of 5, 2.5, 2, 1 x 10^k giving 4 to 8 ticks (2.5
  // bridges 5 and 2, whose ratio could jump from 3 ticks to 9).
  double e = std::pow(10.0, std::ceil(std::log10(hi - lo)));
  for (int guard = 0; guard < 40; ++guard, e /= 10)
    for (double m : {5.0, 2.5, 2.0, 1.0}) {
      const double step = m * e / 10;
      const double first = std::ceil(lo / step), last = std::floor(hi / step);
      const double count = last - first + 1;
      if (count >= 4 && count <= 8) {
        std::vector<double> t;
        for (double k = first; k <= last; ++k) t.push_back(k * step);
        return t;
      }
    }
  return {lo, hi};
}

namespace {
/// Labels of ticks at multiples of a step m x 10^p: as many decimals as the step has, in
/// positional notation for moderate magnitudes, else in exponent notation with the digits the
/// step needs (ticks of a 10^-6 range at 10^6 stay distinct).
std::vector<std::string> tick_labels(const std::vector<double>& t) {
  std::vector<std::string> out;
  if (t.empty()) return out;
  const double step = t.size() > 1 ? t[1] - t[0] : std::max(std::abs(t[0]), 1.0);
  const int p = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  const double m = step / std::pow(10.0, p);
  const int extra = std::abs(m - 2.5) < 1e-6 ? 1 : 0;
  double big = 0;
  for (double v : t) big = std::max(big, std::abs(v));
  const bool positional = big < 1e6 && (big >= 1e-4 || big == 0);
  for (double v : t) {
    char b[48];
    if (std::abs(v) < 1e-9 * step) v = 0;
    if (positional) std::snprintf(b, sizeof b, "%.*f", std::max(0, -p + extra), v);
    else {
      const int mag = big > 0 ? static_cast<int>(std::floor(std::log10(big))) : 0;
      std::snprintf(b, sizeof b, "%.*e", std::clamp(mag - p + extra, 0, 16), v);
    }
    out.push_back(b);
  }
  return out;
}
}  // namespace

void Svg::axes(const std::string& xlabel, const std::string& ylabel) {
  const std::string ax = "stroke:#333;stroke-width:1";
  const std::vector<double> xt = nice_ticks(x0_, x1_), yt = nice_ticks(y0_, y1_);
  body_ << "<rect x=\"" << f(m_) << "\" y=\"" << f(m_) << "\" width=\"" << f(w_ - m_ - mr_) << "\" height=\""
        << f(h_ - 2 * m_) << "\" data-ticks=\"" << xt.size() << "," << yt.size() << "\" style=\"fill:none;" << ax << "\"/>\n";
  const std::vector<std::string> xl = tick_labels(xt), yl = tick_labels(yt);
  // Every k-th x label where they would run into each other (1e6 away at a small scale each
  // carries ten digits): about 7 px a character at 12 px, and a gap.
  size_t widest = 0;
  for (const auto& l : xl) widest = std::max(widest, l.size());
  const double spacing = xt.size() > 1 ? std::abs(px(xt[1]) - px(xt[0])) : 1e9;
  const size_t every = std::max<size_t>(1, static_cast<size_t>(std::ceil((7.0 * widest + 10) / spacing)));
  for (size_t i = 0; i < xt.size(); ++i) {
    body_ << "<line x1=\"" << f(px(xt[i])) << "\" y1=\"" << f(h_ - m_) << "\" x2=\"" << f(px(xt[i])) << "\" y2=\""
          << f(h_ - m_ + 5) << "\" style=\"" << ax << "\"/>\n";
    if (i % every == 0) text_px(px(xt[i]), h_ - m_ + 19, xl[i], "font-size:12px;text-anchor:middle");
  }
  for (size_t i = 0; i < yt.size(); ++i) {
    body_ << "<line x1=\"" << f(m_ - 5) << "\" y1=\"" << f(py(yt[i])) << "\" x2=\"" << f(m_) << "\" y2=\"" << f(py(yt[i]))
          << "\" style=\"" << ax << "\"/>\n";
    text_px(m_ - 8, py(yt[i]) + 4, yl[i], "font-size:12px;text-anchor:end");
  }
  text_px(m_ + (w_ - m_ - mr_) / 2, h_ - 12, xlabel, "font-size:14px;text-anchor:middle");
  body_ << "<text transform=\"translate(16," << f(h_ / 2) << ") rotate(-90)\" style=\"font-family:sans-serif;font-size:14px;text-anchor:middle\">"
        << esc(ylabel) << "</text>\n";
}

void Svg::legend(const std::vector<LegendEntry>& entries, const std::string& title) {
  const double x = w_ - mr_ + 14;
  double y = m_ + 4;
  if (!title.empty()) {
    text_px(x, y + 4, title, "font-size:12px;font-weight:bold");
    y += 18;
  }
  for (const auto& e : entries) {
    if (e.dot)
      body_ << "<circle cx=\"" << f(x + 11) << "\" cy=\"" << f(y) << "\" r=\"4\" style=\"" << e.style << "\"/>\n";
    else
      body_ << "<line x1=\"" << f(x) << "\" y1=\"" << f(y) << "\" x2=\"" << f(x + 22) << "\" y2=\"" << f(y) << "\" style=\""
            << e.style << "\"/>\n";
    text_px(x + 28, y + 4, e.label, "font-size:11px");
    y += 17;
  }
}

void Svg::scale_bar() {
  const double world = (x1_ - x0_) / 5;
  const double e = std::pow(10.0, std::floor(std::log10(world)));
  double len = e;
  for (double m : {5.0, 2.0, 1.0})
    if (m * e <= world) {
      len = m * e;
      break;
    }
  const double xa = m_ + 12, ya = h_ - m_ - 12, xb = xa + std::abs(px(x0_ + len) - px(x0_));
  body_ << "<line x1=\"" << f(xa) << "\" y1=\"" << f(ya) << "\" x2=\"" << f(xb) << "\" y2=\"" << f(ya)
        << "\" style=\"stroke:#333;stroke-width:2\"/>\n";
  char b[40];
  std::snprintf(b, sizeof b, "%g", len);
  text_px(xa, ya - 6, b, "font-size:11px");
}

std::string Svg::str() const {
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w_ << "\" height=\"" << h_ << "\" viewBox=\"0 0 "
    << w_ << " " << h_ << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body_.str() << "</svg>\n";
  return o.str();
}
std::string Svg::embedded(double dx, double dy) const {
  std::string inner = body_.str();
  const std::string key = "data-box=\"";
  for (size_t at = inner.find(key); at != std::string::npos; at = inner.find(key, at + 1)) {
    const size_t start = at + key.size(), end = inner.find('"', start);
    double b[4] = {0, 0, 0, 0};
    if (std::sscanf(inner.c_str() + start, "%lf,%lf,%lf,%lf", &b[0], &b[1], &b[2], &b[3]) != 4) continue;
    char text[96];
    std::snprintf(text, sizeof text, "%.2f,%.2f,%.2f,%.2f", b[0] + dx, b[1] + dy, b[2] + dx, b[3] + dy);
    inner.replace(start, end - start, text);
  }
  // Clip paths need ids unique in the larger picture.
  char id[48];
  std::snprintf(id, sizeof id, "plotbox-%d-%d", static_cast<int>(dx), static_cast<int>(dy));
  for (size_t at = inner.find("plotbox"); at != std::string::npos; at = inner.find("plotbox", at + 1)) {
    inner.replace(at, 7, id);
    at += std::strlen(id) - 7;
  }
  return "<g transform=\"translate(" + f(dx) + "," + f(dy) + ")\">\n" + inner + "</g>\n";
}

void Svg::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << str();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace ics::figures
