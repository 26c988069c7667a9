// Exact MaxICS: the first root, along a disc's straight motion, of a candidate that ends the
// cage, isolated exactly and rounded correctly; exact points at a distance for plan mutations.
#include <algorithm>

#include "exact_step.hpp"
#include "interval_filter.hpp"
#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify {
using namespace exact;

namespace {
ExactMaxIcs exact_max_ics_q(const io::SceneSpec& scene, int k, const Q& vx, const Q& vy, int digits, bool exact_only);

/// The filtered route: the interval filter finds the first event and isolates its root; MPFI
/// at a precision for `digits` refines it by bisection, every sign decided by an interval that
/// excludes zero. nullopt whenever a step cannot decide: the exact route then runs.
std::optional<ExactMaxIcs> filtered_max_ics(const Frame& f, const std::array<QPoint, 3>& q, int k, const Q& vx,
                                            const Q& vy, int digits) {
  std::optional<StepFilter> made;
  try {
    made.emplace(f);
  } catch (const Undecided&) {
    return std::nullopt;  // differences beyond the doubles' range
  }
  const StepFilter& filter = *made;
  if (!filter.cage_holds(q)) return std::nullopt;
  double extent = 0;
  for (const auto& v : f.vertices)
    for (const auto& w : f.vertices)
      extent = std::max(extent, std::max(std::abs((v[0] - w[0]).doubleValue()), std::abs((v[1] - w[1]).doubleValue())));
  const std::optional<StepFilter::FirstEvent> ev = filter.first_event(q, k, vx, vy, extent);
  if (!ev) return std::nullopt;
  struct Precision {  // restores the thread's MPFI precision however this returns
    mpfr_prec_t saved = Mpfi::precision();
    ~Precision() { Mpfi::precision() = saved; }
  } keep;
  Mpfi::precision() = 64 + 4 * static_cast<mpfr_prec_t>(digits);  // 4 bits per digit, and a margin
  try {
    const size_t n = f.vertices.size();
    std::array<P2T<Mpfi>, 3> a, b, qm;
    auto m = [](const QPoint& p) { return P2T<Mpfi>{Mpfi(p[0]), Mpfi(p[1])}; };
    for (int i = 0; i < 3; ++i) {
      a[i] = m(f.vertices[f.edges[i]]);
      b[i] = m(f.vertices[(f.edges[i] + 1) % n]);
      qm[i] = m(q[i]);
    }
    const CageNumbers<Mpfi> numbers = cage_numbers<Mpfi>(a, b, Mpfi(f.radius), f.sigma);
    const Mpfi norm = Mpfi::sqrt(Mpfi(vx * vx + vy * vy));
    const FamilyT<Mpfi> fam = family<Mpfi>(numbers, qm, k, {Mpfi(vx) / norm, Mpfi(vy) / norm});
    const std::vector<CandidateT<Mpfi>> cands = candidates<Mpfi>(fam);
    const CandidateT<Mpfi>& c = cands.at(ev->candidate);
    auto sign_at = [&](const Q& s) {
      const Mpfi x(s);
      Mpfi v(0);
      for (size_t i = c.poly.size(); i-- > 0;) v = v * x + c.poly[i];
      return NumberTraits<Mpfi>::sign(v);
    };
    Q lo(ev->lo), hi(ev->hi);  // the doubles exactly
    const int slo = sign_at(lo), shi = sign_at(hi);
    if (slo == shi || lo < Q(0)) return std::nullopt;
    // As the exact route: relative width 10^-(digits + 2), then until both ends round alike.
    Q rel(1);
    for (int d = 0; d < digits + 2; ++d) rel = rel / Q(10);
    for (int it = 0;; ++it) {
      if (it > 20 * digits + 2000) return std::nullopt;
      if (hi - lo <= rel * lo) {
        if (rounded_decimal(lo, digits) == rounded_decimal(hi, digits)) break;
        rel = rel / Q(1000);
      }
      const Q mid = (lo + hi) / Q(2);
      (sign_at(mid) == slo ? lo : hi) = mid;
    }
    ExactMaxIcs out;
    out.lo = decimal_down(lo, digits + 3);
    out.hi = decimal_up(hi, digits + 3);
    out.value = rounded_decimal(lo, digits);
    out.value_double = ((lo + hi) / Q(2)).doubleValue();
    out.event = ev->empty ? "immobilized" : c.kind;
    if (c.condition >= 0) {
      const Condition& cd = fam.condition[c.condition];
      out.i = cd.i, out.j = cd.j, out.end = cd.end;
      out.edge = f.edges[out.i];
      out.vertex = static_cast<int>((f.edges[out.i] + out.end) % n);
    }
    out.decided_by = DecidedBy::Filter;
    return out;
  } catch (const Undecided&) {
    return std::nullopt;
  }
}
}

