// Approach steps: the moving disc keeps clear of the object at its nominal pose (MPFI intervals).
#pragma once

#include "cage_frame.hpp"
#include "ics/certify/certify.hpp"
#include "mpfi_interval.hpp"

namespace ics::certify::exact {

/// Clearance of the disc path [a, b] from the object at pose p: sign of dist - r
/// (1 clear, -1 hits, 0 touching, decided exactly where the pose does not turn, 2 undecided:
/// touching or too close to call at 16384 bits); *dist its approximate distance.
int approach_clearance(const Frame& f, const QPoint& a, const QPoint& b, const Pose3& p, double* dist);

/// The exact collision witness of an approach from a to b: brackets of the entry and exit of
/// the overlap, found by bisection on the interval predicate, and the deepest sampled overlap.
void collision_witness(const Frame& f, const QPoint& a, const QPoint& b, const Pose3& p, Witness& w);

}  // namespace ics::certify::exact
