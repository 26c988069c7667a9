// The complete caging test of a static configuration: the hole's orientation interval and its ends.
#include "ics/kernel/complete.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "complete_internal.hpp"

namespace ics::kernel {
namespace {
using complete_detail::OffsetSolver;
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Convex hull (counter-clockwise, no collinear points) by Andrew's monotone chain.
std::vector<Vec2> convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Vec2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}
}  // namespace

const char* to_string(Criterion c) { return c == Criterion::Ics ? "ics" : "complete"; }
const char* to_string(HoleEnd::Kind k) {
  switch (k) {
    case HoleEnd::Kind::Jam: return "jam";
    case HoleEnd::Kind::Opening: return "opening";
    case HoleEnd::Kind::Critical: return "critical";
    case HoleEnd::Kind::None: return "none";
  }
  return "?";
}
const char* to_string(CompleteStatus s) {
  switch (s) {
    case CompleteStatus::Caged: return "caged";
    case CompleteStatus::Escapes: return "escapes";
    case CompleteStatus::InvalidInput: return "invalid_input";
    case CompleteStatus::Collides: return "collides";
  }
  return "?";
}
const char* to_string(EscapeReason r) {
  switch (r) {
    case EscapeReason::None: return "none";
    case EscapeReason::PairApart: return "pair_apart";
    case EscapeReason::Triple: return "triple";
    case EscapeReason::OutsideHole: return "outside_hole";
    case EscapeReason::Opening: return "opening";
  }
  return "?";
}

CompleteSlices::CompleteSlices(const Scene& scene) {
  const size_t n = scene.polygon.size();
  centroid_ = Vec2::Zero();
  for (const Vec2& v : scene.polygon) centroid_ += v;
  centroid_ /= static_cast<double>(n);
  for (const Vec2& v : scene.polygon) poly_.push_back(v - centroid_);
  for (size_t e = 0; e < n; ++e) {
    const Vec2 t = (poly_[(e + 1) % n] - poly_[e]).normalized();
    normals_.push_back(Vec2(t.y(), -t.x()));
    offsets_.push_back(normals_.back().dot(poly_[e]));
  }
  std::vector<Vec2> d;
  for (const Vec2& a : poly_)
    for (const Vec2& b : poly_) d.push_back(a - b);
  diff_ = convex_hull(d);
  const size_t m = diff_.size();
  for (size_t e = 0; e < m; ++e) {
    const Vec2 t = (diff_[(e + 1) % m] - diff_[e]).normalized();
    diff_normals_.push_back(Vec2(t.y(), -t.x()));
    diff_offsets_.push_back(diff_normals_.back().dot(diff_[e]));
  }
  origin_ = to_world(scene.object_pose, centroid_);
  for (int i = 0; i < 3; ++i) discs_[i] = scene.discs[i] - origin_;
  set_jam_lipschitz();
  r_ = scene.disc_radius;
  diam_ = kernel::diameter(poly_);
}

void CompleteSlices::set_jam_lipschitz() {
  Vec2 mean = Vec2::Zero();
  for (int i = 0; i < 3; ++i) mean += discs_[i] / 3.0;
  jam_lip_ = 0;
  for (int i = 0; i < 3; ++i) jam_lip_ = std::max(jam_lip_, (discs_[i] - mean).norm());
}

CompleteSlices CompleteSlices::with_disc(int k, const Vec2& world) const {
  CompleteSlices out = *this;
  out.discs_[k] = world - origin_;
  out.set_jam_lipschitz();
  return out;
}

double CompleteSlices::diff_distance(const Vec2& x) const {
  // Outside, the farthest line is the nearest edge's or the nearest vertex is one of its ends
  // (the argument of OffsetSolver::sd, offset_fit.cpp), on P - P's lines.
  const OffsetSolver solver{diff_, diff_normals_, diff_offsets_, {}, diam_, {}};
  return solver.sd(x, nullptr, nullptr);
}