ExactMaxIcs exact_max_ics(const io::SceneSpec& scene, int k, const io::Number& dx, const io::Number& dy, int digits,
                          bool exact_only) {
  return exact_max_ics_q(scene, k, rational(dx.text), rational(dy.text), digits, exact_only);
}

ExactMaxIcs exact_max_ics_towards(const io::SceneSpec& scene, int k, const io::Point& towards, int digits,
                                  bool exact_only) {
  if (k < 0 || k > 2) throw io::InputError("--disc", "disc index " + std::to_string(k) + " out of range 0..2");
  const std::array<QPoint, 3> q = disc_centres(scene);
  return exact_max_ics_q(scene, k, rational(towards[0].text) - q[k][0], rational(towards[1].text) - q[k][1], digits, exact_only);
}

namespace {
ExactMaxIcs exact_max_ics_q(const io::SceneSpec& scene, int k, const Q& vx, const Q& vy, int digits, bool exact_only) {
  if (k < 0 || k > 2) throw io::InputError("--disc", "disc index " + std::to_string(k) + " out of range 0..2");
  if (digits < 1 || digits > 1000) throw io::InputError("--digits", "must be between 1 and 1000");
  const Frame f = make_frame(scene);
  const std::array<P2, 3> qe = disc_centres_exact(f, scene);
  if (vx == Q(0) && vy == Q(0)) throw io::InputError("--dir", "direction must be a finite non-zero vector");
  if (scene.discs && !exact_only)
    if (std::optional<ExactMaxIcs> quick = filtered_max_ics(f, disc_centres(scene), k, vx, vy, digits))
      return *quick;
  const Ex norm = sqrt(Ex(vx * vx + vy * vy));
  const P2 unit{Ex(vx) / norm, Ex(vy) / norm};
  const Family fam = family(f, qe, k, unit);
  const Evaluation start = evaluate(fam, Ex(0));
  std::array<QPoint, 3> qr;
  if (scene.discs) qr = disc_centres(scene);
  const std::string problem = start_problem(f, qe, scene.discs ? &qr : nullptr, pose_of(scene.object_pose), fam, start);
  if (!problem.empty()) throw io::InputError("discs", problem);
  // Every real root of a candidate lies below its Cauchy bound 1 + max |a_i / a_n|: take the
  // smallest power of two above all of them, compared exactly.
  const std::vector<Candidate> cands = candidates(fam);
  const FamilyApprox approx = approximate(fam);
  Q B(2);
  for (const auto& c : cands) {
    const int d = degree(c.poly);
    if (d < 1) continue;
    for (int i = 0; i < d; ++i)
      while (Ex(B) < Ex(1) + abs(c.poly[i] / c.poly[d])) B = B * Q(2);
  }
  // Search windows (0, W] that double up to B: the walk in a window is exact, so the window
  // only saves work (most events lie well below the Cauchy bound).
  Q extent(0);
  for (const auto& v : f.vertices)
    for (const auto& w : f.vertices) extent = std::max(extent, std::max(abs(v[0] - w[0]), abs(v[1] - w[1])));
  Q W = std::min(B, extent / Q(8));
  bool seen_arc = start.arc != Evaluation::Point;
  Q done(0);
  while (true) {
    const Cells cells = make_cells(cands, Q(0), W, true);
    for (size_t p = 1; p < cells.points.size(); ++p) {
      if (cells.cell_of_point[p] < -1) continue;  // exact root points and the window's end
      if (cells.points[p] <= done) continue;       // already walked in a smaller window
      const Evaluation e = evaluate(fam, Ex(cells.points[p]), approx, cells.points[p].doubleValue());
      const bool empty = e.slack_sign < 0;
      if (empty && !seen_arc) throw io::InputError("--dir", "the grasp is immobilizing and this direction closes it");
      if (!empty) seen_arc = true;
      if (!(empty || e.margin_sign < 0)) continue;
      const int ri = cells.cell_of_point[p];
      ExactMaxIcs out;
      if (ri < 0) {
        out.value = out.lo = out.hi = "0";
        out.event = "start";
        return out;
      }
      Root root = cells.roots[ri];
      // Prefer naming a margin condition over the slice when several roots coincide.
      for (const Root& other : cells.roots)
        if (other.lo <= root.hi && root.lo <= other.hi && cands[other.candidate].condition >= 0 &&
            cands[root.candidate].condition < 0)
          root = other;
      Q rel(1);
      for (int d = 0; d < digits + 2; ++d) rel = rel / Q(10);
      refine(cands[root.candidate], root, rel);
      // The value printed is the correctly rounded decimal of the exact MaxICS: refine until both
      // ends of the isolating interval round to the same digits (an exact rational root is its
      // own interval).
      for (int it = 0; it < 40 && rounded_decimal(root.lo, digits) != rounded_decimal(root.hi, digits); ++it) {
        rel = rel / Q(1000);
        refine(cands[root.candidate], root, rel);
      }
      const Candidate& c = cands[root.candidate];
      out.lo = decimal_down(root.lo, digits + 3);
      out.hi = decimal_up(root.hi, digits + 3);
      out.value = rounded_decimal(root.lo, digits);
      out.value_double = ((root.lo + root.hi) / Q(2)).doubleValue();
      out.event = empty ? "immobilized" : c.kind;
      if (c.condition >= 0) {
        out.i = fam.condition[c.condition].i;
        out.j = fam.condition[c.condition].j;
        out.end = fam.condition[c.condition].end;
        out.edge = f.edges[out.i];
        out.vertex = static_cast<int>((f.edges[out.i] + out.end) % f.vertices.size());
      }
      return out;
    }
    if (W >= B) break;
    // The last cell of this window reaches W; it is walked again (whole) in the next window.
    done = cells.roots.empty() ? Q(0) : cells.roots.back().hi;
    W = std::min(B, W * Q(4));
  }
  throw io::InputError("--dir", "no critical event found along this direction");
}
}  // namespace

