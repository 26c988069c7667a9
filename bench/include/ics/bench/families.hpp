// The instance families of `ics bench`: random release steps and near-degenerate families whose
// exact answers are known by construction, with the floating-point and exact verdicts of a step.
#pragma once

#include <array>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ics/io/plan_io.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/kernel/scene.hpp"

namespace ics::bench {

/// A benchmark instance: a scene written with 17-digit decimals (its exact values are those
/// decimals) and one release step of disc k along unit direction dir.
struct Instance {
  kernel::Scene scene;  ///< the doubles of the written decimals
  int k = 0;
  kernel::Vec2 dir;
  std::optional<io::SceneSpec> exact;  ///< the exact texts, when they are not 17-digit doubles
};

/// How the filtered certifier did against the exact-only one over a run: steps the filter
/// decided, steps it handed on, and verdicts that differed (each one a bug).
struct FilterTally {
  int steps = 0, filtered = 0, fallbacks = 0, differs = 0;
};

/// Floating-point verdicts (with the kernel's tolerance and with none) against exact ones.
struct Tally {
  int n = 0, differs_tol = 0, differs_zero = 0, false_safe = 0, exact_wrong = 0;
  void add(bool exact, bool fp_tol, bool fp_zero) {
    ++n;
    differs_tol += fp_tol != exact;
    differs_zero += fp_zero != exact;
    false_safe += (fp_tol && !exact) || (fp_zero && !exact);
  }
};

std::string txt(double v);
/// base + coeff * 10^-e written exactly as a decimal (base: a short decimal; |coeff| < 100).
std::string exact_sum(const std::string& base, int coeff, int e);
io::Number num(double v);
io::Point point_of(const kernel::Vec2& v);
io::SceneSpec spec_of(const kernel::Scene& s);
io::SceneSpec spec_of(const Instance& in);

/// Random convex n-gon, an immobilizing grasp (feet of the perpendiculars from an interior
/// point), loosened by 1e-9 of the diameter so that the written decimals are exactly caged.
bool random_instance(std::mt19937& rng, int n, Instance& out);
/// The one-step plan moving disc k of the instance to `to` (exact decimal text).
io::PlanSpec one_step(const Instance& in, const io::Point& to);
/// Floating-point verdict of one step with the given tolerance (relative to the diameter).
bool fp_safe(const io::PlanSpec& p, double tol_rel);
/// The exact verdict of a one-step plan, by the exact path (the reference), with the filtered
/// certifier run beside it and compared (counted in `tally` when given).
bool exact_safe(const io::PlanSpec& p, FilterTally* tally);

/// A scene from exact decimal texts (polygon, discs) with r = 0 and the object at the origin.
Instance exact_instance(const std::vector<std::array<std::string, 2>>& poly,
                        const std::array<std::array<std::string, 2>, 3>& discs, int k,
                        std::array<int, 3> edges = {0, 1, 2});
/// Family (b): a contact 4 10^-k from an edge end.
Instance contact_near_end(int kexp);
/// Family (c): edges 2 10^-k rad from anti-parallel.
Instance near_parallel(int kexp);
/// Family (d): a critical curve 10^-k from tangent to the contact curve.
Instance near_tangent(int kexp);
/// A transformed copy of an instance: the world shifted by `shift`, everything scaled by `scale`.
Instance transformed(const Instance& in, double scale, double shift);
/// Family (a) at 10^-k: the step ends at MaxICS (1 + sign 10^-k); exactly, + is refuted, - is safe.
void family_a(const Instance& in, int kexp, Tally& tally, FilterTally* filter);

}  // namespace ics::bench
