// Slice test, enclosure margins, ImConfig and ImTransl in closed form (MATH.md sections 2-3).
#include "ics/kernel/cage.hpp"

#include <cmath>
#include <limits>

#include "ics/kernel/polynomial.hpp"

namespace ics::kernel {
namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// (R(theta) n) . q as a first harmonic in theta.
Harmonic rotated_dot(const Vec2& n, const Vec2& q) { return {0.0, n.dot(q), cross(n, q)}; }
}  // namespace

std::optional<CageFrame> make_cage_frame(const Scene& scene, std::string* why) {
  CageFrame f;
  const auto& poly = scene.polygon;
  const size_t nv = poly.size();
  for (int i = 0; i < 3; ++i) {
    ContactLine& L = f.line[i];
    L.edge = scene.contact_edges[i];
    const Vec2& a = poly[L.edge];
    const Vec2& b = poly[(L.edge + 1) % nv];
    L.n = inward_normal(poly, L.edge);
    const Vec2 m(-L.n.y(), L.n.x());
    L.d = L.n.dot(a) - scene.disc_radius;
    L.xi_hi = m.dot(a);
    L.xi_lo = m.dot(b);
  }
  f.w = {cross(f.line[1].n, f.line[2].n), cross(f.line[2].n, f.line[0].n), cross(f.line[0].n, f.line[1].n)};
  const bool all_pos = f.w[0] > 0 && f.w[1] > 0 && f.w[2] > 0;
  const bool all_neg = f.w[0] < 0 && f.w[1] < 0 && f.w[2] < 0;
  if (!all_pos && !all_neg) {
    if (why) {
      for (int k = 0; k < 3; ++k)
        if (f.w[k] == 0.0) {
          *why = "contact edges " + std::to_string(f.line[(k + 1) % 3].edge) + " and " +
                 std::to_string(f.line[(k + 2) % 3].edge) + " are parallel: the normals do not positively span the plane";
          return std::nullopt;
        }
      *why = "the inward normals of edges " + std::to_string(f.line[0].edge) + ", " + std::to_string(f.line[1].edge) +
             ", " + std::to_string(f.line[2].edge) + " do not positively span the plane: no three-disc cage exists";
    }
    return std::nullopt;
  }
  f.sigma = all_pos ? 1.0 : -1.0;
  f.w_abs_sum = std::abs(f.w[0]) + std::abs(f.w[1]) + std::abs(f.w[2]);
  return f;
}

Harmonic crossing_parameter(const CageFrame& f, const std::array<Vec2, 3>& q, int i, int j) {
  const ContactLine& Li = f.line[i];
  const ContactLine& Lj = f.line[j];
  const double s = cross(Lj.n, Li.n);  // sin(alpha_i - alpha_j)
  const Harmonic num = Harmonic{Lj.d - Li.d * Li.n.dot(Lj.n), 0, 0} + rotated_dot(Lj.n, q[i] - q[j]);
  return num * (-1.0 / s);  // eq. (6)
}

CageFamily cage_family(const CageFrame& f, const std::array<Vec2, 3>& q, int moving, const Vec2& dir) {
  CageFamily fam;
  fam.moving = moving;
  fam.dir = dir;
  const double scale = f.sigma / f.w_abs_sum;
  Harmonic psi0;
  for (int i = 0; i < 3; ++i) psi0 = psi0 + (Harmonic{f.line[i].d, 0, 0} - rotated_dot(f.line[i].n, q[i])) * f.w[i];
  fam.psi.a = psi0 * scale;
  if (moving >= 0) fam.psi.b = rotated_dot(f.line[moving].n, dir) * (-f.w[moving] * scale);
  int c = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const ContactLine& Li = f.line[i];
      const Harmonic xi = crossing_parameter(f, q, i, j);
      Harmonic dxi;  // d xi_ij / d delta
      const double s = cross(f.line[j].n, Li.n);
      if (moving == i) dxi = rotated_dot(f.line[j].n, dir) * (-1.0 / s);
      if (moving == j) dxi = rotated_dot(f.line[j].n, dir) * (1.0 / s);
      fam.margin[c] = {Harmonic{Li.xi_hi, 0, 0} - xi, dxi * -1.0};
      fam.condition[c] = {i, j, 0};
      ++c;
      fam.margin[c] = {xi - Harmonic{Li.xi_lo, 0, 0}, dxi};
      fam.condition[c] = {i, j, 1};
      ++c;
    }
  return fam;
}

