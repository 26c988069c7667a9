// Scene and curve pictures drawn from the kernel's closed forms.
#include "ics/figures/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ics::figures {
namespace k = ics::kernel;
namespace {
constexpr double kPi = 3.14159265358979323846;
const char* kDiscColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void bounds(const k::Scene& s, double& x0, double& x1, double& y0, double& y1, bool with_discs) {
  x0 = y0 = INFINITY;
  x1 = y1 = -INFINITY;
  auto add = [&](const k::Vec2& p, double r) {
    x0 = std::min(x0, p.x() - r);
    x1 = std::max(x1, p.x() + r);
    y0 = std::min(y0, p.y() - r);
    y1 = std::max(y1, p.y() + r);
  };
  for (const auto& v : s.polygon) add(k::to_world(s.object_pose, v), 0);
  if (with_discs)
    for (const auto& d : s.discs) add(d, s.disc_radius);
}
}  // namespace

void draw_scene(Svg& svg, const k::Scene& s, const std::string& caption, bool with_discs) {
  std::vector<std::pair<double, double>> pts;
  for (const auto& v : s.polygon) {
    const k::Vec2 w = k::to_world(s.object_pose, v);
    pts.emplace_back(w.x(), w.y());
  }
  svg.polygon(pts, "fill:#f2e6c9;stroke:#8a6d3b;stroke-width:1.5");
  const double scale = k::diameter(s.polygon);
  for (int i = 0; i < 3 && with_discs; ++i) {
    const int e = s.contact_edges[i];
    const k::Vec2 a = k::to_world(s.object_pose, s.polygon[e]);
    const k::Vec2 b = k::to_world(s.object_pose, s.polygon[(e + 1) % s.polygon.size()]);
    svg.line(a.x(), a.y(), b.x(), b.y(), std::string("stroke:") + kDiscColour[i] + ";stroke-width:4;opacity:0.6");
    const k::Vec2 n = k::rotate(s.object_pose.theta, k::inward_normal(s.polygon, e));
    const k::Vec2 c = s.discs[i] + s.disc_radius * n;
    const k::Vec2 tip = c + 0.25 * scale * n;
    svg.arrow(c.x(), c.y(), tip.x(), tip.y(), kDiscColour[i]);
    if (s.disc_radius > 0)
      svg.circle(s.discs[i].x(), s.discs[i].y(), s.disc_radius,
                 std::string("fill:") + kDiscColour[i] + ";fill-opacity:0.35;stroke:" + kDiscColour[i]);
    svg.dot(s.discs[i].x(), s.discs[i].y(), 4, std::string("fill:") + kDiscColour[i]);
    // The label on the disc's far side from the object (along its edge's outward normal), so
    // that discs on different edges keep their labels apart (two discs level with each other,
    // labelled to their right, wrote one label over the other).
    // Where that side leaves no room before the plotting box's edge, above or below the disc.
    const k::Vec2 out = -n, at = s.discs[i] + s.disc_radius * out;
    const std::string label = "disc " + std::to_string(i) + " (edge " + std::to_string(e) + ")";
    const double width = 0.56 * 12 * static_cast<double>(label.size()), x = svg.px(at.x());
    auto fits = [&](int side) {
      const double x0 = side > 0 ? x + 7 : side < 0 ? x - 7 - width : x - width / 2;
      return x0 >= svg.box_left() && x0 + width <= svg.box_right();
    };
    int side = out.x() < -0.35 ? -1 : out.x() > 0.35 ? 1 : 0;
    if (!fits(side)) side = fits(0) ? 0 : x - svg.box_left() > svg.box_right() - x ? -1 : 1;
    const char* anchor = side < 0 ? "text-anchor:end;" : side > 0 ? "" : "text-anchor:middle;";
    const double dy = side != 0 ? (out.y() < -0.35 ? 16 : out.y() > 0.35 ? -8 : 4) : (out.y() < 0 ? 18 : -10);
    svg.text_px(x + 7 * side, svg.py(at.y()) + dy, label, std::string("font-size:12px;") + anchor + "fill:" + kDiscColour[i]);
  }
  svg.text_px(10, 20, caption, "font-size:14px");
}

Svg scene_picture(const k::Scene& s, const std::string& caption, double extra, bool with_discs) {
  double x0, x1, y0, y1;
  bounds(s, x0, x1, y0, y1, with_discs);
  const double pad = 0.15 * std::max(x1 - x0, y1 - y0) + extra;
  x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;
  const double w = x1 - x0, h = y1 - y0;
  const double W = 640, H = std::clamp(640 * h / w, 240.0, 960.0);
  // Equal scales on both axes.
  if (h / w > H / W) {
    const double nw = h * W / H;
    x0 -= (nw - w) / 2, x1 += (nw - w) / 2;
  } else {
    const double nh = w * H / W;
    y0 -= (nh - h) / 2, y1 += (nh - h) / 2;
  }
  Svg svg(W, H, x0, x1, y0, y1, 30);
  draw_scene(svg, s, caption, with_discs);
  return svg;
}

