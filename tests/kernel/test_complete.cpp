// The complete caging test (kernel/complete.hpp) against independent oracles: a brute-force
// convex minimisation for the offset fit, flood fills of (x, y, theta) cells, COMPLETE.md's figures.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "flood_cage.hpp"
#include "oracle.hpp"
#include "reference_scenes.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/max_ics.hpp"
#include "ics/kernel/scene.hpp"

using namespace ics;
using kernel::Vec2;

namespace {
/// A random convex polygon: sorted angles on an ellipse, n vertices.
std::vector<Vec2> random_polygon(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> a;
  for (int i = 0; i < n; ++i) a.push_back(2 * M_PI * (i + 0.6 * U(rng)) / n);
  const double ex = 0.6 + 0.8 * U(rng);
  std::vector<Vec2> p;
  for (double t : a) p.push_back(Vec2(ex * std::cos(t), std::sin(t) / ex));
  return p;
}

/// Signed distance by the definition: the nearest point of the boundary, sign from the edges.
double sd_direct(const std::vector<Vec2>& poly, const Vec2& p) {
  double best = INFINITY;
  bool inside = true;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], e = poly[(i + 1) % n] - a;
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0) inside = false;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * e - p).norm());
  }
  return inside ? -best : best;
}

/// min over u of max_i sd(q_i - u, P) by nested golden sections (the function is convex in u,
/// so its minimum over y is convex in x).
double brute_offset_fit(const std::vector<Vec2>& poly, const std::vector<Vec2>& q, double box) {
  auto f = [&](double x, double y) {
    double m = -INFINITY;
    for (const Vec2& p : q) m = std::max(m, sd_direct(poly, p - Vec2(x, y)));
    return m;
  };
  const double g = (std::sqrt(5.0) - 1) / 2;
  auto golden = [&](double lo, double hi, auto&& h) {
    double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a), fc = h(c), fd = h(d);
    for (int it = 0; it < 90; ++it) {
      if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = h(c);
      else a = c, c = d, fc = fd, d = a + g * (b - a), fd = h(d);
    }
    return std::min(fc, fd);
  };
  return golden(-box, box, [&](double x) { return golden(-box, box, [&](double y) { return f(x, y); }); });
}

kernel::Scene random_scene(std::mt19937& rng, int n, double r) {
  std::uniform_real_distribution<double> U(0, 1);
  kernel::Scene s;
  s.polygon = random_polygon(rng, n);
  s.disc_radius = r;
  s.object_pose = {0, 0, 0};
  s.contact_edges = {0, 1, 2};
  // Discs around the object, at random angles and distances from its boundary.
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * (i + 0.3 * (U(rng) - 0.5)) / 3;
    const Vec2 dir(std::cos(a), std::sin(a));
    double t = 0;
    while (sd_direct(s.polygon, t * dir) < 0) t += 0.01;
    s.discs[i] = (t + r + 0.12 * U(rng) * U(rng)) * dir;
  }
  return s;
}



/// The object moved to the centre of the hole at its orientation (a free pose of its component).
kernel::Scene centred(kernel::Scene s) {
  const kernel::CompleteSlices sl(s);
  kernel::OffsetFit f;
  if (sl.jam_margin(s.object_pose.theta, &f) > 0) {
    s.object_pose = sl.scene_pose(kernel::rotate(s.object_pose.theta, f.u), s.object_pose.theta);
  }
  return s;
}
}  // namespace

TEST_CASE("offset fit: the minimum of max_i sd(q_i - u, P) equals a brute-force convex minimisation",
          "[complete]") {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  int enumerated = 0;
  for (int trial = 0; trial < 150; ++trial) {
    INFO("trial " << trial);
    kernel::Scene s;
    s.polygon = random_polygon(rng, 3 + trial % 8);
    s.object_pose = {0, 0, 0};
    for (auto& q : s.discs) q = Vec2(U(rng), U(rng));
    // Scales 1e-3 and 1e3 and an offset of 1e6 on some trials: the fit works about the vertex
    // mean, its tolerances relative to the diameter.
    const double scale = trial % 5 == 3 ? 1e-3 : trial % 5 == 4 ? 1e3 : 1.0;
    const Vec2 offset = trial % 7 == 6 ? Vec2(1e6, -1e6) : Vec2::Zero();
    for (auto& v : s.polygon) v = scale * v + offset;
    for (auto& q : s.discs) q = scale * q + offset;
    const kernel::CompleteSlices sl(s);
    const double theta = 0.37 * trial;
    for (int m = 2; m <= 3; ++m) {
      std::vector<int> which = m == 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{trial % 3, (trial + 1) % 3};
      const kernel::OffsetFit f = sl.fit(theta, which);
      std::vector<Vec2> q;
      for (int i : which) q.push_back(kernel::rotate(-theta, sl.discs()[i]));
      const double brute = brute_offset_fit(sl.polygon(), q, 6.0 * scale);
      CHECK(f.s == Approx(brute).margin(1e-10 * scale));
      // The minimiser attains the value.
      double at = -INFINITY;
      for (const Vec2& p : q) at = std::max(at, sd_direct(sl.polygon(), p - f.u));
      CHECK(at == Approx(f.s).margin(1e-12 * scale));
      enumerated += f.search == kernel::OffsetFit::Search::Every;
    }
  }
  // The local search is the common path; the full enumeration is the fallback.
  CHECK(enumerated < 30);
}