Arc feasible_arc(const CageFamily& fam, double delta, double tolerance, bool* snapped) {
  const Harmonic h = fam.psi.at(delta);
  Arc arc = nonnegative_arc(h);
  if (snapped) *snapped = false;
  if (arc.empty() && h.max_value() >= -tolerance) {
    arc.kind = Arc::Kind::Point;
    arc.centre = h.argmax();
    arc.half_width = 0.0;
    if (snapped) *snapped = true;
  }
  return arc;
}

EnclosureCheck check_enclosure(const CageFamily& fam, double delta, double tolerance) {
  EnclosureCheck r;
  r.arc = feasible_arc(fam, delta, tolerance, &r.snapped);
  if (r.arc.empty()) return r;
  r.min_margin = std::numeric_limits<double>::infinity();
  if (r.arc.kind != Arc::Kind::Proper) {
    for (int c = 0; c < 12; ++c) {
      double th = 0.0;
      const double m = min_on_arc(fam.margin[c].at(delta), r.arc, &th);
      if (m < r.min_margin) r.min_margin = m, r.worst = c, r.worst_theta = th;
    }
    return r;
  }
  // Proper arc: the twelve minima share the end points' cosines and sines; an interior
  // minimum lies on the arc iff its direction is within half_width of the centre.
  const double lo = r.arc.lo(), hi = r.arc.hi();
  const double cl = std::cos(lo), sl = std::sin(lo), ch = std::cos(hi), sh = std::sin(hi);
  const double cc = std::cos(r.arc.centre), sc = std::sin(r.arc.centre), cw = std::cos(r.arc.half_width);
  for (int c = 0; c < 12; ++c) {
    const Harmonic h = fam.margin[c].at(delta);
    double m = h.at(cl, sl), th = lo;
    const double vh = h.at(ch, sh);
    if (vh < m) m = vh, th = hi;
    const double amp = h.amplitude();
    if (amp > 0.0 && -(h.cc * cc + h.cs * sc) >= amp * cw && h.c0 - amp < m) {
      m = h.c0 - amp;
      th = std::nan("");  // computed below only for the worst condition
    }
    if (m < r.min_margin) r.min_margin = m, r.worst = c, r.worst_theta = th;
  }
  if (std::isnan(r.worst_theta)) r.worst_theta = fam.margin[r.worst].at(delta).argmin();
  r.worst_theta = wrap_angle(r.worst_theta);
  return r;
}

