// An independent high-precision oracle (__float128, 113-bit): whether one straight disc move keeps
// the object caged, by direct geometry and sampling. Shares no code with kernel or certifier.
#pragma once

#include "ics/io/plan_io.hpp"

namespace ics::oracle {

/// Decides a one-step plan at the motion parameters s = i / samples (i = 0..samples): the slice
/// is non-empty and every crossing lies on its edge, with the arc's ends found by bisection and
/// the smallest margin by sampling and golden section, all in quadruple precision.
/// Returns true when caged at every sampled s. Writes the smallest margin met.
bool hp_step_caged(const io::PlanSpec& plan, int samples, double* smallest = nullptr);

}  // namespace ics::oracle