double CompleteSlices::polygon_distance(const Vec2& x, bool* vertex, int* index) const {
  const OffsetSolver solver{poly_, normals_, offsets_, {}, diam_, {}};
  return solver.sd(x, vertex, index);
}

double CompleteSlices::pair_margin(int i, int j, double theta) const {
  return r_ - 0.5 * diff_distance(rotate(-theta, discs_[i] - discs_[j]));
}
double CompleteSlices::pair_first_level(int i, int j, double from, double sigma, double level, double length) const {
  const Vec2 d = discs_[i] - discs_[j];
  const double rho = d.norm(), ell = 2 * (r_ - level);  // pair_margin = level  <=>  sd(x, P - P) = ell
  const double tol = 1e-9 * diam_;
  const double base = std::atan2(d.y(), d.x());          // x(theta) = R(-theta) d has angle base - theta
  if (rho == 0) return INFINITY;
  std::vector<Vec2> pts;
  const size_t m = diff_.size();
  for (size_t e = 0; e < m; ++e) {
    const Vec2 a = diff_[e], b = diff_[(e + 1) % m];
    const Vec2 t = (b - a).normalized(), nrm(t.y(), -t.x());
    const double h = nrm.dot(a) + ell;  // the offset line n . x = h
    if (std::abs(h) <= rho) {
      const double w = std::sqrt(std::max(0.0, rho * rho - h * h));
      pts.push_back(h * nrm + w * t), pts.push_back(h * nrm - w * t);
    }
    if (ell > 0) {  // the circle of radius ell around vertex a meets |x| = rho
      const double c = a.norm();
      if (c > 0 && std::abs(rho - ell) <= c && c <= rho + ell) {
        const double along = (c * c + rho * rho - ell * ell) / (2 * c);
        const double off = std::sqrt(std::max(0.0, rho * rho - along * along));
        const Vec2 u = a / c, v(-u.y(), u.x());
        pts.push_back(along * u + off * v), pts.push_back(along * u - off * v);
      }
    }
  }
  double best = INFINITY;
  for (const Vec2& x : pts) {
    if (std::abs(diff_distance(x) - ell) > tol) continue;
    double theta = base - std::atan2(x.y(), x.x());
    double t = sigma * (theta - from);
    t = std::fmod(t, 2 * M_PI);
    if (t < 0) t += 2 * M_PI;
    if (t <= length) best = std::min(best, t);
  }
  return best;
}

double CompleteSlices::pair_lipschitz(int i, int j) const { return 0.5 * (discs_[i] - discs_[j]).norm(); }

OffsetFit CompleteSlices::fit(double theta, const std::vector<int>& which, const FitHint* hint) const {
  return fit(theta, which.data(), static_cast<int>(which.size()), hint);
}

OffsetFit CompleteSlices::fit(double theta, const int* which, int count, const FitHint* hint) const {
  OffsetSolver solver{poly_, normals_, offsets_, {}, diam_, {}};
  // R(-theta) once (the fit's callers evaluate it millions of times).
  const double c = std::cos(theta), s = std::sin(theta);
  auto turn_back = [&](const Vec2& v) { return Vec2(c * v.x() + s * v.y(), -s * v.x() + c * v.y()); };
  Vec2 mean = Vec2::Zero();
  for (int k = 0; k < count; ++k) solver.points.push_back(turn_back(discs_[which[k]])), mean += solver.points.back();
  complete_detail::Piece basis[3];
  int basis_size = 0;
  if (hint && hint->set)
    for (const FeatureContact& c : hint->basis)
      for (int k = 0; k < count; ++k)
        if (which[k] == c.disc) {
          if (basis_size < 3) basis[basis_size] = {k, c.vertex, c.index};
          ++basis_size;  // more than three: not a basis the solver tries
        }
  OffsetFit f = solver.solve(hint && hint->set ? turn_back(hint->tau) : Vec2(mean / static_cast<double>(count)),
                             basis_size ? basis : nullptr, basis_size);
  for (auto& c : f.contacts) c.disc = which[c.disc];
  return f;
}

