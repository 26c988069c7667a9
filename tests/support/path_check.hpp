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

/// Collision-free poses of the object (every disc clear of it by more than r) on an n x n x n grid:
/// orientations over [theta_lo, theta_hi], the object's vertex mean on a grid over the bounding box
/// of the three disc centres, counted where it lies inside their triangle (outside it the object is
/// free beside the discs). A sampled search: finding none shows nothing exactly, finding one shows
/// a free pose there.
long free_poses_between_discs(const kernel::Scene& s, double theta_lo, double theta_hi, int n);

}  // namespace ics::oracle
