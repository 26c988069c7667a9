// The complete criterion on a scene as written: decided in the scene's frame, reported in its coordinates.
#include "ics/planner/scene_cage.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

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
  const double scale = scene.frame.scale();
  e.cage = to_world(e.cage, scene);
  if (e.status == kernel::EscapeStatus::Collides) e.message = e.cage.message;
  e.length *= scale;
  if (e.status != kernel::EscapeStatus::Found) return e;
  // The path is linear in the local pose (that of the polygon's centre c); the file's poses are
  // those of the object's own frame, t = origin + scale p - R(theta) c. Between two of them the
  // object moves linearly in (t, theta), so a turn by dtheta bends each point's motion by the
  // chord of an arc of radius |c|: at most |c| (1 - cos(dtheta / 2)) <= |c| dtheta^2 / 8 from the
  // local motion. Each turning segment is cut into pieces whose bend is at most half its clearance
  // (the first leg is a translation and keeps its contact); the clearance reported is the local
  // one less the bend.
  const double c = std::hypot(scene.frame.centre()[0].value, scene.frame.centre()[1].value);
  constexpr int kMaxPieces = 20000;
  std::vector<Pose> local = e.path, world{scene.world.object_pose};
  double clearance = INFINITY;
  auto to_world_pose = [&](const Pose& p) {
    const auto w = scene.frame.pose_to_world(p);
    return Pose{w[0].value, w[1].value, w[2].value};
  };
  for (size_t k = 1; k < local.size(); ++k) {
    const Pose& a = local[k - 1];
    const Pose& b = local[k];
    const double turn = std::abs(b.theta - a.theta);
    const double room = k > 1 ? kernel::segment_clearance(scene.local, a, b) * scale : 0.0;
    int pieces = 1;
    if (turn > 0 && c > 0 && k > 1) {
      const double per = std::sqrt(8 * 0.5 * room / c);  // the turn of a piece bending by room / 2
      pieces = per > 0 ? static_cast<int>(std::min<double>(kMaxPieces, std::ceil(turn / per))) : kMaxPieces;
    }
    const double step = turn / pieces;
    const double bend = c * (1 - std::cos(0.5 * step));
    if (k > 1) clearance = std::min(clearance, room - bend);
    for (int i = 1; i <= pieces; ++i) {
      const double l = static_cast<double>(i) / pieces;
      world.push_back(to_world_pose(i == pieces ? b : Pose{a.x + l * (b.x - a.x), a.y + l * (b.y - a.y),
                                                            a.theta + l * (b.theta - a.theta)}));
    }
  }
  if (!(clearance > 0) && local.size() > 2) {
    // The object's frame lies so far from the object that poses linear in it cannot follow the
    // path within its clearance in kMaxPieces pieces a turn (the scene's own doubles do no better:
    // there each point of the object moves |c| per radian, and the kernel's segment check crawls).
    char b[160];
    std::snprintf(b, sizeof b, "; the object's frame is %.3g of its diameters from it: poses linear in that frame "
                  "would need more than %d per turn", c / (scale > 0 ? kernel::diameter(scene.world.polygon) : 1.0),
                  kMaxPieces);
    e.status = kernel::EscapeStatus::NotFound;
    e.message = "not caged (" + e.cage.message + "), but no escape path could be written" + b;
    e.path.clear();
    return e;
  }
  e.path = world;
  e.clearance = local.size() > 2 ? clearance : e.clearance * scale;
  return e;
}

}  // namespace ics::planner