double CompleteSlices::jam_margin(double theta, OffsetFit* out, FitHint* hint) const {
  static constexpr int all[3] = {0, 1, 2};
  OffsetFit f = fit(theta, all, 3, hint);
  if (hint) {
    hint->tau = rotate(theta, f.u);
    hint->basis = f.contacts;  // copy-assigned: reuses the hint's storage
    hint->set = true;
  }
  const double margin = f.s - r_;
  if (out) *out = std::move(f);
  return margin;
}

Pose CompleteSlices::scene_pose(const Vec2& tau, double theta) const {
  const Vec2 t = origin_ + tau - rotate(theta, centroid_);
  return {t.x(), t.y(), theta};
}

double CompleteSlices::clearance(const Vec2& tau, double theta) const {
  double c = INFINITY;
  for (const Vec2& q : discs_) c = std::min(c, signed_distance(poly_, rotate(-theta, q - tau)) - r_);
  return c;
}

double CompleteSlices::deepest_hole(double lo, double hi, int iterations) const {
  const double g = (std::sqrt(5.0) - 1) / 2;
  // Each fit starts from the previous one's basis (the points close in on each other, and a cold
  // fit's local search costs ~50 times a warm one).
  FitHint hint;
  double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
  double fc = jam_margin(c, nullptr, &hint), fd = jam_margin(d, nullptr, &hint);
  for (int it = 0; it < iterations && hi - lo > 1e-15; ++it) {
    if (fc > fd) hi = d, d = c, fd = fc, c = hi - g * (hi - lo), fc = jam_margin(c, nullptr, &hint);
    else lo = c, c = d, fc = fd, d = lo + g * (hi - lo), fd = jam_margin(d, nullptr, &hint);
  }
  return 0.5 * (lo + hi);
}