TEST_CASE("regression: offset fits with a point at a vertex (r = 0 jams) were off by 2e-9, or by 0.0127, or ran "
          "every triple",
          "[complete][regression]") {
  // The optimality test took the direction from a vertex as a gradient wherever the point was
  // within 1e-10 of the vertex's distance: a point 5e-10 short of the vertex's region, at distance
  // 2.5e-8, got a direction 2.3 degrees off its gradient, and a pair solution 0.0127 above the
  // minimum passed (the first case below). At true minima, the vertex's direction
  // from 1e-8 away is known to 1e-9 rad only, and the angular test failed: such fits fell through
  // every stage to all ~4000 triples (a pentagon plan with r = 0: 78% of its time). Jams (the
  // first family) missed their minimum by 2e-9 in two of ~110 cases.
  {
    kernel::Scene s;
    s.polygon = {Vec2(0.74046691386465902, 0.62686237592608118), Vec2(-0.35153518911447645, 1.0029352009463521),
                 Vec2(-0.74202796325758325, -0.49098402692977045), Vec2(0.35309623850740063, -1.1388135499426626)};
    s.object_pose = {0, 0, 0};
    const Vec2 c = kernel::CompleteSlices(s).centroid();
    s.discs = {Vec2(0.28059169974985837, 0.83258133862861006) + c, Vec2(-1.0377114438914445, 0.34288808440863783) + c,
               Vec2(0.037384993287960411, -0.27598018258472667) + c};
    const kernel::CompleteSlices at(s);
    kernel::OffsetFit f;
    at.jam_margin(0.0, &f);
    std::vector<Vec2> local(at.discs().begin(), at.discs().end());
    const double brute = brute_offset_fit(at.polygon(), local, 3.0);
    CHECK(brute == Approx(-0.0126993).margin(1e-6));
    CHECK(f.s == Approx(brute).margin(1e-10));
  }
  std::mt19937 rng(20261220);
  std::uniform_real_distribution<double> U(0, 1);
  for (const bool jam : {true, false}) {
    INFO((jam ? "jams" : "boundary points"));
    int past_local = 0, trials = 0;
    for (int trial = 0; trial < 120; ++trial) {
      INFO("trial " << trial);
      kernel::Scene s;
      s.polygon = random_polygon(rng, 4 + trial % 6);
      s.object_pose = {0, 0, 0};
      const kernel::CompleteSlices sl(s);
      const std::vector<Vec2>& P = sl.polygon();
      const int n = static_cast<int>(P.size());
      // Three boundary points, the first at a vertex v, the others on two edges, each moved by
      // ~1e-7. Jams: edges whose normals positively span the plane with the bisector g of v's
      // normal cone (the minimum is then 0 at u0, within the moves); else a third of the way
      // around each.
      const Vec2 u0(U(rng) - 0.5, U(rng) - 0.5);
      const int v = trial % n;
      auto normal = [&](int e) {
        const Vec2 t = (P[(e + 1) % n] - P[e]).normalized();
        return Vec2(t.y(), -t.x());
      };
      const Vec2 g = (normal((v + n - 1) % n) + normal(v)).normalized();
      auto cross2 = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
      int e1 = (v + n / 3) % n, e2 = (v + 2 * n / 3 + (n % 3 ? 1 : 0)) % n;
      if (jam) {
        e1 = -1;
        for (int a = 0; a < n && e1 < 0; ++a)
          for (int b = 0; b < n; ++b)
            if (cross2(normal(a), -g) > 0.1 && cross2(-g, normal(b)) > 0.1 && normal(a).dot(-g) > 0 &&
                normal(b).dot(-g) > 0) {
              e1 = a, e2 = b;
              break;
            }
        if (e1 < 0) continue;
      }
      std::vector<Vec2> q{P[v]};
      for (int e : {e1, e2}) q.push_back(P[e] + (0.2 + 0.6 * U(rng)) * (P[(e + 1) % n] - P[e]));
      for (Vec2& p : q) p += u0 + 1e-7 * Vec2(U(rng) - 0.5, U(rng) - 0.5);
      for (int i = 0; i < 3; ++i) s.discs[i] = q[i] + sl.centroid();  // theta = 0: the slices' frame, moved
      const kernel::CompleteSlices at(s);
      kernel::OffsetFit f;
      at.jam_margin(0.0, &f);
      std::vector<Vec2> local(at.discs().begin(), at.discs().end());
      const double brute = brute_offset_fit(at.polygon(), local, 3.0);
      if (jam) CHECK(std::abs(f.s) < 1e-6);
      CHECK(f.s == Approx(brute).margin(1e-10));
      ++trials;
      past_local += f.search == kernel::OffsetFit::Search::Wide || f.search == kernel::OffsetFit::Search::Every;
    }
    CHECK(trials > 100);
    CHECK(past_local == 0);
  }
}

