// Pictures of the complete criterion: an escape path, the capture region of the third disc.
#pragma once

#include <string>
#include <vector>

#include "ics/kernel/escape.hpp"
#include "ics/planner/scene_cage.hpp"
#include "ics/figures/svg.hpp"

namespace ics::figures {

/// The scene, the object's outline along the path (start filled, end dashed), the centroid's path.
Svg escape_picture(const kernel::Scene& scene, const kernel::EscapePath& path, const std::string& caption);

/// A grid of positions of the free disc: caged, escaping, overlapping the object.
struct CaptureRegion {
  int free_disc = 2;
  double x0 = 0, y0 = 0, cell = 1;  ///< lower-left corner and cell size (world)
  int n = 0;                         ///< n x n cells
  std::vector<char> state;           ///< 'c' caged, 'e' escapes, 'o' overlaps the object; row-major from y0
  long caged = 0;
};
/// Decided in the scene's frame (as `ics caged`), the grid reported in the scene's coordinates.
CaptureRegion capture_region(const planner::FramedScene& scene, int fixed_i, int fixed_j, int n);
Svg capture_region_picture(const kernel::Scene& scene, const CaptureRegion& region, const std::string& caption);

}  // namespace ics::figures
