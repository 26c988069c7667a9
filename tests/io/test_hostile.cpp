// Hostile inputs: each gives a clear error or a bounded, correct answer.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "ics/io/error.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/kernel/max_ics.hpp"

using namespace ics;

namespace {
std::string error_of(const std::string& text) {
  try {
    io::parse_scene(io::parse_json(text));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

/// A regular n-gon of radius 1 with three discs at the midpoints of edges 0, n/3, 2n/3 (the
/// normals meet at the centre: immobilizing).
std::string regular_polygon_scene(int n) {
  std::string s = R"({"polygon": [)";
  const double kPi = 3.14159265358979323846;
  std::vector<kernel::Vec2> v;
  for (int i = 0; i < n; ++i) v.emplace_back(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n));
  char buf[80];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s[%.17g, %.17g]", i ? "," : "", v[i].x(), v[i].y());
    s += buf;
  }
  s += R"(], "disc_radius": 0, "object_pose": [0, 0, 0], "grasp": {"edges": [0, )" + std::to_string(n / 3) + ", " +
       std::to_string(2 * n / 3) + R"(], "at": [0.5, 0.5, 0.5]}})";
  return s;
}
}  // namespace

TEST_CASE("numbers with thousands of digits: kept exactly up to the limit, refused beyond", "[hostile]") {
  const std::string long_ok = "0." + std::string(3000, '3');
  CHECK(io::parse_number(long_ok, "x").text == long_ok);
  CHECK(io::parse_number(long_ok, "x").value == Approx(1.0 / 3));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,")" + std::string(5000, '1') + R"("]]})"),
             Catch::Contains("characters (limit 4096)"));
}

TEST_CASE("huge and tiny magnitudes are refused with the limit named", "[hostile]") {
  CHECK_THROWS_WITH(io::parse_number("1e200", "x"), Catch::Contains("[1e-100, 1e100]"));
  CHECK_THROWS_WITH(io::parse_number("-3e-150", "x"), Catch::Contains("[1e-100, 1e100]"));
  CHECK_THROWS_WITH(io::parse_number("1e401", "x"), Catch::Contains("exponent too large"));
  CHECK(io::parse_number("0e-300", "x").value == 0.0);
  CHECK(io::parse_number("1e99", "x").value == 1e99);
}

TEST_CASE("deeply nested and huge JSON, duplicate keys, garbage, bad bytes, empty input", "[hostile]") {
  CHECK_THAT(error_of(std::string(100000, '[') + std::string(100000, ']')), Catch::Contains("nested deeper than 32"));
  CHECK_THAT(error_of(R"({"polygon": [], "polygon": []})"), Catch::Contains("duplicate key"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]]} {})"), Catch::Contains("not valid JSON"));
  CHECK_THAT(error_of("{\"polygon\": \"\xc3\x28\"}"), Catch::Contains("not valid JSON"));
  CHECK_THAT(error_of(""), Catch::Contains("not valid JSON"));
  // A file over the size limit is refused before it is read (a sparse file: no disk used).
  const std::string path = "hostile-huge.json";
  { std::ofstream f(path); }
  REQUIRE(truncate(path.c_str(), (64 << 20) + 1) == 0);
  CHECK_THROWS_WITH(io::load_scene(path), Catch::Contains("larger than"));
  std::remove(path.c_str());
}

TEST_CASE("a polygon with 10^5 vertices: validated and MaxICS computed in bounded time", "[hostile]") {
  // Bounded: validation and MaxICS are linear in the vertex count (ctest's 300 s timeout would
  // catch a quadratic check, which takes hours here).
  const io::SceneSpec spec = io::parse_scene(io::parse_json(regular_polygon_scene(100000)));
  const kernel::Scene s = io::to_kernel(spec);
  CHECK_FALSE(kernel::validate_scene(s));
  const kernel::MaxIcsResult r = kernel::max_ics(s, 0, -kernel::inward_normal(s.polygon, 0));
  REQUIRE(r.status == kernel::MaxIcsStatus::Ok);
  // The edges are 6.3e-5 long: the contact leaves its edge almost at once.
  CHECK(r.max_ics > 0);
  CHECK(r.max_ics < 1e-3);
}