TEST_CASE("complete test: agrees with flood fills of free cells on random scenes", "[complete][oracle]") {
  std::mt19937 rng(7);
  int caged = 0, escapes = 0, openings = 0, compared = 0;
  for (int trial = 0; trial < 80 && compared < 24; ++trial) {
    const double r = trial % 2 ? 0.0 : 0.08;
    kernel::Scene s = centred(random_scene(rng, 3 + trial % 5, r));
    const kernel::CompleteCage c = kernel::caged(s);
    if (c.status == kernel::CompleteStatus::Collides) continue;
    // Away from the boundary only: a fill at this resolution cannot decide a margin of 1e-3.
    if (c.caged() && c.margin < 0.02) continue;
    const double d = kernel::diameter(s.polygon);
    const oracle::FloodResult f = oracle::flood_cage(s, 2e-3 * d, 900, 1.5 * d + 1.0, 4000000);
    if (f.verdict == oracle::FloodVerdict::Unknown) continue;
    INFO("trial " << trial << ": " << c.message);
    CHECK(c.caged() == (f.verdict == oracle::FloodVerdict::Caged));
    ++compared;
    (c.caged() ? caged : escapes)++;
    openings += c.reason == kernel::EscapeReason::Opening;
  }
  CHECK(compared >= 20);
  CHECK(caged >= 5);
  CHECK(openings >= 3);  // escapes through an end of the interval, not only at the start orientation
}

TEST_CASE("complete test: COMPLETE.md section 5, caged at 0.98x and escaping at 1.02x the complete MaxICS",
          "[complete]") {
  struct Case {
    const char* name;
    kernel::Scene scene;
    int disc;
    Vec2 dir;
    double complete;
  };
  const std::vector<Case> cases{
      {"unit triangle, midpoints, disc 1 along (0, 1)", oracle::midpoint_triangle(0), 1, {0, 1}, 0.39614},
      {"pentagon, disc 0 along (1, -2)", oracle::notes_pentagon(), 0, {1, -2}, 0.56278},
      {"pentagon, disc 2 along (-1, 1)", oracle::notes_pentagon(), 2, {-1, 1}, 0.97101},
      {"unit triangle, r = 1/10, disc 1 along (0, 1)", oracle::midpoint_triangle(0.1), 1, {0, 1}, 0.42848},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    for (double f : {0.98, 1.02}) {
      kernel::Scene s = c.scene;
      s.discs[c.disc] += f * c.complete * c.dir.normalized();
      const kernel::CompleteCage r = kernel::caged(centred(s));
      INFO("at " << f << ": " << r.message << " [" << r.lo << ", " << r.hi << "]");
      CHECK(r.caged() == (f < 1));
    }
  }
}

TEST_CASE("complete MaxICS: COMPLETE.md section 5's figures", "[complete]") {
  struct Case {
    const char* name;
    kernel::Scene scene;
    int disc;
    Vec2 dir;
    double ics, complete;
  };
  const std::vector<Case> cases{
      {"unit triangle, midpoints, disc 1 along (0, 1)", oracle::midpoint_triangle(0), 1, {0, 1}, 0.39614, 0.39614},
      {"pentagon, disc 0 along (1, -2)", oracle::notes_pentagon(), 0, {1, -2}, 0.47932, 0.56278},
      {"pentagon, disc 2 along (-1, 1)", oracle::notes_pentagon(), 2, {-1, 1}, 0.89496, 0.97101},
      {"unit triangle, r = 1/10, disc 1 along (0, 1)", oracle::midpoint_triangle(0.1), 1, {0, 1}, 0.37564, 0.42848},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const kernel::CompleteMaxIcs m = kernel::max_ics_complete(centred(c.scene), c.disc, c.dir);
    INFO(m.message << ", steps " << m.steps << ", evaluations " << m.evaluations);
    REQUIRE(m.status == kernel::MaxIcsStatus::Ok);
    CHECK(m.max_ics == Approx(c.complete).epsilon(2e-5));
  }
}

namespace {
/// A random direction that releases disc k from an immobilizing grasp: (R n_k) . v < 0.
Vec2 releasing_direction(std::mt19937& rng, const kernel::Scene& s, int k) {
  std::uniform_real_distribution<double> U(-M_PI / 2 + 0.2, M_PI / 2 - 0.2);
  const Vec2 out = -kernel::rotate(s.object_pose.theta, kernel::inward_normal(s.polygon, s.contact_edges[k]));
  return kernel::rotate(U(rng), out);
}
}  // namespace

