// The exact squeeze of a hole bounded by three edge contacts: the triangle of the three contact
// lines shrinks to a point where |(alpha(s), beta(s))| = K, a root of a quadratic in s.
#pragma once

#include <array>
#include <optional>

#include "complete_prover.hpp"

namespace ics::certify::complete {

/// A squeeze located exactly: the motion's s where the object's part vanishes, enclosed.
struct ExactSqueeze {
  Mpfi s;                              ///< the root, enclosed at 256 bits (an algebraic number)
  std::array<int, 3> edges{-1, -1, -1};  ///< the edge of P each disc touches where the hole vanishes
  double theta = 0;                    ///< the orientation where it vanishes (floating point, for people)
};

/// From where the certified proof of a move stopped (s0: the object's part is in `slab` and not
/// empty there), locates the squeeze exactly when the part is the triangle of three edge contacts
/// (the edges the offset fit names at s0) and it closes before the move's end: with s1 just past
/// the root of the triangle's quadratic, proves (Q1) the slab's ends jammed and its pairs meeting
/// on [s0, s1], that on [s0, s1] the slab's free set is that triangle family
/// (Checker::triangle_hole on an arc N around the vanishing orientation, the jam on the rest of the
/// slab), and that the orientation where the triangle is largest stays inside N; the quadratic is
/// positive at s0 and negative at s1 (exact). Then the part is not empty before the root and empty
/// at it: the root is where the cage ends. Nothing when a step cannot be proven (a vertex
/// contact, the normals not spanning the plane, the structure failing on every N tried).
std::optional<ExactSqueeze> exact_squeeze(Prover& pr, const Motion& m, const Slab& slab, double s0, double witness);

/// The converse: from where the proof stopped (s0, as above) the object's part is the triangle of
/// three edge contacts and stays non-empty and enclosed: pieces of s from s0 on, each with the
/// triangle's quadratic positive on it (exact: at its ends and its vertex) and the same structure
/// proven, as far as they reach (`s_end`, 1 at the end of the move: a closing move that stops
/// 1e-20 short of the squeeze; less where the hole, grown again past a pinch, is no longer that
/// triangle: there the box certificates take over again). `theta`: where the triangle is largest
/// at s_end (the witness from there on).
/// `critical`: the triangle closes exactly at the step's end (decided exactly: in rationals for
/// r = 0, by CORE::Expr for r > 0; a move closing exactly onto an immobilizing grasp), caged with
/// zero margin there.
struct TriangleLasts {
  std::array<int, 3> edges{-1, -1, -1};
  double theta = 0;
  double s_end = 0;
  bool critical = false;
};
std::optional<TriangleLasts> triangle_lasts(Prover& pr, const Motion& m, const Slab& slab, double s0, double witness);

/// The start of a first step from an immobilizing grasp, where the box certificates prove the
/// object's part non-empty only from s_free > 0 on (no box shows a point hole): on [0, s_free]
/// that part is the triangle of three edge contacts (the structure proven on [0, s_free], as for
/// triangle_lasts), its quadratic exactly zero at s = 0 (a point: the object's pose; decided in
/// rationals for r = 0, by CORE::Expr for r > 0) and positive on (0, s_free] (quad = s (A s + B):
/// B >= 0 and A s_free + B > 0, rationals). Then the part is the object's pose at s = 0 and not
/// empty after it: no gap is left. The edges, or nothing when a link cannot be proven (a start
/// whose hole is not exactly a point is proven by the boxes from s = 0 on, at rising precision).
std::optional<std::array<int, 3>> triangle_from_point(Prover& pr, const Motion& m, const Slab& slab, double s_free,
                                                      double witness);

}  // namespace ics::certify::complete
