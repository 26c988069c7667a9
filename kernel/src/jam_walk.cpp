// Walks along the jam margin in theta to the first crossing of a level: Lipschitz and bound steps.
#include <algorithm>
#include <cmath>

#include "complete_internal.hpp"

namespace ics::kernel::complete_detail {

namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

JamBound jam_bound(const CompleteSlices& sl, double theta, const OffsetFit& fit) {
  JamBound out;
  const std::vector<Vec2>& poly = sl.polygon();
  auto support = [&](const Vec2& n) {
    double h = -INFINITY;
    for (const Vec2& v : poly) h = std::max(h, n.dot(v));
    return h;
  };
  Vec2 n[3];
  for (int i = 0; i < 3; ++i) {
    const Vec2 x = rotate(-theta, sl.discs()[i]) - fit.u;
    bool vertex = false;
    int index = 0;
    sl.polygon_distance(x, &vertex, &index);
    if (vertex) {
      n[i] = x - poly[index];
      if (!(n[i].norm() > 0)) return out;
      n[i].normalize();
    } else {
      const Vec2 e = poly[(index + 1) % poly.size()] - poly[index];
      n[i] = Vec2(e.y(), -e.x()).normalized();
    }
  }
  double mu[3], w[3];
  for (int i = 0; i < 3; ++i) mu[i] = cross(n[(i + 1) % 3], n[(i + 2) % 3]);
  Vec2 dir[3];
  if ((mu[0] > 0 && mu[1] > 0 && mu[2] > 0) || (mu[0] < 0 && mu[1] < 0 && mu[2] < 0)) {
    const double sum = mu[0] + mu[1] + mu[2];
    for (int i = 0; i < 3; ++i) w[i] = mu[i] / sum, dir[i] = n[i];
  } else {
    int bi = 0, bj = 1;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (n[i].dot(n[j]) < n[bi].dot(n[bj])) bi = i, bj = j;
    const Vec2 d = n[bi] - n[bj];
    if (!(d.norm() > 1.0)) return out;  // no two nearly opposite: no useful bound
    const int k = 3 - bi - bj;
    w[bi] = w[bj] = 0.5, w[k] = 0;
    dir[bi] = d.normalized(), dir[bj] = -dir[bi], dir[k] = Vec2::Zero();
  }
  // n . R(-theta) q = (R(theta) n) . q = cos (n . q) + sin (n x q).
  out.c = -sl.radius();
  for (int i = 0; i < 3; ++i) {
    if (w[i] == 0) continue;
    const Vec2& q = sl.discs()[i];
    out.a += w[i] * dir[i].dot(q);
    out.b += w[i] * cross(dir[i], q);
    out.c -= w[i] * support(dir[i]);
  }
  out.valid = std::isfinite(out.a) && std::isfinite(out.b) && std::isfinite(out.c);
  return out;
}

double bound_step(const JamBound& bd, double from, double sigma, double target, double length) {
  if (!bd.valid || !(bd.at(from) > target)) return 0.0;
  // a cos + b sin = R cos(theta - phi): above target - c until the phase reaches +-acos(k).
  const double R = std::hypot(bd.a, bd.b), k = (target - bd.c) / R;
  if (!(R > 0) || k < -1) return length;  // above the target everywhere
  const double phi = std::atan2(bd.b, bd.a), half = std::acos(std::min(1.0, k));
  // Phase psi = theta - phi, moving by sigma: above while |psi| < half (cos psi > k), as at from.
  const double psi = std::remainder(from - phi, 2 * M_PI);
  const double to = sigma > 0 ? half - psi : psi + half;
  // Rounding: stop a little short (the margin itself is evaluated there).
  return std::clamp(to * (1 - 1e-9) - 1e-15, 0.0, length);
}

namespace {

/// The jam margin of one configuration; probes start from the fit where the walk last stood.
struct SliceField {
  const CompleteSlices& sl;
  FitHint hint;
  OffsetFit last;
  static constexpr int cost = 1;
  double lipschitz() const { return sl.jam_lipschitz(); }
  double operator()(double theta, OffsetFit* fit, bool* negative) {
    // The fit itself, not jam_margin: that one updates its hint, and the probes of a walk all
    // start from the anchor's (copying the hint per probe was an allocation per evaluation).
    static constexpr int all[3] = {0, 1, 2};
    last = sl.fit(theta, all, 3, &hint);
    const double j = last.s - sl.radius();
    if (j < 0) *negative = true;
    if (fit) *fit = last;
    return j;
  }
  void anchor(double theta) {
    hint.tau = rotate(theta, last.u);
    hint.basis = last.contacts;  // copy-assigned: reuses the hint's storage
    hint.set = true;
    anchored = theta;
  }
  /// How far the walk may go from the anchor without the margin reaching `target` (jam_bound).
  double bound_step(double sigma, double target, double length) const {
    return ics::kernel::complete_detail::bound_step(jam_bound(sl, anchored, last), anchored, sigma, target, length);
  }
  double anchored = 0;
};

/// The larger of the jam margins of two configurations (a step's two ends); `negative` follows
/// the first one (the walk passed where there was no hole at the step's start).
struct JointField {
  SliceField a, b;
  static constexpr int cost = 2;
  double lipschitz() const { return std::max(a.lipschitz(), b.lipschitz()); }
  double operator()(double theta, OffsetFit* fit, bool* negative) {
    bool ignored = false;
    const double ja = a(theta, nullptr, negative), jb = b(theta, nullptr, &ignored);
    if (fit) *fit = ja >= jb ? a.last : b.last;
    return std::max(ja, jb);
  }
  void anchor(double theta) { a.anchor(theta), b.anchor(theta); }
  /// The larger is above the target where either is (JamBound, for each).
  double bound_step(double sigma, double target, double length) const {
    return std::max(a.bound_step(sigma, target, length), b.bound_step(sigma, target, length));
  }
};

template <class Field>
JamWalk walk_field(Field& field, double from, double sigma, double length, double level, double eta, double sign,
                   int* evaluations, SecantCheck check = SecantCheck::Sampled, bool bounded = false) {
  JamWalk w;
  const double lj = std::max(field.lipschitz(), 1e-300);
  auto g = [&](double t, OffsetFit* fit) {
    *evaluations += Field::cost;
    return sign * field(from + sigma * t, fit, &w.went_negative);
  };
  auto found = [&](double t, double v, const OffsetFit& f) {
    w.t = t, w.value = v, w.fit = f;
    return w;
  };
  // The first crossing in a bracket [a, b] with g(a) - level > eta >= g(b) - level: regula falsi
  // (Illinois) on g - level until a point within eta of the level, then bisection. A point c
  // within eta of the level is the answer only where no earlier point of the bracket can be at
  // the level: from a, g stays above level + eta for (g(a) - level - eta) / L, and c is at most
  // 2 eta / L past that. Taking the first point within eta as the answer was wrong where the
  // bracket holds a hole's peak: near a closing move's end (jam margins of 1e-10 over 4e-4 rad)
  // a crawl's bracket reached past the peak, the point returned lay on the far side of the hole,
  // and the hole's interval was reported 7.4e-5..2.5e-4 rad, off the hole at -4.4e-5..4.4e-5
  // (the plan check then saw the next move squeeze a hole that was not there: issue 14).
  auto bracketed = [&](double a, double fa, double b, double fb, OffsetFit fit_b) {
    int side = 0;
    double ga = fa;          // g(a) itself (the Illinois rule scales fa)
    bool candidate = false;  // b is within eta of the level: bisect from here
    for (int it = 0; it < 200 && b - a > 1e-15 * (1 + std::abs(from) + b); ++it) {
      const double c = candidate ? 0.5 * (a + b) : std::clamp((a * (fb - level) - b * (fa - level)) / (fb - fa), a, b);
      OffsetFit fc;
      const double gc = g(c, &fc);
      if (gc - level <= eta) {
        b = c, fb = gc, fit_b = fc;
        if (gc - level >= -eta) {
          if ((c - a) * lj <= ga - level + eta) break;
          candidate = true;
        }
        if (side == -1) fa = level + 0.5 * (fa - level);
        side = -1;
      } else {
        a = c, fa = ga = gc;
        if (side == 1) fb = level + 0.5 * (fb - level);
        side = 1;
      }
      if (candidate && (b - a) * lj <= ga - level + eta) break;
    }
    return found(b, fb, fit_b);
  };
  // A secant probe far past the Lipschitz step brackets a crossing, not necessarily the first:
  // near a hole's peak the secant slope is small and the probe can land past a whole jam band
  // and the next hole (a pentagon's hole interval was reported across a band 0.02 deep and
  // 0.47 rad wide, merged with the next hole). SecantCheck::Sampled checks the crossing found
  // against samples before it (3 per bracket, where the probe went past 32 Lipschitz steps:
  // about 20% more evaluations on the benchmark's pool, against 70% for 7 samples past 4 steps),
  // and moves the bracket to the first sample at or below the level. That missed a hexagon's
  // band 0.11 deep: its caged test, starting at the symmetric peak of its hole, jumped 2 rad and
  // reported the next hole's end. SecantCheck::Covered makes the crossing the first one past a:
  // [a, crossing) is covered by Lipschitz steps (a point x with g(x) - level = w has no crossing
  // within w / L of it) up to the last eta / L before the crossing, where g is within 2 eta of the
  // level (the tolerance of every crossing); the secant still saves the steps' slow approach to
  // the crossing itself.
  auto first_of = [&](double a, double fa, double b, double fb, OffsetFit fit_b) {
    JamWalk found_w = bracketed(a, fa, b, fb, fit_b);
    if (check == SecantCheck::Covered) {
      const double tail = std::max(eta, 1e-15 * (1 + std::abs(level))) / lj;
      double x = a, vx = fa;
      for (int i = 0; i < 100000; ++i) {
        const double step = (vx - level) / lj;
        if (x + step >= found_w.t - tail) break;
        x += step;
        OffsetFit fx;
        vx = g(x, &fx);
        // Above the level on [x - step, x) (one Lipschitz step from a point above it): x is
        // where the margin first comes within eta of the level.
        if (vx - level <= eta) return found(x, vx, fx);
      }
      return found_w;
    }
    for (int round = 0; round < 8; ++round) {
      const double c = found_w.t;
      if ((c - a) * lj <= 32 * (fa - level)) break;  // within 32 Lipschitz steps of a: near enough
      bool earlier = false;
      for (int i = 1; i < 4 && !earlier; ++i) {
        const double x = a + (c - a) * i / 4;
        OffsetFit fx;
        const double vx = g(x, &fx);
        if (vx - level <= eta) {
          found_w = bracketed(a, fa, x, vx, fx);
          earlier = true;
        }
      }
      if (!earlier) break;
    }
    return found_w;
  };
  double t = 0, prev_t = NAN, prev_v = NAN, crawl = 0;
  for (int guard = 0; guard < 1000000; ++guard) {
    OffsetFit fit;
    const double v = g(t, &fit);
    field.anchor(from + sigma * t);
    if (v - level <= eta) return found(t, v, fit);
    if (t >= length) {
      w.value = v, w.fit = fit;
      return w;
    }
    double step = (v - level) / lj;
    // Falling to the level (sign +1): as far as the margin's lower bound from this fit stays
    // above the level, when that is farther. A step the bound covers is taken as it is: the
    // crawl's probes ahead (64 steps) would jump past the dip the bound runs into.
    bool covered = false;
    if (bounded && sign > 0) {
      const double bs = field.bound_step(sigma, level + eta, length - t);
      if (bs > step) step = bs, covered = true;
    }
    if (std::isfinite(prev_v) && v < prev_v) {
      const double guess = 1.05 * (v - level) * (t - prev_t) / (prev_v - v);
      if (guess > step && t + guess <= length) {
        OffsetFit f2;
        const double v2 = g(t + guess, &f2);
        if (v2 - level <= eta) return first_of(t, v, t + guess, v2, f2);
      }
    }
    if (!covered && step < 1e-6 && length - t > step) {
      // Crawling: probe ahead. Rising: check the midpoint and jump (the next probe twice as far).
      // Falling: a shallow well; bracket it by doubling until the margin climbs back to v, then
      // find its minimum by golden section and jump over it if that stays above the level.
      double h = std::min(std::max(64 * step, crawl), length - t);
      OffsetFit fh;
      double vh = g(t + h, &fh);
      if (vh - level <= eta) return bracketed(t, v, t + h, vh, fh);
      if (vh >= v) {
        OffsetFit fm;
        const double vm = g(t + 0.5 * h, &fm);
        if (vm - level <= eta) return bracketed(t, v, t + 0.5 * h, vm, fm);
        crawl = 2 * h;
      } else {
        while (vh < v && t + h < length) {
          h = std::min(2 * h, length - t);
          vh = g(t + h, &fh);
          if (vh - level <= eta) return bracketed(t, v, t + h, vh, fh);
        }
        const double gr = (std::sqrt(5.0) - 1) / 2;
        double a = t, b = t + h, c = b - gr * (b - a), d = a + gr * (b - a);
        OffsetFit fc, fd;
        double vc = g(c, &fc), vd = g(d, &fd);
        for (int it = 0; it < 30; ++it) {
          if (vc - level <= eta) return bracketed(t, v, c, vc, fc);
          if (vd - level <= eta) return bracketed(t, v, d, vd, fd);
          if (vc < vd) b = d, d = c, vd = vc, fd = fc, c = b - gr * (b - a), vc = g(c, &fc);
          else a = c, c = d, vc = vd, fc = fd, d = a + gr * (b - a), vd = g(d, &fd);
        }
        crawl = h;
      }
      if (t + h >= length) {
        w.value = vh, w.fit = fh;
        return w;
      }
      prev_t = NAN, prev_v = NAN;
      t = t + h;
      continue;
    }
    crawl = 0;
    prev_t = t, prev_v = v;
    t = std::min(length, t + step);
  }
  return w;
}
}  // namespace

JamWalk walk_jam(const CompleteSlices& sl, double from, double sigma, double length, double level, double eta,
                 double sign, int* evaluations, const FitHint* start, SecantCheck check, bool bounded) {
  SliceField field{sl, start ? *start : FitHint{}, {}};
  return walk_field(field, from, sigma, length, level, eta, sign, evaluations, check, bounded);
}

JamWalk walk_jam_joint(const CompleteSlices& first, const CompleteSlices& second, double from, double sigma,
                       double length, double level, double eta, int* evaluations, const FitHint* start_first,
                       const FitHint* start_second) {
  JointField field{{first, start_first ? *start_first : FitHint{}, {}},
                   {second, start_second ? *start_second : FitHint{}, {}}};
  return walk_field(field, from, sigma, length, level, eta, 1.0, evaluations, SecantCheck::Sampled, true);
}

}  // namespace ics::kernel::complete_detail