TEST_CASE("complete criterion is never stricter than the paper's: complete MaxICS >= ICS MaxICS", "[complete][property]") {
  std::mt19937 rng(1213);
  std::uniform_real_distribution<double> U(-1, 1);
  int compared = 0, longer = 0;
  for (int trial = 0; compared < 24 && trial < 200; ++trial) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + trial % 10);
    s.object_pose = {U(rng), U(rng), M_PI * U(rng)};
    const double r = trial % 2 ? 0.0 : 0.03;
    if (!oracle::random_immobilizing_grasp(rng, s, r)) continue;
    const int k = static_cast<int>(rng() % 3);
    const Vec2 dir = releasing_direction(rng, s, k);
    const kernel::MaxIcsResult ics = kernel::max_ics(s, k, dir);
    if (ics.status != kernel::MaxIcsStatus::Ok) continue;
    INFO("trial " << trial << ", n = " << s.polygon.size() << ", r = " << r);
    // The immobilizing start is caged with a one-point interval.
    const kernel::CompleteCage start = kernel::caged(s);
    REQUIRE(start.caged());
    CHECK(start.hi - start.lo < 1e-6);
    // Wherever the ICS criterion holds, the complete one does.
    kernel::Scene half = s;
    half.discs[k] += 0.5 * ics.max_ics * dir.normalized();
    CHECK(kernel::caged(centred(half)).caged());
    const kernel::CompleteMaxIcs c = kernel::max_ics_complete(s, k, dir);
    INFO(c.message);
    REQUIRE(c.status == kernel::MaxIcsStatus::Ok);
    // Equal where the ICS criterion is tight (its event is a pair event): to the travel tolerance.
    CHECK(c.max_ics >= ics.max_ics - 1e-9 * kernel::diameter(s.polygon));
    longer += c.max_ics > ics.max_ics * 1.01;
    ++compared;
  }
  CHECK(compared == 24);
  CHECK(longer > 0);  // the criterion is sufficient only: some motions go further
}

TEST_CASE("regression: a shallow jam neck taken for a passage made the complete MaxICS shorter than the ICS one",
          "[complete][regression]") {
  // A random triangle (the benchmark pool's instance 40, r = 0.03): the first step of the walk
  // (0.065) scanned the holes with a tolerance of 0.01 x the step, so a jam band less than
  // 6.5e-4 deep joined the object's interval to one 1.6 rad away; that one opened at 0.1127,
  // reported as the cage's end although the ICS criterion alone holds to 0.3112.
  kernel::Scene s;
  s.polygon = {{-0.57811675485757263, 1.0916899016624575}, {-1.2710382385250492, -0.009031885907306636},
               {1.1059663770424746, -0.9039531119668226}};
  s.disc_radius = 0.03;
  s.object_pose = {-0.69436835659747442, -0.37790832774700922, 2.8065505265579356};
  s.discs = {Vec2(-0.95573991055865881, -0.51254623571296609), Vec2(-0.32140818000192672, -0.055729216094952183),
             Vec2(0.064261225784008835, -1.1808616665486915)};
  s.contact_edges = {2, 1, 0};
  const Vec2 dir(0.52790106585922836, -0.84930587226551679);
  const kernel::MaxIcsResult ics = kernel::max_ics(s, 2, dir);
  REQUIRE(ics.status == kernel::MaxIcsStatus::Ok);
  CHECK(ics.max_ics == Approx(0.311188).epsilon(1e-5));
  const kernel::CompleteMaxIcs c = kernel::max_ics_complete(s, 2, dir);
  INFO(c.message);
  REQUIRE(c.status == kernel::MaxIcsStatus::Ok);
  CHECK(c.max_ics >= ics.max_ics - 1e-9 * kernel::diameter(s.polygon));
  // The flood fill (no shared code) agrees that the object is still caged at 0.3, between the
  // old figure and the ICS one.
  kernel::Scene at = s;
  at.discs[2] += 0.3 * dir;
  at = centred(at);
  REQUIRE(kernel::caged(at).caged());
  const double d = kernel::diameter(s.polygon);
  CHECK(oracle::flood_cage(at, 1e-3 * d, 1800, 1.5 * d + 1.0, 4000000).verdict == oracle::FloodVerdict::Caged);
}

