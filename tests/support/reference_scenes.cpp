// COMPLETE.md's reference grasps.
#include "reference_scenes.hpp"

#include <cmath>

namespace ics::oracle {

kernel::Scene midpoint_triangle(double r) {
  kernel::Scene s;
  s.polygon = {{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}};
  s.contact_edges = {0, 1, 2};
  s.disc_radius = r;
  s.object_pose = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    s.discs[i] = 0.5 * (s.polygon[i] + s.polygon[(i + 1) % 3]) - r * kernel::inward_normal(s.polygon, i);
  return s;
}

kernel::Scene notes_pentagon() {
  kernel::Scene s;
  s.polygon = {{0, 0}, {3, -0.5}, {4, 2}, {2, 3.5}, {-0.5, 2}};
  s.contact_edges = {0, 2, 4};
  s.disc_radius = 0;
  s.object_pose = {0, 0, 0};
  const kernel::Vec2 from(1.7, 1.3);
  for (int i = 0; i < 3; ++i) {
    const kernel::Vec2 a = s.polygon[s.contact_edges[i]], b = s.polygon[(s.contact_edges[i] + 1) % 5], e = b - a;
    s.discs[i] = a + ((from - a).dot(e) / e.squaredNorm()) * e;
  }
  return s;
}

}  // namespace ics::oracle
