// Cage conditions of MATH.md sections 2-3: slice test, feasible arc, contact curve, enclosure.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "ics/kernel/harmonic.hpp"
#include "ics/kernel/scene.hpp"

namespace ics::kernel {

/// The grown contact line of disc i in the object frame: n . p = d, free side n . p <= d;
/// the real edge is xi = m . p in [xi_lo, xi_hi] with m = rot90(n).
struct ContactLine {
  int edge = 0;
  Vec2 n;             ///< unit inward normal
  double d = 0.0;     ///< n . V_e - r
  double xi_lo = 0.0; ///< m . V_{e+1} (end 1 of the edge)
  double xi_hi = 0.0; ///< m . V_e     (end 0 of the edge)
};

/// Everything about a grasp that does not depend on where the discs are.
struct CageFrame {
  std::array<ContactLine, 3> line;
  std::array<double, 3> w{};  ///< w_0 = n_1 x n_2, w_1 = n_2 x n_0, w_2 = n_0 x n_1; sum w_i n_i = 0
  double sigma = 1.0;         ///< common sign of the w_i
  double w_abs_sum = 0.0;     ///< sum |w_i|, normalises Psi to a length
};

/// Builds the frame; fails (with the reason) when the three inward normals do not
/// positively span the plane, including parallel or anti-parallel contacted edges.
std::optional<CageFrame> make_cage_frame(const Scene& scene, std::string* why = nullptr);

/// One of the twelve enclosure conditions: the crossing of L_j on L_i stays on edge i's side
/// of its end `end` (0: vertex E_i, 1: vertex E_i + 1).
struct EnclosureCondition {
  int i = 0;
  int j = 0;
  int end = 0;
};

/// All cage conditions of a configuration in which disc `moving` travels delta along unit
/// direction `dir` (moving = -1: nothing moves). Every entry is a LinearHarmonic in
/// (theta, delta) measured in length units.
struct CageFamily {
  int moving = -1;
  Vec2 dir = Vec2::Zero();
  /// sigma Psi / sum |w_i|: the slice T(theta) is non-empty iff psi >= 0 (eq. (3) when psi = 0).
  LinearHarmonic psi;
  /// Signed enclosure margins: xi_hi - xi_ij (end 0) and xi_ij - xi_lo (end 1), eq. (6).
  std::array<LinearHarmonic, 12> margin;
  std::array<EnclosureCondition, 12> condition;
};

CageFamily cage_family(const CageFrame& frame, const std::array<Vec2, 3>& discs, int moving = -1,
                       const Vec2& dir = Vec2::Zero());

/// Crossing parameter xi_ij(theta) of L_j on L_i for fixed centres (eq. (6)), a first harmonic.
Harmonic crossing_parameter(const CageFrame& frame, const std::array<Vec2, 3>& discs, int i, int j);

/// The feasible orientations at delta: {psi(., delta) >= 0}. When that is empty but the
/// largest psi is >= -tolerance (a length), the arc is snapped to the single orientation of
/// largest psi and *snapped is set: a grasp written with rounded numbers.
Arc feasible_arc(const CageFamily& family, double delta, double tolerance = 0.0, bool* snapped = nullptr);

/// The enclosure test on a whole arc at delta: the smallest of the twelve margins.
struct EnclosureCheck {
  Arc arc;
  bool snapped = false;
  double min_margin = 0.0;  ///< >= 0: enclosure holds on the whole arc
  int worst = -1;           ///< index into CageFamily::condition
  double worst_theta = 0.0;
  bool caged() const { return !arc.empty() && min_margin >= 0.0; }
};
EnclosureCheck check_enclosure(const CageFamily& family, double delta, double tolerance = 0.0);

/// The same decision without trigonometric calls (the arc's ends from square roots), for the
/// cell tests of MaxICS: the smallest margin over the arc at delta, or *empty = true. Writes the
/// worst condition and the (cos, sin) of where it is reached.
double min_margin_on_arc(const CageFamily& family, double delta, bool* empty, int* worst, double* worst_cos,
                         double* worst_sin);

/// Equilibrium test: the three contact normals (at the object's pose) are concurrent and
/// positively span. Returns the normalised slice value max psi (0: immobilizing; < 0: the
/// discs overlap the object; > 0: loosely caged) and the orientation where it is reached.
struct ImmobilizationCheck {
  bool spanning = false;
  double gap = 0.0;      ///< max over theta of psi, a length
  double theta = 0.0;    ///< argmax
  bool immobilizing(double tolerance) const { return spanning && std::abs(gap) <= tolerance; }
};
ImmobilizationCheck immobilization(const CageFrame& frame, const std::array<Vec2, 3>& discs);

/// ImConfig: the object pose at which the three disc centres immobilize it (the slice is a
/// point). Valid only when immobilization(...).gap is ~0; the pose is L_0 ∩ L_1 ∩ L_2 at argmax.
Pose im_config(const CageFrame& frame, const std::array<Vec2, 3>& discs);

/// ImTransl: the signed distance gamma along unit dir that disc k must travel to
/// immobilize the object (the slice shrinks to a point); the root nearest to zero.
/// Empty when no such position exists (the minimum of the contact curve runs into an
/// asymptote: MATH.md section 4, trap 2).
std::optional<double> im_transl(const CageFrame& frame, const std::array<Vec2, 3>& discs, int k, const Vec2& dir);

/// The three vertices L_0 ∩ L_1, L_0 ∩ L_2, L_1 ∩ L_2 of the slice triangle T(theta) (world
/// translations of the object) for fixed disc centres.
std::array<Vec2, 3> slice_vertices(const CageFrame& frame, const std::array<Vec2, 3>& discs, double theta);

/// Contact curve value delta_c(theta) for the moving disc (eq. (3)): psi(theta, delta_c) = 0.
/// On the physical branch psi.b(theta) > 0, and feasibility means delta >= delta_c.
double contact_curve(const CageFamily& family, double theta);
bool on_physical_branch(const CageFamily& family, double theta);

}  // namespace ics::kernel