TEST_CASE("complete MaxICS: the same after rigid motions and scalings of the scene", "[complete][invariance]") {
  const kernel::Scene base = centred(oracle::notes_pentagon());
  const kernel::CompleteMaxIcs ref = kernel::max_ics_complete(base, 0, Vec2(1, -2));
  REQUIRE(ref.status == kernel::MaxIcsStatus::Ok);
  for (double scale : {1e-3, 1.0, 1e3})
    for (double offset : {0.0, 1e6}) {
      const double turn = 0.7;
      kernel::Scene s = base;
      const Vec2 shift(offset, -0.5 * offset);
      for (auto& v : s.polygon) v *= scale;
      s.disc_radius *= scale;
      const Vec2 t0(s.object_pose.x, s.object_pose.y);
      s.object_pose = {0, 0, s.object_pose.theta + turn};
      const Vec2 t = kernel::rotate(turn, scale * t0) + shift;
      s.object_pose.x = t.x(), s.object_pose.y = t.y();
      for (int i = 0; i < 3; ++i) s.discs[i] = kernel::rotate(turn, scale * base.discs[i]) + shift;
      INFO("scale " << scale << ", offset " << offset);
      const kernel::CompleteMaxIcs m = kernel::max_ics_complete(s, 0, kernel::rotate(turn, Vec2(1, -2)));
      REQUIRE(m.status == kernel::MaxIcsStatus::Ok);
      CHECK(m.max_ics / scale == Approx(ref.max_ics).epsilon(offset > 0 && scale < 1 ? 1e-4 : 1e-7));
      CHECK(m.event.kind == ref.event.kind);
    }
}

TEST_CASE("regression: the hole interval's scan jumped over a jam band and merged two holes", "[complete][regression]") {
  // A pentagon (r = 0.05) during a rotation cycle of `ics plan --criterion complete`: the
  // object's hole is [0.173, 0.630], a second hole [-0.416, -0.315] lies past a band 0.47 rad
  // wide and 0.021 deep. From 0.4028 (near the hole's peak, where the jam margin is flat) the
  // walk's secant probe landed past the band and the next hole; the bracket it formed held
  // three crossings, and the interval was reported as [-0.416, 0.630].
  kernel::Scene s;
  s.polygon = {{-0.59041811101198061, -0.36492135192604797}, {0.48384320225070088, -0.53853936899576271},
               {0.95831304504211845, 0.083730156508185244}, {0.52112119659730483, 0.83723956318850923},
               {-0.023963433223937007, 0.62246354593941922}};
  s.disc_radius = 0.050000000000000003;
  s.object_pose = {1000.0, 1000.0, 0.0};
  s.contact_edges = {0, 2, 4};
  s.discs = {Vec2(1000.4701551885167, 999.39443860890378), Vec2(1000.5801747913396, 1000.614766956737),
             Vec2(999.71591518743355, 1000.2695256579927)};
  const kernel::CompleteSlices sl(s);
  for (double from : {0.4028, 0.4, 0.3, 0.55}) {
    INFO("scan from " << from);
    const kernel::CompleteCage c = kernel::hole_interval(s, from);
    REQUIRE(c.caged());
    // The oracle: the jam margin on a grid of the reported interval (no common point anywhere
    // inside it), and just past each end (a jam there).
    double least = INFINITY;
    for (int i = 0; i <= 2000; ++i) least = std::min(least, sl.jam_margin(c.lo + (c.hi - c.lo) * i / 2000));
    CHECK(least > -1e-9);
    CHECK(sl.jam_margin(c.lo - 1e-3) < 0);
    CHECK(sl.jam_margin(c.hi + 1e-3) < 0);
    CHECK(c.lo == Approx(0.173107).margin(1e-5));
    CHECK(c.hi == Approx(0.629848).margin(1e-5));
  }
}

TEST_CASE("regression: the caged test's scan from the peak of a hole jumped a band 0.11 deep into the next hole",
          "[complete][regression]") {
  // A loose hexagon grasp (r = 0.05; a new-user sweep, 2026-12-21): holes at [-2.018, -1.13] and
  // [-0.4705, 0.4705] with a band between them 0.11 deep. The object's orientation 0 is the exact
  // peak of its hole (the scene is symmetric there), the walk's secant probe jumped 2 rad, and its
  // three samples before the crossing all missed the band: `caged` reported [-2.018, 0.470]. The
  // complete MaxICS of disc 0 along (0.995, 0.097) then ended where the other hole shrinks to
  // nothing (0.2426), below the paper's MaxICS (0.3011): the soundness property failed.
  kernel::Scene s;
  s.polygon = {{-0.87251141994461434, 0.48517540435227041}, {-0.83950328714345668, -0.046811446805016213},
               {0.1016488867989567, -0.82454196273251179},   {0.77329803686945719, -0.071718910357807211},
               {0.83709258677443166, 0.0024768012996872479}, {0.37722090999547259, 0.92521784630146087}};
  s.disc_radius = 0.05;
  s.object_pose = {0, 0, 0};
  s.contact_edges = {1, 4, 5};
  s.discs = {Vec2(-0.52526349071960854, -0.47578478613814762), Vec2(0.7250819116209346, 0.52261835479081198),
             Vec2(-0.2516836157150521, 0.88263241350903932)};
  const kernel::CompleteCage c = kernel::caged(s);
  REQUIRE(c.caged());
  // Oracles: the jam margin on a grid of the interval (no common point inside it) and past each
  // end (a jam there); the paper's feasible arc of the triangle slices, in closed form (its
  // enclosure holds: the ICS is the object's component here).
  const kernel::CompleteSlices sl(s);
  double least = INFINITY;
  for (int i = 0; i <= 2000; ++i) least = std::min(least, sl.jam_margin(c.lo + (c.hi - c.lo) * i / 2000));
  CHECK(least > -1e-9);
  CHECK(sl.jam_margin(c.lo - 1e-3) < 0);
  CHECK(sl.jam_margin(c.hi + 1e-3) < 0);
  CHECK(sl.jam_margin(-0.8) < -0.09);  // the band the scan jumped
  const auto frame = kernel::make_cage_frame(s);
  REQUIRE(frame);
  const kernel::EnclosureCheck ics = kernel::check_enclosure(kernel::cage_family(*frame, s.discs), 0.0);
  REQUIRE(ics.caged());
  CHECK(c.lo == Approx(ics.arc.centre - ics.arc.half_width).margin(1e-6));
  CHECK(c.hi == Approx(ics.arc.centre + ics.arc.half_width).margin(1e-6));
  const Vec2 dir(0.9952558571796668, 0.097292233757719046);
  const kernel::MaxIcsResult paper = kernel::max_ics(s, 0, dir);
  const kernel::CompleteMaxIcs complete = kernel::max_ics_complete(s, 0, dir);
  REQUIRE(paper.status == kernel::MaxIcsStatus::Ok);
  REQUIRE(complete.status == kernel::MaxIcsStatus::Ok);
  CHECK(complete.max_ics >= paper.max_ics - 1e-9 * kernel::diameter(s.polygon));
}