bool CompleteSlices::in_hole(const Vec2& tau, double theta) const {
  const Vec2 u = rotate(-theta, tau);
  Vec2 p[3];
  const int pairs[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (int k = 0; k < 3; ++k) {
    const OffsetFit f = fit(theta, {pairs[k][0], pairs[k][1]});
    if (!(f.s < r_)) return false;
    p[k] = f.u;
  }
  const double a = cross(p[1] - p[0], u - p[0]), b = cross(p[2] - p[1], u - p[1]), c = cross(p[0] - p[2], u - p[2]);
  return (a > 0 && b > 0 && c > 0) || (a < 0 && b < 0 && c < 0);
}

namespace {
constexpr int kPairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};

struct ScanEnd {
  HoleEnd end;
  double jam_at_end = 0.0;
};

/// Walks from theta0 in direction sigma until the hole closes (jam margin reaches zero) or a pair
/// separates (pair margin reaches zero), for at most `limit` radians. The pairs' first zero is
/// found in closed form, the jam margin's by walk_jam up to it.
ScanEnd scan(const CompleteSlices& sl, double theta0, double sigma, double limit, double tol_jam, double tol_pair,
             int* evaluations, complete_detail::SecantCheck check) {
  ScanEnd out;
  double t_pair = INFINITY;
  int pair = -1;
  for (int k = 0; k < 3; ++k) {
    const double t = sl.pair_first_level(kPairs[k][0], kPairs[k][1], theta0, sigma, tol_pair, limit);
    if (t < t_pair) t_pair = t, pair = k;
  }
  const double end = std::min(t_pair, limit);
  // Covered: the walk starts at the object's orientation, often near the peak of its hole, where
  // a secant step can land past a jam band in the next hole (a hexagon's interval was reported
  // 1.5 rad too wide, across a band 0.11 deep).
  // The static test's walks (Covered) step by the margin's lower bound too (walk_jam's
  // `bounded`); hole_interval's (Sampled) keep Lipschitz steps: the certifier's slabs.
  const complete_detail::JamWalk w = complete_detail::walk_jam(sl, theta0, sigma, end, 0.0, tol_jam, 1.0, evaluations,
                                                               nullptr, check,
                                                               check == complete_detail::SecantCheck::Covered);
  if (std::isfinite(w.t)) {
    out.end.kind = HoleEnd::Kind::Jam;
    out.end.theta = theta0 + sigma * w.t;
    out.end.contacts = w.fit.contacts;
    out.jam_at_end = w.value;
    return out;
  }
  out.jam_at_end = w.value;
  out.end.theta = theta0 + sigma * end;
  if (t_pair > limit) {
    out.end.kind = HoleEnd::Kind::None;
    return out;
  }
  out.end.kind = w.value <= tol_pair ? HoleEnd::Kind::Critical : HoleEnd::Kind::Opening;
  out.end.i = kPairs[pair][0], out.end.j = kPairs[pair][1];
  if (out.end.kind == HoleEnd::Kind::Critical) out.end.contacts = w.fit.contacts;
  return out;
}

/// The smallest pair margin over [lo, hi] (every pair); writes the pair and where. A pair margin
/// is r - sd(x, P - P) / 2 with x = R(-theta)(Q_i - Q_j) on a circle; sd along the circle is
/// largest only where x points along an edge normal of P - P (an edge's line) or away from one
/// of its vertices (a vertex's distance): those orientations and the two ends are the candidates.
double min_pair_margin(const CompleteSlices& sl, double lo, double hi, int* pair, double* at) {
  double best = INFINITY;
  const std::vector<Vec2>& diff = sl.difference_body();
  for (int k = 0; k < 3; ++k) {
    const int i = kPairs[k][0], j = kPairs[k][1];
    const Vec2 d = sl.discs()[i] - sl.discs()[j];
    const double base = std::atan2(d.y(), d.x());
    std::vector<double> cand{lo, hi};
    const size_t m = diff.size();
    for (size_t e = 0; e < m; ++e) {
      const Vec2 t = diff[(e + 1) % m] - diff[e];
      for (const Vec2& dir : {Vec2(t.y(), -t.x()), Vec2(-diff[e])}) {
        // x(theta) has angle base - theta: theta = base - angle(dir) + 2 pi k inside [lo, hi].
        double th = base - std::atan2(dir.y(), dir.x());
        th = lo + std::fmod(th - lo, 2 * M_PI);
        if (th < lo) th += 2 * M_PI;
        if (th <= hi) cand.push_back(th);
      }
    }
    for (double th : cand) {
      const double v = sl.pair_margin(i, j, th);
      if (v < best) best = v, *pair = k, *at = th;
    }
  }
  return best;
}
}  // namespace

double scene_rounding(const Scene& scene) {
  double magnitude = std::max(std::abs(scene.object_pose.x), std::abs(scene.object_pose.y));
  for (const Vec2& q : scene.discs) magnitude = std::max({magnitude, std::abs(q.x()), std::abs(q.y())});
  double reach = 0;
  for (const Vec2& v : scene.polygon) reach = std::max(reach, v.norm());
  return 16 * std::numeric_limits<double>::epsilon() * (magnitude + reach);
}

namespace {
/// The object's orientation interval of the hole around theta0 and the kind of its ends (the
/// translation matters only with check_hole: the object must then be in the hole).
CompleteCage orientation_interval(const CompleteSlices& sl, double theta0, double tol, double crit, bool check_hole,
                                  complete_detail::SecantCheck check);
}  // namespace

CompleteCage caged(const Scene& scene, const CompleteOptions& options) {
  CompleteCage out;
  if (auto err = validate_polygon(scene.polygon)) {
    out.message = err->to_string();
    return out;
  }
  if (!(scene.disc_radius >= 0) || !std::isfinite(scene.disc_radius)) {
    out.message = "disc_radius: must be finite and >= 0";
    return out;
  }
  const CompleteSlices sl(scene);
  const double d = sl.diameter();
  const double rounding = scene_rounding(scene);
  const double tol = std::max(options.contact_tolerance * d, rounding);
  const double crit = std::max(options.critical_tolerance * d, rounding);
  const double theta0 = scene.object_pose.theta;
  if (sl.clearance(Vec2::Zero(), theta0) < -tol) {
    out.status = CompleteStatus::Collides;
    out.message = "a disc overlaps the object at its pose";
    return out;
  }
  return orientation_interval(sl, theta0, tol, crit, true, complete_detail::SecantCheck::Covered);
}

