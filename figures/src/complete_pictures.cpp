// Escape paths and capture regions drawn over the scene.
#include "ics/figures/complete_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ics/figures/pictures.hpp"

namespace ics::figures {
namespace k = ics::kernel;
namespace {
const char* kDiscColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};

std::vector<std::pair<double, double>> outline(const k::Scene& s, const k::Pose& p) {
  std::vector<std::pair<double, double>> pts;
  for (const auto& v : s.polygon) {
    const k::Vec2 w = k::to_world(p, v);
    pts.emplace_back(w.x(), w.y());
  }
  return pts;
}
k::Vec2 centroid_at(const k::Scene& s, const k::Pose& p) {
  k::Vec2 m = k::Vec2::Zero();
  for (const auto& v : s.polygon) m += v;
  return k::to_world(p, m / static_cast<double>(s.polygon.size()));
}
/// Room for the axis labels: far from the origin at a small scale they carry many digits.
double label_margin(double cx, double cy, double side) {
  return std::max(std::abs(cx), std::abs(cy)) > 1e3 * side ? 140.0 : 60.0;
}
/// A square window with equal scales holding the given points.
Svg square_picture(std::vector<k::Vec2> pts, double pad_rel, double right_margin = -1) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& p : pts) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  const double side = std::max(x1 - x0, y1 - y0) * (1 + 2 * pad_rel), cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const double margin = label_margin(cx, cy, side);
  // A square plotting box of 520 px: width = box + margin + right margin, height = box + 2 margins.
  const double right = right_margin > 0 ? right_margin : margin;
  return Svg(520 + margin + right, 520 + 2 * margin, cx - side / 2, cx + side / 2, cy - side / 2, cy + side / 2, margin,
             right_margin);
}
}  // namespace

Svg escape_picture(const k::Scene& s, const k::EscapePath& path, const std::string& caption) {
  std::vector<k::Vec2> pts;
  for (const auto& p : path.path)
    for (const auto& v : s.polygon) pts.push_back(k::to_world(p, v));
  for (const auto& q : s.discs) pts.push_back(q);
  Svg svg = square_picture(pts, 0.05, 220);
  svg.axes("x", "y");
  svg.begin_clip();
  // Outlines along the path, one every diameter of the centroid's travel (at most 40).
  const size_t n = path.path.size();
  const double d = k::diameter(s.polygon);
  const double every = std::max(d, path.length / 40);
  double since = 0;
  for (size_t i = 1; i < n; ++i) {
    const k::Pose& a = path.path[i - 1];
    const k::Pose& b = path.path[i];
    const double len = (centroid_at(s, b) - centroid_at(s, a)).norm();
    for (double t = every - since; t < len; t += every) {
      const double l = t / len;
      svg.polygon(outline(s, {a.x + l * (b.x - a.x), a.y + l * (b.y - a.y), a.theta + l * (b.theta - a.theta)}),
                  "fill:none;stroke:#8a6d3b;stroke-width:0.6;opacity:0.45");
    }
    since = std::fmod(since + len, every);
  }
  k::Scene start = s;
  draw_scene(svg, start, "", true);
  if (n >= 2) svg.polygon(outline(s, path.path.back()), "fill:none;stroke:#8a6d3b;stroke-width:1.5;stroke-dasharray:6,4");
  std::vector<std::pair<double, double>> c;
  for (const auto& p : path.path) {
    const k::Vec2 m = centroid_at(s, p);
    c.emplace_back(m.x(), m.y());
  }
  svg.polyline(c, "fill:none;stroke:#6a3d9a;stroke-width:2");
  for (const auto& m : c) svg.dot(m.first, m.second, 2.5, "fill:#6a3d9a");
  svg.end_clip();
  svg.scale_bar();
  svg.legend({{"fill:#f2e6c9;stroke:#8a6d3b", "object at its pose", true},
              {"stroke:#8a6d3b;stroke-width:0.6", "along the path"},
              {"stroke:#8a6d3b;stroke-width:1.5;stroke-dasharray:6,4", "last pose"},
              {"stroke:#6a3d9a;stroke-width:2", "centroid's path"},
              {std::string("fill:") + kDiscColour[0], "disc 0", true},
              {std::string("fill:") + kDiscColour[1], "disc 1", true},
              {std::string("fill:") + kDiscColour[2], "disc 2", true}},
             "escape");
  svg.text_px(10, 20, caption, "font-size:14px");
  return svg;
}