TEST_CASE("regression: a reachable hole that vanished while another lived on was dropped, not a squeeze",
          "[complete][regression]") {
  // A nonagon (r = 50, 1e6 from the origin, here about its vertex mean) before the closing move of
  // a translation cycle of `ics plan --criterion complete`: the object's hole A lies around
  // -0.52 rad, a second one B (split off A in an earlier move: the object may be in either)
  // around 1.85 rad. Disc 1 closes; B splits again near 0.61 of the move and shrinks to nothing
  // at 0.77. The walk dropped B and went on; the plan's certifier, following B, could not prove
  // the move past 0.61.
  kernel::Scene s;
  s.polygon = {{-981.5038220384466, -172.68149899649555}, {-459.81811197674665, -848.0284191440255},
               {103.96031216510333, -671.1713630843856},  {695.4322799589033, -477.47351414935554},
               {665.7607868896033, -99.17011133911555},   {627.0326007990034, 282.18468507809445},
               {74.16833589180334, 597.0697570881945},    {-110.56817442192667, 685.4349073937944},
               {-614.4642072672966, 703.8355571532944}};
  s.disc_radius = 50;
  s.object_pose = {-0.3411909545949865, -0.07066873945785722, -0.5235987755982988};
  s.contact_edges = {0, 2, 5};
  s.discs = {Vec2(-946.482134997549, -74.47969177733104), Vec2(6.0094475830981, -767.3683936765883),
             Vec2(545.5406871266006, 289.79618827930614)};
  const Vec2 to(24.14612852963295, -681.0587168373991);
  const double length = (to - s.discs[1]).norm(), diam = kernel::diameter(s.polygon);
  const kernel::CompleteCage a = kernel::hole_interval(s, -0.52), b = kernel::hole_interval(s, 1.85);
  REQUIRE(a.caged());
  REQUIRE(b.caged());
  REQUIRE(a.hi < b.lo);  // two holes
  kernel::CompleteMotionOptions m;
  m.max_travel = m.record_at = length / diam;
  const Vec2 dir = (to - s.discs[1]) / length;
  // From A alone: caged over the whole move.
  const kernel::CompleteMaxIcs alone = kernel::max_ics_complete(s, 1, dir, kernel::ReachableSet{{{a.lo, a.hi}}}, m);
  CHECK(alone.event.kind == kernel::CompleteMotionEvent::Kind::Limit);
  // From A and B: B vanishes on the way, a squeeze.
  const kernel::CompleteMaxIcs both =
      kernel::max_ics_complete(s, 1, dir, kernel::ReachableSet{{{a.lo, a.hi}, {b.lo, b.hi}}}, m);
  REQUIRE(both.event.kind == kernel::CompleteMotionEvent::Kind::Vanishes);
  CHECK(both.max_ics / length > 0.6);
  CHECK(both.max_ics / length < 0.9);
  CHECK(both.event.theta > b.lo - 0.3);
  CHECK(both.event.theta < b.hi + 0.3);
  // The jam margin on a grid (no walk): near the event's orientation a hole before the event and
  // none 2% of the move after. B's two parts after its split vanish at different travels (the
  // part around 1.76 rad at 0.730 of the move, the one around 1.95 at 0.771, grid values); the
  // first is the squeeze. Until 2026-12-20 the walk said about 0.77, the second part's end; with
  // steps checked at their ends only, the split and the first part's end fell inside one step
  // (from 0.50 to 0.75 of the move), and the holes at each step's middle now show it.
  auto largest_margin = [&](double travel, double lo, double hi) {
    kernel::Scene at = s;
    at.discs[1] = s.discs[1] + travel * dir;
    const kernel::CompleteSlices sl(at);
    double best = -INFINITY;
    for (int i = 0; i <= 1000; ++i) best = std::max(best, sl.jam_margin(lo + (hi - lo) * i / 1000));
    return best;
  };
  const double near_lo = both.event.theta - 0.1, near_hi = both.event.theta + 0.1;
  CHECK(largest_margin(both.max_ics - 0.02 * length, near_lo, near_hi) > 0);
  CHECK(largest_margin(both.max_ics + 0.02 * length, near_lo, near_hi) < 0);
  // The first of B's parts to vanish: up to 2% of the move past the event a hole is left in B.
  CHECK(largest_margin(both.max_ics + 0.02 * length, 1.2, 2.4) > 0);
}

