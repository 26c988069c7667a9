// Disc moves checked with the complete criterion: the object's reachable orientations carried
// from one move to the next (kernel::max_ics_complete from a reachable set).
#pragma once

#include <array>
#include <optional>

#include "ics/kernel/complete.hpp"
#include "ics/planner/types.hpp"

namespace ics::planner {

/// Where the object may be, under the complete criterion, with the discs at `discs` and the
/// object at `pose` (its hole's orientation interval); nothing when that is not a cage.
std::optional<kernel::ReachableSet> complete_reach(const Scene& scene, const std::array<Vec2, 3>& discs,
                                                   const Pose& pose, const Options& options);

struct CompleteMoveCheck {
  bool caged = false;            ///< caged over the whole move (and `margin` past it)
  double allowed = 0.0;          ///< how far the walk went (the complete MaxICS when it stopped short)
  kernel::ReachableSet after;    ///< where the object may be at the end of the move
  kernel::CompleteMotionEvent event;
};

/// What a move must show besides being caged the whole way.
struct MoveDemand {
  /// Caged this far beyond the move (relative to its length): a release or a translation move
  /// keeps room for the next one.
  double margin = 0.0;
  /// Also sample the move for the object's hole vanishing (a squeeze: the disc pushes on after
  /// the object is held) or thinning below a pinch before the end. The planner asks it of every
  /// move, as the check of a plan as written does (a release that pinched the object on its way
  /// was planned, then refused). Only with one reachable interval after the move.
  bool sample_squeezes = false;
};

/// The sampling of MoveDemand::sample_squeezes alone: the object's hole, followed from the
/// middle of reach's first interval, vanishes on the way or thins below the pinch (0.05 of the
/// slack) before the end. For a cycle the paper's criterion accepted under the complete one: a
/// rotation cycle's closing move, caged by the ICS criterion 2.4 times as far as it goes, thinned
/// the hole to 6e-12 of the diameter at 0.99976 of the move; the plan's own check refused it, and
/// the paper's plan was written instead of the complete one.
bool pinches_on_the_way(const Scene& scene, const std::array<Vec2, 3>& discs, const kernel::ReachableSet& reach,
                        int k, const Vec2& to, const Options& options);

/// Moving disc k straight from discs[k] to `to` with the object anywhere in `reach`: caged the
/// whole way, and what `demand` asks for.
CompleteMoveCheck check_move_complete(const Scene& scene, const std::array<Vec2, 3>& discs,
                                      const kernel::ReachableSet& reach, int k, const Vec2& to,
                                      const MoveDemand& demand, const Options& options);

}  // namespace ics::planner
