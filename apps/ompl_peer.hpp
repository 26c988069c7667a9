// A sampling-based peer: escape search with OMPL (RRTConnect in SE(2)) against the analytic cage.
#pragma once

#include "ics/kernel/scene.hpp"

namespace ics::apps {

struct EscapeSearch {
  bool escaped = false;  ///< a collision-free path to far away was found
  double seconds = 0.0;
};

/// Searches for a path of the object from its pose to far from the discs (the discs are fixed
/// obstacles of radius r; the object moves in SE(2)); gives up after time_limit seconds.
EscapeSearch ompl_escape(const kernel::Scene& scene, double time_limit);

/// Seeds OMPL's random generator (once, before the first search) for reproducible runs.
void ompl_seed(unsigned seed);

}  // namespace ics::apps
