// The offset solver's inner pieces (kernel/src/complete_internal.hpp) against the definitions:
// its signed distance and nearest feature, which walk the boundary from the farthest edge line.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "complete_internal.hpp"
#include "oracle.hpp"

using namespace ics;
using kernel::Vec2;

namespace {
/// The solver's unit outward normals and offsets of a counter-clockwise polygon.
struct Lines {
  std::vector<Vec2> normals;
  std::vector<double> offsets;
  explicit Lines(const std::vector<Vec2>& poly) {
    const size_t n = poly.size();
    for (size_t e = 0; e < n; ++e) {
      const Vec2 t = (poly[(e + 1) % n] - poly[e]).normalized();
      normals.push_back(Vec2(t.y(), -t.x()));
      offsets.push_back(normals.back().dot(poly[e]));
    }
  }
};

/// By the definition: the distance to each edge segment and each vertex, the nearest kept
/// with the gap to the second nearest feature that is not one of its own ends.
struct Nearest {
  double distance = INFINITY;
  bool inside = true;
  bool vertex = false;
  int index = -1;
  double runner_up = INFINITY;  ///< the nearest feature not adjacent to the nearest one
};

Nearest by_definition(const std::vector<Vec2>& poly, const Vec2& p) {
  const int n = static_cast<int>(poly.size());
  struct F {
    double d;
    bool vertex;
    int index;
  };
  std::vector<F> features;
  Nearest out;
  for (int e = 0; e < n; ++e) {
    const Vec2 a = poly[e], ab = poly[(e + 1) % n] - a;
    if (ab.x() * (p.y() - a.y()) - ab.y() * (p.x() - a.x()) < 0) out.inside = false;
    features.push_back({(p - a).norm(), true, e});
    const double t = (p - a).dot(ab) / ab.squaredNorm();
    if (t > 0 && t < 1) features.push_back({std::abs(ab.x() * (p.y() - a.y()) - ab.y() * (p.x() - a.x())) / ab.norm(), false, e});
  }
  std::sort(features.begin(), features.end(), [](const F& x, const F& y) { return x.d < y.d; });
  out.distance = features[0].d;
  out.vertex = features[0].vertex;
  out.index = features[0].index;
  auto adjacent = [&](const F& f) {  // an edge and its two ends, or a vertex and its two edges
    if (f.vertex == out.vertex) return f.index == out.index;
    const int e = f.vertex ? out.index : f.index, v = f.vertex ? f.index : out.index;
    return v == e || v == (e + 1) % n;
  };
  for (const F& f : features)
    if (!adjacent(f)) {
      out.runner_up = f.d;
      break;
    }
  return out;
}

/// n vertices on a random ellipse at jittered angles (any n; strictly convex).
std::vector<Vec2> ellipse_polygon(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> U(0, 1);
  const double ex = 0.4 + 1.2 * U(rng), turn = 2 * M_PI * U(rng);
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.9 * U(rng)) / n;
    const Vec2 q(ex * std::cos(t), std::sin(t) / ex);
    p.push_back(Vec2(std::cos(turn) * q.x() - std::sin(turn) * q.y(), std::sin(turn) * q.x() + std::cos(turn) * q.y()));
  }
  return p;
}

std::vector<Vec2> with_tiny_edges(std::mt19937& rng, std::vector<Vec2> poly, double length) {
  // Each vertex split into two, `length` apart along the bisector's normal: edges of that length.
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Vec2> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 prev = poly[(i + n - 1) % n], v = poly[i], next = poly[(i + 1) % n];
    if (U(rng) < 0.5) {
      out.push_back(v);
      continue;
    }
    out.push_back(v + 0.5 * length * (prev - v).normalized());
    out.push_back(v + 0.5 * length * (next - v).normalized());
  }
  return out;
}
}  // namespace

TEST_CASE("offset solver: its signed distance and nearest feature are the definition's (random polygons, points "
          "near vertices, tiny edges, scales)",
          "[complete][offset]") {
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> U(-1, 1), A(0, 2 * M_PI);
  int outside = 0, at_vertex = 0, checked_feature = 0;
  for (int round = 0; round < 400; ++round) {
    const int n = 3 + round % 40;
    const double scale = std::pow(10.0, -3 + 6 * (round % 7) / 6.0);
    std::vector<Vec2> poly = n <= 12 ? oracle::random_convex_polygon(rng, n) : ellipse_polygon(rng, n);
    // The solver sees the polygon centred on its vertex mean (CompleteSlices), so no offset here.
    if (round % 3 == 0) poly = with_tiny_edges(rng, poly, 1e-5);
    for (Vec2& v : poly) v = scale * v;
    const Lines lines(poly);
    kernel::complete_detail::OffsetSolver solver{poly, lines.normals, lines.offsets, {}, scale, {}};
    for (int k = 0; k < 50; ++k) {
      // Around the polygon, and close to its vertices (within 1e-6 of the scale).
      const Vec2 base = k % 2 ? poly[rng() % poly.size()] : Vec2(0, 0);
      const double reach = k % 2 ? 1e-6 * scale * std::pow(10.0, 6 * (U(rng) + 1) / 2) : 2.5 * scale;
      const Vec2 p = base + reach * std::abs(U(rng)) * Vec2(std::cos(A(rng)), std::sin(A(rng)));
      bool vertex = false;
      int index = -1;
      const double got = solver.sd(p, &vertex, &index);
      const Nearest want = by_definition(poly, p);
      // The normals of edges 1e-5 long are known to ~1e-11 rad: distances to 1e-10 of the scale.
      const double tol = 1e-10 * scale;
      if (want.inside) {
        // Inside, the solver's value is the largest edge line (minus the distance to the boundary).
        REQUIRE(got <= tol);
        REQUIRE(std::abs(got + want.distance) <= tol);
        continue;
      }
      ++outside;
      INFO("n " << poly.size() << " scale " << scale << " point (" << p.x() << ", " << p.y()
                << ") want " << want.distance << (want.vertex ? " vertex " : " edge ") << want.index << " got " << got
                << (vertex ? " vertex " : " edge ") << index);
      REQUIRE(std::abs(got - want.distance) <= tol);
      // Where the nearest feature is nearer than every other by a margin, it is the one reported
      // (an edge and its ends are at equal distance where the foot is at the end: either).
      if (want.runner_up - want.distance > 1e-9 * scale) {
        ++checked_feature;
        at_vertex += want.vertex;
        const bool same = vertex == want.vertex && index == want.index;
        const int m = static_cast<int>(poly.size());
        const bool end_of_edge = !vertex && want.vertex && (want.index == index || want.index == (index + 1) % m);
        const bool edge_at_end = vertex && !want.vertex && (index == want.index || index == (want.index + 1) % m);
        REQUIRE((same || end_of_edge || edge_at_end));
        if (!same) REQUIRE(std::abs(got - want.distance) <= tol);
      }
    }
  }
  // The draw covers what it is for: points outside, most with a decided nearest feature, many at vertices.
  CHECK(outside > 6000);
  CHECK(checked_feature > 5000);
  CHECK(at_vertex > 1500);
}
