// The floating-point check of every reachable part of the object's hole (complete criterion):
// the proof follows one part; after a split the object may be in another, which a move may squeeze.
#pragma once

#include <optional>
#include <string>

#include "ics/kernel/complete.hpp"

namespace ics::certify::complete {

/// What the kernel's walk of every reachable part saw in one step.
struct SqueezeCheck {
  bool squeezed = false;  ///< a reachable part shrank to nothing within the step
  double s = 0.0;         ///< where (fraction of the step), when squeezed
  double theta = 0.0;     ///< the vanishing part's orientation (its middle), when squeezed
  /// The walk could not follow the parts through the step (it saw an opening, which the proof
  /// shows the object's component does not reach, or it failed): `reach` restarted.
  bool restarted = false;
};

/// Follows `reach` (the orientation intervals the object can be in, in floating point) through
/// disc k's straight move from `before` to `after` (the same scene but for disc k) with the
/// kernel's walk, max_ics_complete from a reachable set. Never a proof of a squeeze, and it can
/// miss one (a part thinner than the walk's tolerances); it only keeps the certifier from
/// certifying a step the proof does not cover. On return `reach` is the set at the step's end,
/// or, when `restarted`, the hole at `witness` there (none when there is no hole there).
SqueezeCheck check_reachable_parts(const kernel::Scene& before, const kernel::Scene& after, int k, double witness,
                                   std::optional<kernel::ReachableSet>& reach);

/// Where (a fraction of disc k's move from `before` to `after`) the kernel's walk from `reach`
/// sees the cage break (an opening, a merge with one, a part that vanishes); none when it does
/// not, or without a set. A proposal for the refutations, which prove what they claim.
std::optional<double> kernel_break(const kernel::Scene& before, const kernel::Scene& after, int k,
                                   const std::optional<kernel::ReachableSet>& reach);

/// The set of the object's start: its complete cage's interval (the whole circle when the hole is
/// at every orientation), none when the kernel does not find it caged.
std::optional<kernel::ReachableSet> start_reach(const kernel::CompleteCage& start, double theta0);

}  // namespace ics::certify::complete
