// The complete criterion on a scene as written: decided in the scene's frame, reported in its coordinates.
#include "ics/planner/scene_cage.hpp"

#include <cmath>

#include "ics/io/error.hpp"

namespace ics::planner {

FramedScene framed_scene(const io::SceneSpec& spec) {
  FramedScene out{PlanFrame::of_scene(spec), io::to_kernel(spec), {}};
  out.local = out.frame.local_scene(spec);
  if (auto e = kernel::validate_polygon(out.local.polygon)) throw io::InputError(e->field, e->message);
  return out;
}

namespace {
/// The frame does not rotate: orientations are the scene's; only lengths scale. An overlap is
/// named (which disc, by how much in the scene's units), as `ics maxics` names it.
kernel::CompleteCage to_world(kernel::CompleteCage c, const FramedScene& scene) {
  c.margin *= scene.frame.scale();
  if (c.status == kernel::CompleteStatus::Collides)
    if (auto e = kernel::disc_overlap(scene.frame.in_scene_units(scene.local))) c.message = e->message;
  return c;
}
}  // namespace

kernel::CompleteCage caged(const FramedScene& scene, const kernel::CompleteOptions& options) {
  return to_world(kernel::caged(scene.local, options), scene);
}

kernel::EscapePath escape_path(const FramedScene& scene, const kernel::EscapeOptions& options) {
  kernel::EscapePath e = kernel::escape_path(scene.local, options);
  e.cage = to_world(e.cage, scene);
  if (e.status == kernel::EscapeStatus::Collides) e.message = e.cage.message;
  kernel::PathFrame frame;
  frame.scale = scene.frame.scale();
  frame.lever = std::hypot(scene.frame.centre()[0].value, scene.frame.centre()[1].value);
  frame.to_target = [&](const Pose& p) {
    const auto w = scene.frame.pose_to_world(p);
    return Pose{w[0].value, w[1].value, w[2].value};
  };
  return kernel::in_frame(scene.local, std::move(e), scene.world.object_pose, frame);
}

}  // namespace ics::planner