CompleteCage hole_interval(const Scene& scene, double theta, const CompleteOptions& options) {
  CompleteCage out;
  if (auto err = validate_polygon(scene.polygon)) {
    out.message = err->to_string();
    return out;
  }
  const CompleteSlices sl(scene);
  const double d = sl.diameter(), rounding = scene_rounding(scene);
  return orientation_interval(sl, theta, std::max(options.contact_tolerance * d, rounding),
                              std::max(options.critical_tolerance * d, rounding), false,
                              complete_detail::SecantCheck::Sampled);
}

namespace {
CompleteCage orientation_interval(const CompleteSlices& sl, double theta0, double tol, double crit, bool check_hole,
                                  complete_detail::SecantCheck check) {
  CompleteCage out;
  out.status = CompleteStatus::Escapes;
  out.lo = out.hi = theta0;
  for (int k = 0; k < 3; ++k) {
    if (sl.pair_margin(kPairs[k][0], kPairs[k][1], theta0) <= 0) {
      out.reason = EscapeReason::PairApart;
      out.lower.kind = out.upper.kind = HoleEnd::Kind::Opening;
      out.lower.i = out.upper.i = kPairs[k][0], out.lower.j = out.upper.j = kPairs[k][1];
      out.message = "the object passes between discs " + std::to_string(kPairs[k][0]) + " and " +
                    std::to_string(kPairs[k][1]) + " at its orientation";
      return out;
    }
  }
  OffsetFit fit0;
  const double jam0 = sl.jam_margin(theta0, &fit0);
  out.evaluations = 1;
  if (jam0 < -tol) {
    out.reason = EscapeReason::Triple;
    out.message = "no hole at the object's orientation: one translate of the object meets all three discs";
    return out;
  }
  if (check_hole && jam0 > tol && !sl.in_hole(Vec2::Zero(), theta0)) {
    out.reason = EscapeReason::OutsideHole;
    out.message = "the object is outside the discs' hole";
    return out;
  }
  const double two_pi = 2 * M_PI;
  const ScanEnd up = scan(sl, theta0, +1, two_pi, tol, crit, &out.evaluations, check);
  ScanEnd down;
  if (up.end.kind == HoleEnd::Kind::None) {
    out.whole_circle = true;
    down = up;
    down.end.theta = theta0 - two_pi;
  } else {
    down = scan(sl, theta0, -1, two_pi - (up.end.theta - theta0), tol, crit, &out.evaluations, check);
  }
  out.lo = down.end.theta, out.hi = up.end.theta;
  out.lower = down.end, out.upper = up.end;
  const bool lower_ok = down.end.kind != HoleEnd::Kind::Opening, upper_ok = up.end.kind != HoleEnd::Kind::Opening;
  if (lower_ok && upper_ok) {
    out.status = CompleteStatus::Caged;
    int pair = 0;
    out.margin = std::max(0.0, min_pair_margin(sl, out.lo, out.hi, &pair, &out.margin_theta));
    if (up.end.kind == HoleEnd::Kind::Critical || down.end.kind == HoleEnd::Kind::Critical) out.margin = 0;
    out.margin_pair = {kPairs[pair][0], kPairs[pair][1]};
    out.message = out.whole_circle ? "caged: the hole exists at every orientation" : "caged: both ends of the interval are jams";
  } else {
    out.reason = EscapeReason::Opening;
    const ScanEnd& o = upper_ok ? down : up;
    out.margin = -std::max(0.0, o.jam_at_end);
    out.message = "escapes: the hole opens between discs " + std::to_string(o.end.i) + " and " + std::to_string(o.end.j) +
                  " at theta = " + std::to_string(o.end.theta);
  }
  return out;
}

}  // namespace

}  // namespace ics::kernel