TEST_CASE("complete margins along a straight move: the jam margin is convex, the pair margins concave in the travel",
          "[complete][property]") {
  // The complete MaxICS checks each step at its two ends only on the strength of this
  // (docs/math.md, section 7). Midpoint convexity on random scenes (r = 0 and 0.05) and moves,
  // at fixed orientations: for the kernel's fit on many triples, and for the brute-force
  // minimisation on a few (an oracle that shares no code with the fit).
  std::mt19937 rng(2012);
  std::uniform_real_distribution<double> U(0, 1);
  int triples = 0, brute = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const double r = trial % 2 ? 0.05 : 0.0;
    const kernel::Scene s = random_scene(rng, 3 + trial % 6, r);
    const int k = trial % 3;
    const Vec2 v = kernel::rotate(2 * M_PI * U(rng), Vec2(1, 0));
    auto at = [&](double t) {
      kernel::Scene m = s;
      m.discs[k] += t * v;
      return kernel::CompleteSlices(m);
    };
    for (int rep = 0; rep < 20; ++rep) {
      const double theta = 2 * M_PI * U(rng), a = -0.5 + U(rng), b = a + 0.05 + 0.6 * U(rng);
      const kernel::CompleteSlices sa = at(a), sb = at(b), sm = at(0.5 * (a + b));
      INFO("trial " << trial << ", theta " << theta << ", travel [" << a << ", " << b << "]");
      CHECK(sm.jam_margin(theta) <= 0.5 * (sa.jam_margin(theta) + sb.jam_margin(theta)) + 1e-12);
      for (auto [i, j] : {std::pair{0, 1}, std::pair{1, 2}, std::pair{0, 2}})
        CHECK(sm.pair_margin(i, j, theta) >= 0.5 * (sa.pair_margin(i, j, theta) + sb.pair_margin(i, j, theta)) - 1e-12);
      ++triples;
      if (rep < 2) {
        // The same for min over u of max_i sd(q_i - u, P), minimised by golden sections.
        auto fit = [&](double t) {
          std::vector<Vec2> q;
          for (int d = 0; d < 3; ++d) q.push_back(kernel::rotate(-theta, s.discs[d] + (d == k ? Vec2(t * v) : Vec2::Zero())));
          return brute_offset_fit(s.polygon, q, 4.0);
        };
        CHECK(fit(0.5 * (a + b)) <= 0.5 * (fit(a) + fit(b)) + 1e-9);
        ++brute;
      }
    }
  }
  CHECK(triples == 240);
  CHECK(brute == 24);
}

TEST_CASE("regression: the complete MaxICS crawled up to its events (550 steps for one merge)", "[complete][regression]") {
  // Steps were limited by Lipschitz bounds in the travel (pair margins above D / 2, an
  // extension to jam margin -D), so near an event they shrank with the margin: on the
  // benchmark's pool one merge took 550 steps and 2.2e5 jam margins. Checked at both ends of
  // each step (convexity), the travel is bisected to its tolerance. The benchmark's generator
  // (3..12-gons, r = 0 and 0.03, seed 1213), its first 16 grasps (up to 214 steps each before):
  // each walk under 80 steps, never stricter than the paper's criterion.
  std::mt19937 rng(1213);
  std::uniform_real_distribution<double> U(-1, 1), A(-M_PI / 2 + 0.2, M_PI / 2 - 0.2);
  int walked = 0, merges = 0;
  while (walked < 16) {
    kernel::Scene s;
    s.polygon = oracle::random_convex_polygon(rng, 3 + walked % 10);
    s.object_pose = {U(rng), U(rng), M_PI * U(rng)};
    if (!oracle::random_immobilizing_grasp(rng, s, walked % 2 ? 0.0 : 0.03)) continue;
    const int k = static_cast<int>(rng() % 3);
    const Vec2 outward = -kernel::rotate(s.object_pose.theta, kernel::inward_normal(s.polygon, s.contact_edges[k]));
    const Vec2 dir = kernel::rotate(A(rng), outward);
    const kernel::MaxIcsResult ics = kernel::max_ics(s, k, dir);
    if (ics.status != kernel::MaxIcsStatus::Ok) continue;
    INFO("grasp " << walked << ", n = " << s.polygon.size());
    const kernel::CompleteMaxIcs c = kernel::max_ics_complete(s, k, dir);
    REQUIRE(c.status == kernel::MaxIcsStatus::Ok);
    CHECK(c.steps < 80);
    CHECK(c.max_ics >= ics.max_ics - 1e-9 * kernel::diameter(s.polygon));
    merges += c.event.kind == kernel::CompleteMotionEvent::Kind::Merge;
    ++walked;
  }
  CHECK(merges >= 4);  // the events that crawled most
}

