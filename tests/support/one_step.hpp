// One-step plans for tests and benchmarks (one disc moved straight from its place in a scene), and a
// plan's scene before a step.
#pragma once

#include <string>

#include "ics/io/plan_io.hpp"
#include "ics/kernel/scene.hpp"

namespace ics::oracle {

/// The plan of one step: disc k of `scene` (explicit discs) to its centre + t dir, the target's
/// coordinates written as the shortest decimals of their doubles (%.17g: read back exactly);
/// `criterion` as the plan file would name it ("" for none).
io::PlanSpec one_step_plan(const io::SceneSpec& scene, int k, const kernel::Vec2& dir, double t,
                           const std::string& criterion = "");

/// The plan's scene in floating point with the discs where steps 0..k-1 leave them.
kernel::Scene scene_before_step(const io::PlanSpec& plan, int k);

}  // namespace ics::oracle
