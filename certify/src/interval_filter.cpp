// The filter stage: interval coefficients, Bernstein root isolation on [0, 1], interval signs at
// the cells' samples and ends (CGAL's filtered-predicate design; FILTER.md).
#include "interval_filter.hpp"

#include <gmp.h>

#include <algorithm>
#include <cmath>

#include "cross_check.hpp"

namespace ics::certify::exact {
namespace {

int strict_sign(const Iv& x) { return x.inf() > 0 ? 1 : x.sup() < 0 ? -1 : 0; }

/// Sign variations of the coefficients, or -1 when one of them has no decided sign.
int variations(const Bernstein& p) {
  int v = 0, last = 0;
  for (int i = 0; i <= p.n; ++i) {
    const int s = strict_sign(p.b[i]);
    if (s == 0) return -1;
    if (last != 0 && s != last) ++v;
    last = s;
  }
  return v;
}

/// Bernstein coefficients on [0, 1] of a polynomial in the power basis:
/// b_k = sum_{i <= k} C(k, i) / C(n, i) a_i.
Bernstein to_bernstein(const PolyT<Iv>& a) {
  const int n = static_cast<int>(a.size()) - 1;
  if (n > 8) throw Undecided{};
  auto binom = [](int m, int k) {
    double r = 1;
    for (int i = 1; i <= k; ++i) r = r * (m - k + i) / i;  // exact for the small degrees here
    return r;
  };
  Bernstein out;
  out.n = n;
  for (int k = 0; k <= n; ++k) {
    Iv sum(0);
    for (int i = 0; i <= k; ++i) sum += Iv(binom(k, i)) / Iv(binom(n, i)) * a[i];
    out.b[k] = sum;
  }
  return out;
}

/// de Casteljau at the midpoint: the coefficients on the left and right halves.
void halve(const Bernstein& p, Bernstein& left, Bernstein& right) {
  const int n = p.n;
  std::array<Iv, 9> t = p.b;
  left.n = right.n = n;
  left.b[0] = t[0];
  right.b[n] = t[n];
  for (int r = 1; r <= n; ++r) {
    for (int i = 0; i + r <= n; ++i) t[i] = (t[i] + t[i + 1]) * Iv(0.5);
    left.b[r] = t[0];
    right.b[n - r] = t[n - r];
  }
}

/// Narrows a box with one simple root to the half holding it (the sign at the midpoint decides).
void narrow(RootBox& box) {
  Bernstein left, right;
  halve(box.bernstein, left, right);
  const double mid = 0.5 * (box.lo + box.hi);
  if (!(box.lo < mid && mid < box.hi)) throw Undecided{};  // no double between the ends
  const int sm = strict_sign(left.back()), slo = strict_sign(box.bernstein.front());
  if (sm == 0 || slo == 0) throw Undecided{};
  if (sm == slo) {
    box.lo = mid;
    box.bernstein = right;
  } else {
    box.hi = mid;
    box.bernstein = left;
  }
}

/// Depth of the subdivision before giving up: boxes of width 2^-kMaxDepth.
constexpr int kMaxDepth = 40;

}  // namespace

Iv to_interval(const Q& q) {
  const double d = mpq_get_d(q.get_mp());  // truncated toward zero
  if (!std::isfinite(d) || std::abs(d) > 1e300) throw Undecided{};
  mpq_t back;
  mpq_init(back);
  mpq_set_d(back, d);
  const bool exact = mpq_equal(back, q.get_mp()) != 0;
  mpq_clear(back);
  if (exact) return Iv(d);
  return Iv(std::nextafter(d, -HUGE_VAL), std::nextafter(d, HUGE_VAL));
}

std::vector<RootBox> isolate_roots_bernstein(const std::vector<PolyT<Iv>>& polys) {
  std::vector<RootBox> boxes;
  struct Piece {
    double lo, hi;
    Bernstein b;
    int depth;
  };
  std::vector<Piece> stack;
  for (size_t p = 0; p < polys.size(); ++p) {
    if (polys[p].empty()) throw Undecided{};
    stack.push_back({0.0, 1.0, to_bernstein(polys[p]), 0});
    while (!stack.empty()) {
      const Piece piece = stack.back();
      stack.pop_back();
      // The ends are values of the polynomial: a sign there that intervals cannot decide does
      // not improve by subdividing.
      if (strict_sign(piece.b.front()) == 0 || strict_sign(piece.b.back()) == 0) throw Undecided{};
      const int v = variations(piece.b);
      if (v == 0) continue;
      if (v == 1) {
        boxes.push_back({piece.lo, piece.hi, static_cast<int>(p), piece.b});
        continue;
      }
      if (piece.depth >= kMaxDepth) throw Undecided{};
      Bernstein left, right;
      halve(piece.b, left, right);
      const double mid = 0.5 * (piece.lo + piece.hi);
      stack.push_back({mid, piece.hi, right, piece.depth + 1});
      stack.push_back({piece.lo, mid, left, piece.depth + 1});
    }
  }
  // Disjoint boxes: narrow overlapping neighbours (roots of different polynomials; one
  // polynomial's boxes are disjoint by construction) until they separate.
  auto by_lo = [](const RootBox& a, const RootBox& b) { return a.lo < b.lo; };
  for (int round = 0;; ++round) {
    std::sort(boxes.begin(), boxes.end(), by_lo);
    bool overlap = false;
    for (size_t i = 0; i + 1 < boxes.size(); ++i) {
      if (boxes[i].hi <= boxes[i + 1].lo) continue;
      overlap = true;
      if (boxes[i].hi - boxes[i].lo >= boxes[i + 1].hi - boxes[i + 1].lo) narrow(boxes[i]);
      else narrow(boxes[i + 1]);
    }
    if (!overlap) break;
    if (round > 4 * kMaxDepth) throw Undecided{};
  }
  return boxes;
}

StepFilter::StepFilter(const Frame& f) : edges_(f.edges) {
  // Every condition is invariant under translating the object's frame (MATH.md): centring on a
  // vertex keeps the intervals as narrow as the polygon's size, wherever the scene sits.
  const QPoint& o = f.vertices[0];
  for (const QPoint& v : f.vertices) vertices_.push_back({to_interval(v[0] - o[0]), to_interval(v[1] - o[1])});
  radius_ = to_interval(f.radius);
  const size_t n = vertices_.size();
  std::array<P2T<Iv>, 3> a, b;
  for (int i = 0; i < 3; ++i) {
    a[i] = vertices_[edges_[i]];
    b[i] = vertices_[(edges_[i] + 1) % n];
  }
  for (int i = 0; i < 3; ++i) {
    const QPoint& A = f.vertices[edges_[i]];
    const QPoint& B = f.vertices[(edges_[i] + 1) % n];
    n_dot_a_[i] = to_interval((A[1] - B[1]) * A[0] + (B[0] - A[0]) * A[1]);
  }
  CGAL::Protect_FPU_rounding<true> upward;
  numbers_ = cage_numbers<Iv>(a, b, radius_, f.sigma);
  for (int i = 0; i < 3; ++i) unit_normals_[i] = {numbers_.N[i].x / numbers_.len[i], numbers_.N[i].y / numbers_.len[i]};
}

FilterOutcome StepFilter::certify_step(const Frame& f, const std::array<QPoint, 3>& q, int k, const QPoint& to,
                                       bool start_known, MotionResult* out) const {
  MotionResult r;
  std::optional<std::pair<Evaluation, double>> failure;
  std::array<Condition, 12> conditions;
  try {
    // Likewise the discs: centred on disc 0, exactly, before rounding to intervals.
    std::array<P2T<Iv>, 3> qi;
    for (int i = 0; i < 3; ++i) qi[i] = {to_interval(q[i][0] - q[0][0]), to_interval(q[i][1] - q[0][1])};
    const P2T<Iv> step{to_interval(to[0] - q[k][0]), to_interval(to[1] - q[k][1])};
    CGAL::Protect_FPU_rounding<true> upward;
    const FamilyT<Iv> fam = family<Iv>(numbers_, qi, k, step);
    const std::vector<CandidateT<Iv>> cands = candidates<Iv>(fam);
    std::vector<PolyT<Iv>> polys;
    for (const auto& c : cands) polys.push_back(c.poly);
    const std::vector<RootBox> boxes = isolate_roots_bernstein(polys);
    // The points: s = 0 (unless decided), a sample in each cell between roots, s = 1.
    std::vector<double> points;
    if (!start_known) points.push_back(0.0);
    double prev = 0.0;
    for (const RootBox& b : boxes) {
      points.push_back(0.5 * (prev + b.lo));
      prev = b.hi;
    }
    points.push_back(0.5 * (prev + 1.0));
    points.push_back(1.0);
    const FamilyApprox approx = approximate<Iv>(fam);
    conditions = fam.condition;
    r.cells = static_cast<int>(points.size());
    for (double s : points) {
      const Evaluation e = evaluate<Iv>(fam, Iv(s), approx, s);
      r.min_slack = std::min(r.min_slack, e.slack);
      if (e.slack_sign >= 0) r.min_margin = std::min(r.min_margin, e.margin);
      if (e.slack_sign < 0 || e.margin_sign < 0) {
        failure = std::make_pair(e, s);
        break;
      }
      // The interval arrangement of the contact segments must agree where it decides.
      std::array<P2T<Iv>, 3> at = qi;
      at[k] = {qi[k].x + Iv(s) * step.x, qi[k].y + Iv(s) * step.y};
      const std::optional<bool> checked =
          cross_check_interval(vertices_, edges_, unit_normals_, radius_, fam, at, Iv(s), e.arc_centre);
      r.cross_checked = r.cross_checked || checked.value_or(false);
    }
  } catch (const Undecided&) {
    return FilterOutcome::Undecided;
  } catch (const CGAL::Uncertain_conversion_exception&) {
    return FilterOutcome::Undecided;
  }
  // Back in round-to-nearest: the witness is built with exact numbers at the (exact) sample.
  if (failure) {
    r.verdict = Verdict::Refuted;
    r.witness = crossing_witness(f, failure->first, conditions, Q(failure->second), q[k], to);
  }
  *out = r;
  return failure ? FilterOutcome::Refuted : FilterOutcome::Certified;
}

std::optional<StepFilter::FirstEvent> StepFilter::first_event(const std::array<QPoint, 3>& q, int k, const Q& vx,
                                                             const Q& vy, double extent) const {
  try {
    std::array<P2T<Iv>, 3> qi;
    for (int i = 0; i < 3; ++i) qi[i] = {to_interval(q[i][0] - q[0][0]), to_interval(q[i][1] - q[0][1])};
    const Iv ivx = to_interval(vx), ivy = to_interval(vy), n2 = to_interval(vx * vx + vy * vy);
    if (!(extent > 0) || !std::isfinite(extent)) return std::nullopt;
    CGAL::Protect_FPU_rounding<true> upward;
    const Iv norm = CGAL::sqrt(n2);
    const FamilyT<Iv> fam = family<Iv>(numbers_, qi, k, {ivx / norm, ivy / norm});
    const std::vector<CandidateT<Iv>> cands = candidates<Iv>(fam);
    // Every real root lies below the Cauchy bound 1 + max |a_i / a_n| (an upper bound here).
    double bound = 2;
    for (const auto& c : cands) {
      // Leading coefficients that are the point 0 are zero (structurally: products with exact
      // zeros); any other interval containing 0 is not ours to decide.
      size_t n = c.poly.size();
      while (n > 1 && c.poly[n - 1].inf() == 0 && c.poly[n - 1].sup() == 0) --n;
      const Iv& top = c.poly[n - 1];
      NumberTraits<Iv>::sign(top);
      for (size_t i = 0; i + 1 < n; ++i) bound = std::max(bound, 1.0 + (CGAL::abs(c.poly[i]) / CGAL::abs(top)).sup());
    }
    if (!std::isfinite(bound)) return std::nullopt;
    const FamilyApprox approx = approximate<Iv>(fam);
    // Windows [0, W], W a power of two from an eighth of the extent, quadrupled up to the bound.
    double W = std::exp2(std::ceil(std::log2(extent / 8)));
    for (;; W *= 4) {
      std::vector<PolyT<Iv>> polys;
      for (const auto& c : cands) {
        PolyT<Iv> p = c.poly;
        double w = 1;
        for (auto& a : p) a = a * Iv(w), w *= W;  // powers of two: exact
        polys.push_back(p);
      }
      const std::vector<RootBox> boxes = isolate_roots_bernstein(polys);
      double prev = 0.0;
      for (size_t b = 0; b <= boxes.size(); ++b) {
        const double next = b < boxes.size() ? boxes[b].lo : 1.0;
        const double t = b == 0 ? 0.5 * next : 0.5 * (prev + next);
        const double sample = W * t;
        const Evaluation e = evaluate<Iv>(fam, Iv(sample), approx, sample);
        if (e.slack_sign < 0 || e.margin_sign < 0) {
          if (b == 0) return std::nullopt;  // the first cell holds the (caged) start
          const RootBox& r = boxes[b - 1];
          return FirstEvent{r.poly, W * r.lo, W * r.hi, e.slack_sign < 0};
        }
        if (b < boxes.size()) prev = boxes[b].hi;
      }
      if (W >= bound) return std::nullopt;
    }
  } catch (const Undecided&) {
    return std::nullopt;
  } catch (const CGAL::Uncertain_conversion_exception&) {
    return std::nullopt;
  }
}

bool StepFilter::start_caged(const std::array<QPoint, 3>& q, const Pose3& pose) const {
  for (int d = 0; d < 3; ++d) {
    const std::optional<PoseGap> g = pose_gap(q[d], d, pose);
    if (!g || g->sign < 0) return false;
  }
  return cage_holds(q);
}

bool StepFilter::cage_holds(const std::array<QPoint, 3>& q) const {
  try {
    std::array<P2T<Iv>, 3> qi;
    for (int i = 0; i < 3; ++i) qi[i] = {to_interval(q[i][0] - q[0][0]), to_interval(q[i][1] - q[0][1])};
    CGAL::Protect_FPU_rounding<true> upward;
    const FamilyT<Iv> fam = family<Iv>(numbers_, qi, -1, {Iv(0), Iv(0)});
    const Evaluation e = evaluate<Iv>(fam, Iv(0), approximate<Iv>(fam), 0.0);
    return e.slack_sign > 0 && e.margin_sign > 0;
  } catch (const Undecided&) {
    return false;
  }
}

std::optional<StepFilter::PoseGap> StepFilter::pose_gap(const QPoint& qi, int i, const Pose3& p) const {
  try {
    if (!(theta_ && *theta_ == p.theta)) {
      const Mpfi th(p.theta);
      const Mpfi c = Mpfi::cos(th), s = Mpfi::sin(th);
      cos_ = Iv(c.lower(), c.upper());
      sin_ = Iv(s.lower(), s.upper());
      theta_ = p.theta;
    }
    const Iv dx = to_interval(p.x - qi[0]), dy = to_interval(p.y - qi[1]);
    CGAL::Protect_FPU_rounding<true> upward;
    const P2T<Iv>& N = numbers_.N[i];
    const Iv rx = cos_ * N.x - sin_ * N.y, ry = sin_ * N.x + cos_ * N.y;
    const Iv g = (n_dot_a_[i] + rx * dx + ry * dy) / numbers_.len[i] - radius_;
    const int sg = NumberTraits<Iv>::sign(g);
    return PoseGap{sg, -g.inf()};
  } catch (const Undecided&) {
    return std::nullopt;
  }
}

}  // namespace ics::certify::exact
