// COMPLETE.md's reference grasps, built once for every test that uses them.
#pragma once

#include "ics/kernel/scene.hpp"

namespace ics::oracle {

/// The unit equilateral triangle with the discs at the edge midpoints, r outside the edges.
kernel::Scene midpoint_triangle(double r);

/// The pentagon (0,0), (3,-1/2), (4,2), (2,7/2), (-1/2,2), r = 0, discs on edges 0, 2, 4 at the
/// feet of the perpendiculars from (1.7, 1.3) (an immobilizing grasp).
kernel::Scene notes_pentagon();

}  // namespace ics::oracle
