// An independent oracle for complete caging: flood fills of (x, y, theta) cells from the object's
// pose with direct polygon-disc distance tests (no code shared with the kernel's cage tests).
#pragma once

#include "ics/kernel/scene.hpp"

namespace ics::oracle {

enum class FloodVerdict {
  Escapes,  ///< a chain of cells, every pose of each collision-free, leads beyond escape_radius
  Caged,    ///< the cells that may hold a free pose, reachable from the start, stay within it
  Unknown,  ///< neither could be shown at this resolution (or the cell budget ran out)
};

struct FloodResult {
  FloodVerdict verdict = FloodVerdict::Unknown;
  long cells = 0;  ///< cells visited by both fills
};

/// Cells are cubes of half-size h in translation and half-size pi / angle_cells in orientation,
/// the start cell centred on the object's pose. A cell is surely free when the distance of every
/// disc centre from the object at the cell's centre exceeds r by more than the most any point of
/// the object moves within the cell, possibly free when it exceeds r minus that. Surely free
/// cells sharing a face have a collision-free path through them, so reaching escape_radius (the
/// object's reference point that far from its start) over them proves an escape; a continuous
/// path of free poses crosses only possibly free cells (26-neighbourhoods), so exhausting them
/// within escape_radius proves a cage. Both fills go best-first, farthest from the start first.
/// The object's pose must be strictly free (every disc clear of it): a pose in contact has no
/// surely free cell around it.
FloodResult flood_cage(const kernel::Scene& s, double h, int angle_cells, double escape_radius, long max_cells = 20000000);

}  // namespace ics::oracle