CaptureRegion capture_region(const planner::FramedScene& scene, int fi, int fj, int n) {
  const k::Scene& s = scene.local;
  CaptureRegion out;
  out.free_disc = 3 - fi - fj;
  out.n = n;
  // The window: the object and the fixed discs, with a diameter around them.
  const double d = k::diameter(s.polygon);
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto add = [&](const k::Vec2& p) { x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y()); };
  for (const auto& v : s.polygon) add(k::to_world(s.object_pose, v));
  add(s.discs[fi]), add(s.discs[fj]);
  const double side = std::max(x1 - x0, y1 - y0) + 1.0 * d;
  out.cell = side / n;
  out.x0 = 0.5 * (x0 + x1) - side / 2, out.y0 = 0.5 * (y0 + y1) - side / 2;
  out.state.assign(static_cast<size_t>(n) * n, 'e');
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      k::Scene t = s;
      t.discs[out.free_disc] = k::Vec2(out.x0 + (ix + 0.5) * out.cell, out.y0 + (iy + 0.5) * out.cell);
      const k::CompleteCage c = k::caged(t);
      char& st = out.state[static_cast<size_t>(iy) * n + ix];
      st = c.status == k::CompleteStatus::Collides ? 'o' : c.caged() ? 'c' : 'e';
      out.caged += st == 'c';
    }
  const double scale = scene.frame.scale();
  out.x0 = scene.frame.origin()[0].value + scale * out.x0;
  out.y0 = scene.frame.origin()[1].value + scale * out.y0;
  out.cell *= scale;
  return out;
}

Svg capture_region_picture(const k::Scene& s, const CaptureRegion& r, const std::string& caption) {
  const double side = r.cell * r.n;
  const double margin = label_margin(r.x0 + side / 2, r.y0 + side / 2, side);
  Svg svg(520 + margin + 280, 520 + 2 * margin, r.x0, r.x0 + side, r.y0, r.y0 + side, margin, 280);
  svg.axes("x", "y");
  svg.begin_clip();
  for (int iy = 0; iy < r.n; ++iy)
    for (int ix = 0; ix < r.n; ++ix) {
      const char st = r.state[static_cast<size_t>(iy) * r.n + ix];
      if (st != 'c') continue;
      const double x = r.x0 + ix * r.cell, y = r.y0 + iy * r.cell;
      svg.polygon({{x, y}, {x + r.cell, y}, {x + r.cell, y + r.cell}, {x, y + r.cell}}, "fill:#9ecae1;stroke:none");
    }
  k::Scene shown = s;
  draw_scene(svg, shown, "", false);
  for (int i = 0; i < 3; ++i) {
    if (i == r.free_disc) continue;
    if (s.disc_radius > 0)
      svg.circle(s.discs[i].x(), s.discs[i].y(), s.disc_radius, std::string("fill:") + kDiscColour[i] + ";fill-opacity:0.5");
    svg.dot(s.discs[i].x(), s.discs[i].y(), 4, std::string("fill:") + kDiscColour[i]);
  }
  svg.end_clip();
  svg.scale_bar();
  char b[160];
  std::snprintf(b, sizeof b, "%ld of %d cells", r.caged, r.n * r.n);
  svg.legend({{"fill:#9ecae1", std::string("disc ") + std::to_string(r.free_disc) + " here: caged", true},
              {"fill:#f2e6c9;stroke:#8a6d3b", "object", true},
              {std::string("fill:") + kDiscColour[(r.free_disc + 1) % 3], "fixed disc " + std::to_string((r.free_disc + 1) % 3), true},
              {std::string("fill:") + kDiscColour[(r.free_disc + 2) % 3], "fixed disc " + std::to_string((r.free_disc + 2) % 3), true}},
             b);
  svg.text_px(10, 20, caption, "font-size:14px");
  return svg;
}

}  // namespace ics::figures