std::array<std::string, 2> point_at_distance(const io::Point& from, const io::Point& to, const std::string& distance,
                                             const std::string& factor, const std::string& offset, int digits) {
  const Q fx = rational(from[0].text), fy = rational(from[1].text);
  const Q dx = rational(to[0].text) - fx, dy = rational(to[1].text) - fy;
  const Q len2 = dx * dx + dy * dy;
  if (len2 == Q(0)) throw io::InputError("to", "zero-length step");
  const Q dist = rational(distance) * rational(factor) + rational(offset);
  // Rational approximations of sqrt(len2) from above and below, refined to the digits asked.
  const Ex len = sqrt(Ex(len2));
  std::array<std::string, 2> out;
  for (int c = 0; c < 2; ++c) {
    const Ex v = Ex(c == 0 ? fx : fy) + Ex(dist) * Ex(c == 0 ? dx : dy) / len;
    // Bisect for a rational within 10^-(digits) relative of v, with exact comparisons.
    Q lo = rational_of_double(v.doubleValue()) - Q(1), hi = lo + Q(2);
    Q tol(1);
    for (int d = 0; d < digits; ++d) tol = tol / Q(10);
    while (hi - lo > tol) {
      const Q mid = (lo + hi) / Q(2);
      if (Ex(mid) <= v) lo = mid;
      else hi = mid;
    }
    out[c] = decimal(lo, digits + 4);
  }
  return out;
}

}  // namespace ics::certify
