// Plan pictures drawn from the plan's steps and nominal poses.
#include "ics/figures/plan_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ics/io/error.hpp"
#include "ics/figures/svg.hpp"

namespace ics::figures {
namespace k = ics::kernel;
using planner::Plan;
namespace {
const char* kDiscColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};

/// Scene after the first n steps of the plan.
k::Scene state_after(const Plan& plan, int n) {
  k::Scene s = plan.start;
  for (int i = 0; i < n && i < static_cast<int>(plan.steps.size()); ++i) {
    s.discs[plan.steps[i].disc] = plan.steps[i].to;
    s.object_pose = plan.steps[i].object_pose;
  }
  return s;
}

void extent(const Plan& plan, double& x0, double& x1, double& y0, double& y1) {
  x0 = y0 = INFINITY;
  x1 = y1 = -INFINITY;
  for (int n = 0; n <= static_cast<int>(plan.steps.size()); ++n) {
    const k::Scene s = state_after(plan, n);
    for (const auto& v : s.polygon) {
      const k::Vec2 w = k::to_world(s.object_pose, v);
      x0 = std::min(x0, w.x()), x1 = std::max(x1, w.x()), y0 = std::min(y0, w.y()), y1 = std::max(y1, w.y());
    }
    for (const auto& d : s.discs) {
      x0 = std::min(x0, d.x() - s.disc_radius), x1 = std::max(x1, d.x() + s.disc_radius);
      y0 = std::min(y0, d.y() - s.disc_radius), y1 = std::max(y1, d.y() + s.disc_radius);
    }
  }
  const double pad = 0.08 * std::max(x1 - x0, y1 - y0);
  x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;
}

void draw_config(Svg& svg, const k::Scene& s, double opacity, bool discs) {
  std::vector<std::pair<double, double>> pts;
  for (const auto& v : s.polygon) {
    const k::Vec2 w = k::to_world(s.object_pose, v);
    pts.emplace_back(w.x(), w.y());
  }
  char style[160];
  std::snprintf(style, sizeof style, "fill:#f2e6c9;fill-opacity:%.2f;stroke:#8a6d3b;stroke-opacity:%.2f;stroke-width:1.2",
                opacity, std::min(1.0, opacity + 0.3));
  svg.polygon(pts, style);
  if (!discs) return;
  for (int i = 0; i < 3; ++i) {
    if (s.disc_radius > 0)
      svg.circle(s.discs[i].x(), s.discs[i].y(), s.disc_radius,
                 std::string("fill:") + kDiscColour[i] + ";fill-opacity:0.35;stroke:" + kDiscColour[i]);
    svg.dot(s.discs[i].x(), s.discs[i].y(), 3.5, std::string("fill:") + kDiscColour[i]);
  }
}
}  // namespace

std::string plan_snapshots_svg(const planner::PlanResult& r, const std::string& caption) {
  double x0, x1, y0, y1;
  extent(r.plan, x0, x1, y0, y1);
  const double W = 1200, plotw = 900, H = std::clamp(plotw * (y1 - y0) / (x1 - x0) + 60, 320.0, 1200.0);
  Svg svg(W, H, x0, x1, y0, y1, 30, W - plotw - 30);
  const auto& imm = r.immobilized_after;
  // Many configurations merge into one blob: draw at most 40 (every k-th, the last always).
  const size_t every = std::max<size_t>(1, (imm.size() + 39) / 40);
  size_t drawn = 0;
  for (size_t i = 0; i < imm.size(); ++i) {
    if (i % every != 0 && i + 1 != imm.size()) continue;
    const k::Scene s = state_after(r.plan, imm[i] + 1);
    draw_config(svg, s, 0.15 + 0.5 * (i + 1) / imm.size(), i + 1 == imm.size());
    ++drawn;
  }
  draw_config(svg, r.plan.start, 0.25, true);
  // Start and end markers at the object's centroid, and the disc numbers at the start.
  auto centroid = [](const k::Scene& s) {
    double cx = 0, cy = 0;
    for (const auto& v : s.polygon) {
      const k::Vec2 w = k::to_world(s.object_pose, v);
      cx += w.x(), cy += w.y();
    }
    const double n = static_cast<double>(s.polygon.size());
    return k::Vec2(cx / n, cy / n);
  };
  const k::Scene last = state_after(r.plan, static_cast<int>(r.plan.steps.size()));
  const k::Vec2 a = centroid(r.plan.start), b = centroid(last);
  svg.dot(a.x(), a.y(), 5, "fill:white;stroke:#333;stroke-width:2");
  svg.dot(b.x(), b.y(), 5, "fill:#1a7f37;stroke:#1a7f37");
  for (int i = 0; i < 3; ++i)
    svg.text_px(svg.px(r.plan.start.discs[i].x()) + 6, svg.py(r.plan.start.discs[i].y()) - 6, std::to_string(i),
                std::string("font-size:12px;fill:") + kDiscColour[i]);
  svg.scale_bar();
  std::vector<Svg::LegendEntry> legend{
      {"fill:#f2e6c9;stroke:#8a6d3b", "object, immobilized (darker: later)", true},
      {"fill:white;stroke:#333;stroke-width:2", "start (centroid)", true},
      {"fill:#1a7f37", "end (centroid)", true}};
  for (int i = 0; i < 3; ++i) legend.push_back({std::string("fill:") + kDiscColour[i], "disc " + std::to_string(i), true});
  svg.legend(legend, drawn < imm.size() ? std::to_string(drawn) + " of " + std::to_string(imm.size()) + " configurations"
                                        : std::to_string(imm.size()) + " configurations");
  svg.text_px(10, 20, caption, "font-size:14px");
  return svg.str();
}

