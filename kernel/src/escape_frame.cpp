// An escape path found in one frame, written as poses of another fixed to the object.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ics/kernel/escape.hpp"

namespace ics::kernel {

EscapePath in_frame(const Scene& scene, EscapePath e, const Pose& first, const PathFrame& frame, int max_pieces) {
  e.length *= frame.scale;
  if (e.status != EscapeStatus::Found) return e;
  // The path is linear in the scene's pose (that of the polygon's vertex mean c); the target's
  // poses are those of the object's own frame, t = T(p) - R(theta) c. Between two of them the
  // object moves linearly in (t, theta), so a turn by dtheta bends each point's motion by the
  // chord of an arc of radius |c|: at most |c| (1 - cos(dtheta / 2)) <= |c| dtheta^2 / 8 from the
  // scene's motion. The first leg is a translation (it may leave a contact) and keeps its pieces.
  const double c = frame.lever;
  const std::vector<Pose> local = e.path;
  std::vector<Pose> out{first};
  double clearance = INFINITY;
  for (size_t k = 1; k < local.size(); ++k) {
    const Pose& a = local[k - 1];
    const Pose& b = local[k];
    const double turn = std::abs(b.theta - a.theta);
    const double room = k > 1 ? segment_clearance(scene, a, b) * frame.scale : 0.0;
    int pieces = 1;
    if (turn > 0 && c > 0 && k > 1) {
      const double per = std::sqrt(8 * 0.5 * room / c);  // the turn of a piece bending by room / 2
      pieces = per > 0 ? static_cast<int>(std::min<double>(max_pieces, std::ceil(turn / per))) : max_pieces;
    }
    const double step = turn / pieces;
    const double bend = c * (1 - std::cos(0.5 * step));
    if (k > 1) clearance = std::min(clearance, room - bend);
    for (int i = 1; i <= pieces; ++i) {
      const double l = static_cast<double>(i) / pieces;
      out.push_back(frame.to_target(i == pieces ? b : Pose{a.x + l * (b.x - a.x), a.y + l * (b.y - a.y),
                                                           a.theta + l * (b.theta - a.theta)}));
    }
  }
  if (!(clearance > 0) && local.size() > 2) {
    // The object's frame lies so far from the object that poses linear in it cannot follow the
    // path within its clearance in max_pieces pieces a turn (each point of the object moves |c|
    // per radian: the target's doubles do no better, their segment checks crawl).
    char b[200];
    const double d = diameter(scene.polygon) * frame.scale;
    std::snprintf(b, sizeof b, "; the object's frame is %.3g of its diameters from it: poses linear in that frame "
                  "would need more than %d per turn", d > 0 ? c / d : 0.0, max_pieces);
    e.status = EscapeStatus::NotFound;
    e.message = "not caged (" + e.cage.message + "), but no escape path could be written" + b;
    e.path.clear();
    return e;
  }
  e.path = std::move(out);
  e.clearance = local.size() > 2 ? clearance : e.clearance * frame.scale;
  return e;
}

}  // namespace ics::kernel