Svg curves_picture(const k::Scene& s, int kd, const k::Vec2& dir, const k::MaxIcsResult& res) {
  std::string why;
  const auto frame = k::make_cage_frame(s, &why);
  const k::CageFamily fam = k::cage_family(*frame, s.discs, kd, dir.normalized());
  // The physical branch: psi.b(theta) > 0, an open half circle between two asymptotes.
  const double centre = fam.psi.b.argmax();
  const double lo = centre - kPi / 2, hi = centre + kPi / 2;
  // delta range: from the curve's minimum down a little to well above the event.
  double dmin = INFINITY;
  double theta_min = centre;
  for (int i = 1; i < 2000; ++i) {
    const double th = lo + (hi - lo) * i / 2000.0;
    const double d = k::contact_curve(fam, th);
    if (d < dmin) dmin = d, theta_min = th;
  }
  const double top = res.status == k::MaxIcsStatus::Ok ? res.max_ics : 0.1 * k::diameter(s.polygon);
  const double span = std::max(top - dmin, 1e-3 * k::diameter(s.polygon));
  const double y0 = dmin - 0.4 * span, y1 = dmin + 2.5 * span;
  const double deg = 180 / kPi;
  Svg svg(1040, 580, lo * deg, hi * deg, y0, y1, 80, 260);
  svg.begin_clip();
  auto clip = [&](double d) { return std::clamp(d, y0 - span, y1 + span); };
  // Critical curves, thin, one colour per crossing pair.
  const char* pair_colour[6] = {"#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  for (int c = 0; c < 12; ++c) {
    const auto& m = fam.margin[c];
    const std::string style = std::string("stroke:") + pair_colour[c / 2] + ";stroke-width:1.2" +
                              (fam.condition[c].end ? ";stroke-dasharray:5,3" : "");
    if (m.is_vertical()) {
      for (double th : k::roots(m.a)) {
        for (double rep : {th - 2 * kPi, th, th + 2 * kPi})
          if (rep > lo && rep < hi) svg.line(rep * deg, y0, rep * deg, y1, style);
      }
      continue;
    }
    std::vector<std::pair<double, double>> pts;
    for (int i = 0; i <= 1200; ++i) {
      const double th = lo + (hi - lo) * i / 1200.0;
      const double b = m.b(th);
      const double d = b != 0 ? -m.a(th) / b : INFINITY;
      if (!std::isfinite(d) || d < y0 - span || d > y1 + span) {
        svg.polyline(pts, style);
        pts.clear();
        continue;
      }
      pts.emplace_back(th * deg, clip(d));
    }
    svg.polyline(pts, style);
  }
  // Contact curve, thick.
  std::vector<std::pair<double, double>> pts;
  for (int i = 1; i < 2000; ++i) {
    const double th = lo + (hi - lo) * i / 2000.0;
    const double d = k::contact_curve(fam, th);
    if (d > y1 + span) {
      svg.polyline(pts, "stroke:black;stroke-width:3");
      pts.clear();
      continue;
    }
    pts.emplace_back(th * deg, clip(d));
  }
  svg.polyline(pts, "stroke:black;stroke-width:3");
  svg.dot(theta_min * deg, dmin, 5, "fill:black");
  // Below the dot, clear of it and of the curve (which rises on both sides).
  svg.text_px(svg.px(theta_min * deg) + 8, svg.py(dmin) + 18, "minimum: immobilizing",
              "font-size:12px;paint-order:stroke;stroke:white;stroke-width:4px");
  if (res.status == k::MaxIcsStatus::Ok) {
    const double d = res.max_ics;
    // The critical range of orientations at delta = MaxICS, as a horizontal segment.
    const k::Arc arc = k::feasible_arc(fam, d);
    if (!arc.empty())
      svg.line(std::max(arc.lo(), lo) * deg, d, std::min(arc.hi(), hi) * deg, d, "stroke:#d62728;stroke-width:2.5");
    double th = res.event.theta;
    while (th < lo) th += 2 * kPi;
    while (th > hi) th -= 2 * kPi;
    svg.dot(th * deg, d, 6, "fill:#d62728");
    // Above the critical segment, not on it.
    svg.text_px(svg.px(th * deg) + 8, svg.py(d) - 10, "critical: MaxICS = " + fmt("%.6g", d),
                "font-size:12px;fill:#d62728;paint-order:stroke;stroke:white;stroke-width:4px");
  }
  svg.end_clip();
  // Legend beside the plot: one colour per crossing pair (i, j), the line of disc j crossing the
  // edge of disc i; solid for its edge end 0, dashed for end 1.
  std::vector<Svg::LegendEntry> entries{{"stroke:black;stroke-width:3", "contact curve"},
                                        {"fill:black", "minimum: immobilizing", true},
                                        {"stroke:#d62728;stroke-width:2.5", "orientations at MaxICS"}};
  for (int c = 0; c < 6; ++c) {
    const auto& cond = fam.condition[2 * c];
    entries.push_back({std::string("stroke:") + pair_colour[c] + ";stroke-width:2",
                       "disc " + std::to_string(cond.j) + " crossing the edge of disc " + std::to_string(cond.i)});
  }
  entries.push_back({"stroke:#555;stroke-width:1.2;stroke-dasharray:5,3", "dashed: past edge end 1"});
  svg.legend(entries, "critical curves");
  svg.axes("theta (degrees)", "delta (distance of disc " + std::to_string(kd) + ")");
  svg.text_px(80, 24,
              "Contact curve (thick, physical branch between the asymptotes) and critical curves (dashed: edge end 1)",
              "font-size:13px");
  return svg;
}

}  // namespace ics::figures
