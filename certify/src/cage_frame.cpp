// The exact frame of a scene: exact convexity and spanning tests, contact numbers, disc centres.
#include "cage_frame.hpp"

#include "ics/io/error.hpp"

namespace ics::certify::exact {
namespace {
Ex cross(const P2& a, const P2& b) { return a.x * b.y - a.y * b.x; }
P2 sub(const P2& a, const P2& b) { return {a.x - b.x, a.y - b.y}; }
P2 rot90(const P2& a) { return {-a.y, a.x}; }
}  // namespace

Frame make_frame(const io::SceneSpec& s, bool contacts) {
  Frame f;
  const size_t n = s.polygon.size();
  for (const auto& p : s.polygon) {
    f.vertices.push_back({rational(p[0].text), rational(p[1].text)});
    f.polygon.push_back({Ex(f.vertices.back()[0]), Ex(f.vertices.back()[1])});
  }
  const Q r = rational(s.disc_radius.text);
  f.radius = r;
  if (r < Q(0)) throw io::InputError("disc_radius", "must be >= 0");
  f.r = Ex(r);
  // Strict convexity and orientation, exactly, in O(n): no repeated consecutive vertices, every
  // turn strictly left, and the edge directions wind once (they cross the direction (1, 0)
  // exactly once going counter-clockwise).
  for (size_t i = 0; i < n; ++i)
    if (f.polygon[i].x == f.polygon[(i + 1) % n].x && f.polygon[i].y == f.polygon[(i + 1) % n].y)
      throw io::InputError("polygon", "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " are repeated");
  Ex area2(0);
  for (size_t i = 0; i < n; ++i) area2 = area2 + cross(f.polygon[i], f.polygon[(i + 1) % n]);
  int wraps = 0;
  for (size_t i = 0; i < n; ++i) {
    const P2 d0 = sub(f.polygon[(i + 1) % n], f.polygon[i]);
    const P2 d1 = sub(f.polygon[(i + 2) % n], f.polygon[(i + 1) % n]);
    const int turn = cross(d0, d1).sign();
    if (turn == 0)
      throw io::InputError("polygon", "vertices " + std::to_string(i) + ", " + std::to_string((i + 1) % n) + ", " +
                                          std::to_string((i + 2) % n) + " are collinear");
    if (turn < 0)
      throw io::InputError("polygon", area2.sign() < 0 ? "vertices are clockwise; list them counter-clockwise"
                                                       : "is not convex (turns clockwise at vertex " +
                                                             std::to_string((i + 1) % n) + ")");
    // Directions with angle in [0, pi) are "upper". With every turn left and below pi, each
    // passage from lower to upper crosses the angle 0 once: their count is the winding number.
    auto upper = [](const P2& d) { return d.y.sign() > 0 || (d.y.sign() == 0 && d.x.sign() > 0); };
    if (!upper(d0) && upper(d1)) ++wraps;
  }
  if (wraps != 1) throw io::InputError("polygon", "is self-intersecting (winds " + std::to_string(wraps) + " times)");
  if (!contacts) return f;
  std::array<P2, 3> ends_a, ends_b;
  for (int i = 0; i < 3; ++i) {
    const int e = s.contact_edges[i];
    if (e < 0 || e >= static_cast<int>(n))
      throw io::InputError("contact_edges[" + std::to_string(i) + "]",
                           "edge " + std::to_string(e) + " out of range 0.." + std::to_string(n - 1));
    f.edges[i] = e;
    ends_a[i] = f.polygon[e];
    ends_b[i] = f.polygon[(e + 1) % n];
  }
  const std::array<Ex, 3> W = {cross(rot90(sub(ends_b[1], ends_a[1])), rot90(sub(ends_b[2], ends_a[2]))),
                               cross(rot90(sub(ends_b[2], ends_a[2])), rot90(sub(ends_b[0], ends_a[0]))),
                               cross(rot90(sub(ends_b[0], ends_a[0])), rot90(sub(ends_b[1], ends_a[1])))};
  f.W = W;
  const int s0 = f.W[0].sign(), s1 = f.W[1].sign(), s2 = f.W[2].sign();
  if (!(s0 == s1 && s1 == s2 && s0 != 0)) {
    // The kernel's words (make_cage_frame), decided exactly.
    for (int k = 0; k < 3; ++k)
      if (f.W[k].sign() == 0)
        throw io::InputError("contact_edges", "contact edges " + std::to_string(f.edges[(k + 1) % 3]) + " and " +
                                                  std::to_string(f.edges[(k + 2) % 3]) +
                                                  " are parallel: the normals do not positively span the plane");
    throw io::InputError("contact_edges", "the inward normals of edges " + std::to_string(f.edges[0]) + ", " +
                                              std::to_string(f.edges[1]) + ", " + std::to_string(f.edges[2]) +
                                              " do not positively span the plane: no three-disc cage exists");
  }
  static_cast<CageNumbers<Ex>&>(f) = cage_numbers<Ex>(ends_a, ends_b, f.r, s0);
  return f;
}

std::array<P2, 3> disc_centres_exact(const Frame& f, const io::SceneSpec& s) {
  if (s.discs) {
    std::array<P2, 3> q;
    for (int i = 0; i < 3; ++i) q[i] = expr(QPoint{rational((*s.discs)[i][0].text), rational((*s.discs)[i][1].text)});
    return q;
  }
  if (!s.grasp_at) throw io::InputError("discs", "missing field (give \"discs\" or \"grasp\")");
  if (rational(s.object_pose[2].text) != Q(0))
    throw io::InputError("grasp", "with a pose angle other than 0 the contact points involve the cosine and sine of the "
                                  "angle: give \"discs\" instead (the scene in the plan `ics plan` writes has them)");
  // Exactly: A + t (B - A) - r N / |N|, shifted by the pose (angle 0); a square root for r > 0.
  const P2 t{Ex(rational(s.object_pose[0].text)), Ex(rational(s.object_pose[1].text))};
  const size_t n = f.vertices.size();
  std::array<P2, 3> q;
  for (int i = 0; i < 3; ++i) {
    const P2& A = f.polygon[f.edges[i]];
    const P2& B = f.polygon[(f.edges[i] + 1) % n];
    const Ex at(rational((*s.grasp_at)[i].text));
    q[i] = {A.x + at * (B.x - A.x) - f.r * f.N[i].x / f.len[i] + t.x, A.y + at * (B.y - A.y) - f.r * f.N[i].y / f.len[i] + t.y};
  }
  return q;
}

std::array<QPoint, 3> disc_centres(const io::SceneSpec& s) {
  if (!s.discs) throw io::InputError("discs", "the certifier needs explicit disc centres in a plan (a \"grasp\" needs cos and sin of the pose)");
  std::array<QPoint, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = {rational((*s.discs)[i][0].text), rational((*s.discs)[i][1].text)};
  return q;
}

std::array<QPoint, 3> disc_centres_rational(const Frame& f, const io::SceneSpec& s) {
  if (s.discs) return disc_centres(s);
  if (!s.grasp_at) throw io::InputError("discs", "missing field (give \"discs\" or \"grasp\")");
  if (f.radius != Q(0) || rational(s.object_pose[2].text) != Q(0))
    throw io::InputError("grasp", std::string("the complete criterion's exact path needs rational disc centres: a "
                                              "\"grasp\" has them only for r = 0 at pose angle 0 (here ") +
                                      (f.radius != Q(0) ? "r > 0: a square root" : "the cosine and sine of the angle") +
                                      "); give \"discs\" instead (the scene in the plan `ics plan` writes has them)");
  // A + t (B - A), shifted by the pose (angle 0).
  const Q tx = rational(s.object_pose[0].text), ty = rational(s.object_pose[1].text);
  const size_t n = f.vertices.size();
  std::array<QPoint, 3> q;
  for (int i = 0; i < 3; ++i) {
    const int e = s.contact_edges[i];
    const QPoint& A = f.vertices[e];
    const QPoint& B = f.vertices[(e + 1) % n];
    const Q at = rational((*s.grasp_at)[i].text);
    q[i] = {A[0] + at * (B[0] - A[0]) + tx, A[1] + at * (B[1] - A[1]) + ty};
  }
  return q;
}

P2 expr(const QPoint& p) { return {Ex(p[0]), Ex(p[1])}; }


std::array<P2, 3> expr(const std::array<QPoint, 3>& q) { return {expr(q[0]), expr(q[1]), expr(q[2])}; }

}  // namespace ics::certify::exact
