// An independent check of escape paths: dense samples of each segment, direct polygon-disc distances.
#pragma once

#include <vector>

#include "ics/kernel/scene.hpp"

namespace ics::oracle {

struct PathCheck {
  double min_clearance = 0.0;  ///< over every sample after the first pose (distance minus r)
  double end_distance = 0.0;   ///< of the object's vertex centroid from where it starts
  long samples = 0;
};

/// Samples every segment (the object moving linearly in x, y, theta) so that no point of the
/// object moves more than `step` between samples.
PathCheck check_path(const kernel::Scene& s, const std::vector<kernel::Pose>& path, double step);

}  // namespace ics::oracle
