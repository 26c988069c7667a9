// Quadruple-precision oracle: decimal texts parsed straight to __float128, slice and enclosure by
// line intersections, arcs by bisection, margins by sampling and golden section.
#include "hp_oracle.hpp"

extern "C" {
#include <quadmath.h>
}

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace ics::oracle {
namespace {
using F = __float128;
struct P {
  F x, y;
};
P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
P operator*(F s, P a) { return {s * a.x, s * a.y}; }
F dot(P a, P b) { return a.x * b.x + a.y * b.y; }
F cross(P a, P b) { return a.x * b.y - a.y * b.x; }
P rot(F t, P v) { return {cosq(t) * v.x - sinq(t) * v.y, sinq(t) * v.x + cosq(t) * v.y}; }

F parse(const std::string& t) {
  const size_t slash = t.find('/');
  if (slash == std::string::npos) return strtoflt128(t.c_str(), nullptr);
  return strtoflt128(t.substr(0, slash).c_str(), nullptr) / strtoflt128(t.substr(slash + 1).c_str(), nullptr);
}

struct Geometry {
  std::vector<P> poly;
  F r;
  std::array<int, 3> edges;
  std::array<P, 3> a, b, n;  // edge ends and unit inward normals
};

/// Lines of the three discs at theta: (R n_i) . t = h_i; returns the slack of line 2 at the
/// crossing of lines 0 and 1 (>= 0: slice non-empty) and the smallest enclosure margin.
void slice(const Geometry& g, const std::array<P, 3>& q, F th, F* slack, F* margin) {
  std::array<P, 3> N;
  std::array<F, 3> h;
  for (int i = 0; i < 3; ++i) {
    N[i] = rot(th, g.n[i]);
    h[i] = dot(N[i], q[i]) - (dot(g.n[i], g.a[i]) - g.r);
  }
  auto meet = [&](int i, int j) {
    const F det = cross(N[i], N[j]);
    return P{(h[i] * N[j].y - h[j] * N[i].y) / det, (N[i].x * h[j] - N[j].x * h[i]) / det};
  };
  const P t01 = meet(0, 1);
  *slack = (dot(g.n[2], g.a[2]) - g.r) - dot(N[2], q[2] - t01);
  F m = F(1e30);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const P t = meet(i, j);
      const P centre = rot(-th, q[i] - t);
      const P touch = centre + g.r * g.n[i];
      const P e = g.b[i] - g.a[i];
      const F len = sqrtq(dot(e, e));
      const F lambda = dot(touch - g.a[i], e) / (len * len);
      m = std::min(m, std::min(lambda, 1 - lambda) * len);
    }
  *margin = m;
}

F slack_at(const Geometry& g, const std::array<P, 3>& q, F th) {
  F s, m;
  slice(g, q, th, &s, &m);
  return s;
}
F margin_at(const Geometry& g, const std::array<P, 3>& q, F th) {
  F s, m;
  slice(g, q, th, &s, &m);
  return m;
}

/// Smallest margin on the feasible arc, or -inf when the slice is empty at every orientation.
F min_margin(const Geometry& g, const std::array<P, 3>& q) {
  const F pi = acosq(F(-1));
  // The slack is a first harmonic in theta: find its maximum by sampling and golden section.
  F best = -F(1e30), bt = 0;
  for (int i = 0; i < 360; ++i) {
    const F th = -pi + 2 * pi * i / 360;
    const F v = slack_at(g, q, th);
    if (v > best) best = v, bt = th;
  }
  F lo = bt - 2 * pi / 360, hi = bt + 2 * pi / 360;
  const F gr = (sqrtq(F(5)) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const F c = hi - gr * (hi - lo), d = lo + gr * (hi - lo);
    if (slack_at(g, q, c) > slack_at(g, q, d)) hi = d;
    else lo = c;
  }
  const F top = F(0.5) * (lo + hi);
  if (slack_at(g, q, top) < 0) return -F(1e30);
  auto end = [&](F dir) {
    F in = 0, out = pi;
    for (int it = 0; it < 200; ++it) {
      const F m = F(0.5) * (in + out);
      (slack_at(g, q, top + dir * m) >= 0 ? in : out) = m;
    }
    return in;
  };
  const F a = top - end(-1), b = top + end(1);
  // Margins: samples over the arc, then golden section around the smallest sample.
  const int n = 600;
  F mbest = F(1e30);
  int bi = 0;
  for (int i = 0; i <= n; ++i) {
    const F v = margin_at(g, q, a + (b - a) * i / n);
    if (v < mbest) mbest = v, bi = i;
  }
  F l = a + (b - a) * std::max(0, bi - 1) / n, h = a + (b - a) * std::min(n, bi + 1) / n;
  for (int it = 0; it < 200; ++it) {
    const F c = h - gr * (h - l), d = l + gr * (h - l);
    if (margin_at(g, q, c) < margin_at(g, q, d)) h = d;
    else l = c;
  }
  return std::min(mbest, margin_at(g, q, F(0.5) * (l + h)));
}
}  // namespace

bool hp_step_caged(const io::PlanSpec& plan, int samples, double* smallest) {
  Geometry g;
  for (const auto& v : plan.scene.polygon) g.poly.push_back({parse(v[0].text), parse(v[1].text)});
  g.r = parse(plan.scene.disc_radius.text);
  g.edges = plan.scene.contact_edges;
  const size_t nv = g.poly.size();
  for (int i = 0; i < 3; ++i) {
    g.a[i] = g.poly[g.edges[i]];
    g.b[i] = g.poly[(g.edges[i] + 1) % nv];
    const P e = g.b[i] - g.a[i];
    const F len = sqrtq(dot(e, e));
    g.n[i] = {-e.y / len, e.x / len};
  }
  std::array<P, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = {parse((*plan.scene.discs)[i][0].text), parse((*plan.scene.discs)[i][1].text)};
  const auto& st = plan.steps.at(0);
  const P from = q[st.disc], to{parse(st.to[0].text), parse(st.to[1].text)};
  F worst = F(1e30);
  for (int i = 0; i <= samples; ++i) {
    q[st.disc] = from + (F(i) / samples) * (to - from);
    worst = std::min(worst, min_margin(g, q));
  }
  if (smallest) *smallest = static_cast<double>(worst);
  return worst >= 0;
}

}  // namespace ics::oracle
