// Pose gaps in MPFI intervals: where the recorded pose lies against the cage's grown lines.
#include "mpfi_interval.hpp"

namespace ics::certify::exact {

Mpfi pose_gap(const Frame& f, const QPoint& qi, int i, const Pose3& p) {
  const Mpfi th(p.theta), c = Mpfi::cos(th), s = Mpfi::sin(th);
  const size_t n = f.vertices.size();
  const QPoint& A = f.vertices[f.edges[i]];
  const QPoint& B = f.vertices[(f.edges[i] + 1) % n];
  const Q nx = A[1] - B[1], ny = B[0] - A[0];
  const Mpfi len = Mpfi::sqrt(Mpfi(nx * nx + ny * ny));
  const Mpfi rx = c * Mpfi(nx) - s * Mpfi(ny), ry = s * Mpfi(nx) + c * Mpfi(ny);
  return (Mpfi(nx * A[0] + ny * A[1]) + rx * Mpfi(p.x - qi[0]) + ry * Mpfi(p.y - qi[1])) / len - Mpfi(f.radius);
}

int pose_gap_sign(const Frame& f, const QPoint& qi, int i, const Pose3& p, double* approx) {
  if (p.theta == Q(0)) {
    const Ex g = f.D[i] / f.len[i] + (f.N[i].x * (Ex(p.x) - Ex(qi[0])) + f.N[i].y * (Ex(p.y) - Ex(qi[1]))) / f.len[i];
    *approx = g.doubleValue();
    return g.sign();
  }
  const int sg = decide([&] {
    const Mpfi g = pose_gap(f, qi, i, p);
    *approx = g.mid();
    return g.sign();
  });
  return sg == 0 ? 2 : sg;
}

Pose3 pose_of(const std::array<io::Number, 3>& p) {
  return {rational(p[0].text), rational(p[1].text), rational(p[2].text)};
}


}  // namespace ics::certify::exact
