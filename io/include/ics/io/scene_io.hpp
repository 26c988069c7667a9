// Scene files (normative format of issue 2): parsing with exact number text, conversion, writing.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ics/io/json.hpp"
#include "ics/io/number.hpp"
#include "ics/kernel/scene.hpp"

namespace ics::io {

using Point = std::array<Number, 2>;

/// A scene as written: every number keeps its text.
struct SceneSpec {
  std::vector<Point> polygon;
  Number disc_radius{"0", 0.0};
  std::array<Number, 3> object_pose{Number{"0", 0.0}, Number{"0", 0.0}, Number{"0", 0.0}};
  /// Disc centres, when the file gives "discs".
  std::optional<std::array<Point, 3>> discs;
  std::array<int, 3> contact_edges{0, 1, 2};
  /// Contact fractions, when the file gives "grasp" instead of "discs".
  std::optional<std::array<Number, 3>> grasp_at;
};

/// Parses a scene object. `prefix` is prepended to field names in errors ("scene." in a plan).
/// With require_discs = false a polygon alone is accepted (for grasp selection).
SceneSpec parse_scene(const JsonValue& v, const std::string& prefix = "", bool require_discs = true);
SceneSpec load_scene(const std::string& path, bool require_discs = true);

/// The floating-point scene (grasp fractions are turned into disc centres here).
kernel::Scene to_kernel(const SceneSpec& spec);

/// Reads a JSON value as a number, an integer or a point; errors name `field`.
Number read_number(const JsonValue& v, const std::string& field);
int read_index(const JsonValue& v, const std::string& field);
Point read_point(const JsonValue& v, const std::string& field);

/// JSON text of a scene (numbers as their written text when the spec came from a file).
std::string scene_to_json(const SceneSpec& spec, int indent = 2);
/// A spec from a floating-point scene (numbers written with 17 significant digits).
SceneSpec from_kernel(const kernel::Scene& scene);

}  // namespace ics::io