TEST_CASE("regression: a crawl's bracket past a hole's peak put a closing move's hole on the peak's far side",
          "[complete][regression]") {
  // A user scene (scripts/user_scenes.py --seed 9064, random-4: a 7-gon, r = 0.05, discs at home
  // positions, at 1e6 and scale 1e-3; the planner's frame, where it was found): the capture's
  // closing move of disc 2 ends 1e-9 diameters short of immobilization, the jam margins there are
  // 1e-10 over 4e-4 rad. The hole scan's climbing walk crawled, its doubling probes reached past
  // the hole's peak, and the regula falsi in the bracket stopped at the first point within the
  // tolerance of the level: on the far side of the peak. The walk recorded the reachable set
  // [7.4e-5, 2.5e-4], off the hole (jam margin > 0 on about [-4.4e-5, 4.4e-5]); the plan check
  // then saw the next move (disc 0 released) squeeze it at once, and `ics plan --criterion
  // complete` wrote the paper's plan (58 moves) instead of the complete one (43).
  kernel::Scene s;
  s.polygon = {{-0.29525589304434635, 0.091742835916296644}, {-0.20824461299871083, -0.30765825278656017},
               {-0.063439811122977197, -0.31854658561673904}, {0.29822560009014748, -0.17011480923073358},
               {0.37791085196948154, 0.008538605710738419},   {0.38356177940950886, 0.036108518229909604},
               {-0.1542672813629464, 0.39056627190687482}};
  s.disc_radius = 0.025000000000000001;
  s.object_pose = {0, 0, 0};
  const Vec2 from2(0.21573483679885863, 0.24139975473589428), to2(0.15623854739414031, 0.15112430408473443);
  s.discs = {Vec2(-0.30782305475919247, -0.14970657885272082), Vec2(0.097136735823759993, -0.31259637577414245), from2};
  s.contact_edges = {0, 2, 5};
  const double d = kernel::diameter(s.polygon), length = (to2 - from2).norm();
  kernel::ReachableSet start;
  start.intervals = {{-0.51590758134136316, 0.51590758134136372}};  // the hole before the move
  kernel::CompleteMotionOptions m;  // as the plan check asks (planner/src/complete_moves.cpp)
  m.max_travel = m.record_at = length / d;
  m.travel_tolerance = 1e-6 * m.max_travel;
  const kernel::CompleteMaxIcs close = kernel::max_ics_complete(s, 2, (to2 - from2) / length, start, m);
  REQUIRE(close.status == kernel::MaxIcsStatus::Ok);
  REQUIRE(close.event.kind == kernel::CompleteMotionEvent::Kind::Limit);
  // The oracle: the jam margin at the move's end sampled every 1e-6 rad (no walk): every
  // orientation with a hole must be in the recorded set.
  kernel::Scene end = s;
  end.discs[2] = to2;
  const kernel::CompleteSlices sl(end);
  int holes = 0, missed = 0;
  for (int i = -600; i <= 600; ++i) {
    const double theta = 1e-6 * i;
    if (!(sl.jam_margin(theta) > 0)) continue;
    ++holes;
    missed += !close.reach.contains(theta);
  }
  CHECK(holes > 50);  // the hole is there (about 88 samples)
  CHECK(missed == 0);
  // The next move, disc 0 released, keeps the object caged (it widens the hole).
  end.object_pose = {0, 0, 0};
  const Vec2 release(-0.376056584669611, 0.16354862929464559);
  kernel::CompleteMotionOptions mr;
  mr.max_travel = mr.record_at = (release - end.discs[0]).norm() / d;
  mr.travel_tolerance = 1e-6 * mr.max_travel;
  const kernel::CompleteMaxIcs next =
      kernel::max_ics_complete(end, 0, (release - end.discs[0]).normalized(), close.reach, mr);
  REQUIRE(next.status == kernel::MaxIcsStatus::Ok);
  CHECK(next.event.kind == kernel::CompleteMotionEvent::Kind::Limit);
}