std::string plan_picture(const io::PlanSpec& spec, const std::string& caption) {
  planner::PlanResult r;
  r.plan.start = io::to_kernel(spec.scene);
  if (auto e = k::validate_polygon(r.plan.start.polygon)) throw io::InputError("scene." + e->field, e->message);
  bool labelled = false;
  for (size_t i = 0; i < spec.steps.size(); ++i) {
    const io::StepSpec& w = spec.steps[i];
    planner::Step st;
    st.disc = w.disc;
    st.to = k::Vec2(w.to[0].value, w.to[1].value);
    st.label = w.label;
    st.approach = w.approach;
    st.object_pose = i > 0 ? r.plan.steps[i - 1].object_pose : r.plan.start.object_pose;
    if (w.object_pose) st.object_pose = {(*w.object_pose)[0].value, (*w.object_pose)[1].value, (*w.object_pose)[2].value};
    r.plan.steps.push_back(st);
    if (w.label.find(" close ") != std::string::npos || w.label.find(" push ") != std::string::npos) {
      r.immobilized_after.push_back(static_cast<int>(i));
      labelled = true;
    }
  }
  if (!labelled)
    for (size_t i = 0; i < spec.steps.size(); ++i)
      if (!spec.steps[i].approach) r.immobilized_after.push_back(static_cast<int>(i));
  return plan_snapshots_svg(r, caption + ": " + std::to_string(spec.steps.size()) + " steps");
}

std::string plan_stages_svg(const Plan& plan, int first, int last, const std::string& caption) {
  const int panels = last - first + 2;
  const int cols = std::min(panels, 4), rows = (panels + cols - 1) / cols;
  // Common frame around the configurations shown.
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int n = first; n <= last + 1; ++n) {
    const k::Scene s = state_after(plan, n);
    for (const auto& v : s.polygon) {
      const k::Vec2 w = k::to_world(s.object_pose, v);
      x0 = std::min(x0, w.x()), x1 = std::max(x1, w.x()), y0 = std::min(y0, w.y()), y1 = std::max(y1, w.y());
    }
    for (const auto& d : s.discs)
      x0 = std::min(x0, d.x()), x1 = std::max(x1, d.x()), y0 = std::min(y0, d.y()), y1 = std::max(y1, d.y());
  }
  const double pad = 0.15 * std::max(x1 - x0, y1 - y0);
  x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;
  const double pw = 280, ph = std::clamp(280 * (y1 - y0) / (x1 - x0), 150.0, 420.0);
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << cols * pw << "\" height=\"" << rows * ph + 30
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"20\" style=\"font-family:sans-serif;font-size:14px\">" << caption << "</text>\n";
  for (int p = 0; p < panels; ++p) {
    const int n = first + p;  // state after n steps
    Svg svg(pw, ph, x0, x1, y0, y1, 12);
    const k::Scene s = state_after(plan, n);
    if (p > 0) {
      const auto& st = plan.steps[n - 1];
      const k::Scene before = state_after(plan, n - 1);
      svg.arrow(before.discs[st.disc].x(), before.discs[st.disc].y(), st.to.x(), st.to.y(), "#444");
    }
    draw_config(svg, s, 0.8, true);
    svg.text_px(8, ph - 8, p == 0 ? "start" : plan.steps[n - 1].label, "font-size:11px");
    svg.raw("<rect width=\"" + std::to_string(pw) + "\" height=\"" + std::to_string(ph) + "\" style=\"fill:none;stroke:#ccc\"/>\n");
    out << svg.embedded((p % cols) * pw, 30 + (p / cols) * ph);
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace ics::figures
