// Independent oracles for the kernel: brute-force MaxICS and a flood fill of the translation
// slice. They share no code with the closed forms (only the Scene type and Eigen vectors).
#pragma once

#include <array>
#include <random>

#include "ics/kernel/scene.hpp"

namespace ics::oracle {

using kernel::Scene;
using kernel::Vec2;

/// Direct geometry at one orientation: the three contact lines, their pairwise crossings,
/// whether the slice triangle is non-empty, and the smallest enclosure margin (a length along
/// the edges: how far inside its edge each crossing's contact point lies).
struct SliceGeometry {
  bool feasible = false;
  double margin = 0.0;
  Vec2 centroid = Vec2::Zero();  ///< of the three crossings (inside the slice when feasible)
  double size = 0.0;             ///< largest distance from the centroid to a crossing
};
SliceGeometry slice_geometry(const Scene& s, const std::array<Vec2, 3>& discs, double theta);

/// The feasible arc [lo, hi] of a configuration, found by maximising the slack of the third
/// contact line at the crossing of the first two (sampling + golden section) and bisecting to
/// both ends. A maximum >= -point_tolerance counts as a one-point arc. False when empty.
bool feasible_arc(const Scene& s, const std::array<Vec2, 3>& discs, double& lo, double& hi,
                  double point_tolerance = 0.0);

/// Smallest enclosure margin over the orientations [lo, hi] (sampling + golden section).
double min_margin(const Scene& s, const std::array<Vec2, 3>& discs, double lo, double hi);

/// Whether the straight move of disc k from discs[k] to `to` keeps the object caged, checked
/// at `samples` + 1 evenly spaced positions (arc non-empty, enclosure margin >= -margin_tol).
/// Writes the smallest margin met.
bool move_caged(const Scene& s, std::array<Vec2, 3> discs, int k, const Vec2& to, int samples, double margin_tol,
                double point_tolerance, double* smallest = nullptr);

/// The pose at which the discs immobilize the object: the orientation where the slice is
/// largest (a point), and the crossing of the first two lines there.
kernel::Pose immobilized_pose(const Scene& s, const std::array<Vec2, 3>& discs);

/// Brute-force MaxICS of disc k along unit dir: the arc is grown from the object's
/// orientation by stepping and bisection, margins are minimised by sampling and golden
/// section, and delta is scanned then bisected to a relative width rel_tol. Returns -1 when the start is not caged.
double brute_force_max_ics(const Scene& s, int k, const Vec2& dir, double delta_step_rel = 1e-3,
                           double rel_tol = 1e-13);

/// Flood fill of a grid of translations at orientation theta around the slice triangle:
/// true when the free cell containing `seed` does not reach the boundary of a box `box_scale`
/// times the polygon's diameter wide (the object cannot get away translating at this theta).
bool translation_slice_enclosed(const Scene& s, const std::array<Vec2, 3>& discs, double theta, const Vec2& seed,
                                double box_half_width, int cells);

/// A random strictly convex polygon with n vertices (counter-clockwise), diameter about 1..3.
std::vector<Vec2> random_convex_polygon(std::mt19937& rng, int n);

/// A random immobilizing grasp: three edges whose normals positively span, and contact points
/// that are the feet of the perpendiculars from one interior point (so the normals concur).
/// Returns false when this polygon and draw give none.
bool random_immobilizing_grasp(std::mt19937& rng, Scene& s, double r);

}  // namespace ics::oracle