double min_margin_on_arc(const CageFamily& fam, double delta, bool* empty, int* worst, double* wc, double* ws) {
  const Harmonic p = fam.psi.at(delta);
  const double a2 = p.cc * p.cc + p.cs * p.cs, amp = std::sqrt(a2);
  *empty = p.c0 + amp < 0.0;
  if (*empty) return 0.0;
  const bool full = p.c0 >= amp;
  // Ends of the arc: the roots of psi, (cos, sin) = (-c0 (cc, cs) +- (cs, -cc) sqrt(Z)) / A^2.
  const double z = std::sqrt(std::max(0.0, a2 - p.c0 * p.c0));
  double ec[2] = {1, 1}, es[2] = {0, 0};
  if (!full) {
    ec[0] = (-p.c0 * p.cc + p.cs * z) / a2, es[0] = (-p.c0 * p.cs - p.cc * z) / a2;
    ec[1] = (-p.c0 * p.cc - p.cs * z) / a2, es[1] = (-p.c0 * p.cs + p.cc * z) / a2;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 12; ++c) {
    const Harmonic h = fam.margin[c].at(delta);
    auto take = [&](double v, double co, double si) {
      if (v < best) best = v, *worst = c, *wc = co, *ws = si;
    };
    if (!full) {
      take(h.at(ec[0], es[0]), ec[0], es[0]);
      take(h.at(ec[1], es[1]), ec[1], es[1]);
    }
    const double hamp = h.amplitude();
    // The minimum direction -(cc, cs)/amp is on the arc iff psi there is >= 0.
    if (hamp > 0.0 && (full || p.c0 * hamp - (p.cc * h.cc + p.cs * h.cs) >= 0.0))
      take(h.c0 - hamp, -h.cc / hamp, -h.cs / hamp);
    else if (hamp == 0.0 && full)
      take(h.c0, 1.0, 0.0);
  }
  return best;
}

ImmobilizationCheck immobilization(const CageFrame& f, const std::array<Vec2, 3>& q) {
  ImmobilizationCheck r;
  r.spanning = true;
  const CageFamily fam = cage_family(f, q);
  r.gap = fam.psi.a.max_value();
  r.theta = fam.psi.a.argmax();
  return r;
}

Pose im_config(const CageFrame& f, const std::array<Vec2, 3>& q) {
  const ImmobilizationCheck im = immobilization(f, q);
  const double th = im.theta;
  // Intersect the two contact lines whose rotated normals are least parallel.
  int a = 0, b = 1;
  double best = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const double s = std::abs(cross(f.line[i].n, f.line[j].n));
      if (s > best) {
        best = s;
        a = i;
        b = j;
      }
    }
  const Vec2 na = rotate(th, f.line[a].n), nb = rotate(th, f.line[b].n);
  // (R n_i) . t = (R n_i) . Q_i - d_i   (g_i = 0, eq. (2))
  const double ra = na.dot(q[a]) - f.line[a].d, rb = nb.dot(q[b]) - f.line[b].d;
  const double det = cross(na, nb);
  const Vec2 t((ra * nb.y() - rb * na.y()) / det, (na.x() * rb - nb.x() * ra) / det);
  return {t.x(), t.y(), th};
}

std::optional<double> im_transl(const CageFrame& f, const std::array<Vec2, 3>& q, int k, const Vec2& dir) {
  const CageFamily fam = cage_family(f, q, k, dir);
  // max_theta psi(theta, gamma) = 0 with psi.a.c0 + gamma psi.b.c0 <= 0 at the root.
  std::optional<double> best;
  for (double g : extremum_zero_deltas(fam.psi)) {
    const Harmonic h = fam.psi.at(g);
    if (h.c0 > 0.0) continue;  // there min psi = 0 (the arc becomes the whole circle), not max psi = 0
    if (!best || std::abs(g) < std::abs(*best)) best = g;
  }
  return best;
}

std::array<Vec2, 3> slice_vertices(const CageFrame& f, const std::array<Vec2, 3>& q, double theta) {
  auto meet = [&](int a, int b) {
    const Vec2 na = rotate(theta, f.line[a].n), nb = rotate(theta, f.line[b].n);
    const double ra = na.dot(q[a]) - f.line[a].d, rb = nb.dot(q[b]) - f.line[b].d;
    const double det = cross(na, nb);
    return Vec2((ra * nb.y() - rb * na.y()) / det, (na.x() * rb - nb.x() * ra) / det);
  };
  return {meet(0, 1), meet(0, 2), meet(1, 2)};
}

double contact_curve(const CageFamily& fam, double theta) { return -fam.psi.a(theta) / fam.psi.b(theta); }
bool on_physical_branch(const CageFamily& fam, double theta) { return fam.psi.b(theta) > 0.0; }

}  // namespace ics::kernel
