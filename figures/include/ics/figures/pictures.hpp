// Pictures of scenes and of the (theta, delta) plane: the paper's Figures 2(e), 3 and 8.
#pragma once

#include <string>

#include "ics/kernel/max_ics.hpp"
#include "ics/figures/svg.hpp"

namespace ics::figures {

/// Draws the polygon at its pose, the discs, the contact edges and the inward normals.
/// The scene; with_discs = false draws the polygon alone (a scene file without discs).
void draw_scene(Svg& svg, const kernel::Scene& scene, const std::string& caption, bool with_discs = true);
/// A picture sized to the scene.
Svg scene_picture(const kernel::Scene& scene, const std::string& caption, double extra_margin = 0.0,
                  bool with_discs = true);

/// The contact curve and the twelve critical curves for disc k moving along dir, with the
/// physical branch, the minimum and the critical event marked.
Svg curves_picture(const kernel::Scene& scene, int k, const kernel::Vec2& dir, const kernel::MaxIcsResult& result);

}  // namespace ics::figures
