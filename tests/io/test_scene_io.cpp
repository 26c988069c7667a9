// Scene files: the normative format, exact text kept, and one clear error per bad input.
#include <catch2/catch.hpp>

#include "ics/io/error.hpp"
#include "ics/io/scene_io.hpp"

using namespace ics::io;

namespace {
const char* kScene = R"({
  "polygon": [[0, 0], [1, 0], ["1/2", "0.8660254037844386"]],
  "disc_radius": 0,
  "object_pose": [0, 0, 0],
  "discs": [["1/2", 0], ["3/4", "0.4330127018922193"], ["1/4", "0.4330127018922193"]],
  "contact_edges": [0, 1, 2]
})";

std::string error_of(const std::string& text) {
  try {
    parse_scene(parse_json(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the issue's example scene parses with exact text", "[scene_io]") {
  const SceneSpec s = parse_scene(parse_json(kScene));
  REQUIRE(s.polygon.size() == 3);
  CHECK(s.polygon[2][0].text == "1/2");
  CHECK(s.polygon[2][1].text == "0.8660254037844386");
  CHECK(s.discs->at(1)[0].value == 0.75);
  const auto k = to_kernel(s);
  CHECK(k.discs[2].y() == 0.4330127018922193);
}

TEST_CASE("grasp fractions place the discs outside the edges", "[scene_io]") {
  const SceneSpec s = parse_scene(parse_json(R"({"polygon": [[0,0],[2,0],[0,2]], "disc_radius": "0.1",
      "object_pose": [1, 1, 0], "grasp": {"edges": [0, 1, 2], "at": [0.5, "1/2", 0.5]}})"));
  const auto k = to_kernel(s);
  CHECK(k.discs[0].x() == Approx(2.0));
  CHECK(k.discs[0].y() == Approx(0.9));
}

TEST_CASE("a scene written back keeps every number's text", "[scene_io]") {
  const SceneSpec s = parse_scene(parse_json(kScene));
  const SceneSpec again = parse_scene(parse_json(scene_to_json(s)));
  for (size_t i = 0; i < 3; ++i)
    for (int c = 0; c < 2; ++c) CHECK(again.polygon[i][c].text == s.polygon[i][c].text);
  CHECK(again.discs->at(2)[1].text == "0.4330127018922193");
}

TEST_CASE("bad scene files give one clear line naming the field", "[scene_io]") {
  CHECK_THAT(error_of("not json"), Catch::Contains("not valid JSON"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]]})"), Catch::Contains("discs: missing field"));
  CHECK_THAT(error_of(R"({"discs": []})"), Catch::Contains("polygon: missing field"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0]], "discs": []})"), Catch::Contains("at least 3 vertices"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0,3],[0,1]]})"), Catch::Contains("polygon[1]: must have 2 entries"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,"x"],[0,1]]})"), Catch::Contains("polygon[1][1]: not a number"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,true],[0,1]]})"), Catch::Contains("polygon[1][1]: must be a number"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]], "polygon": []})"), Catch::Contains("duplicate key"));
  CHECK_THAT(error_of(std::string(kScene) + " x"), Catch::Contains("not valid JSON"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]], "discs": [[0,0],[1,0],[0,1]], "contact_edges": [0, 1, 5]})"),
             Catch::Contains("contact_edges[2]: edge 5 out of range"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]], "discs": [[0,0],[1,0],[0,1]], "contact_edges": [0, 1, 1]})"),
             Catch::Contains("used twice"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]], "discs": [[0,0],[1,0]], "contact_edges": [0, 1, 2]})"),
             Catch::Contains("discs: must have 3 entries"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]], "disc_radius": "-0.1", "discs": [[0,0],[1,0],[0,1]], "contact_edges": [0,1,2]})"),
             Catch::Contains("disc_radius: must be >= 0"));
  CHECK_THAT(error_of(R"({"polygon": [[0,0],[1,0],[0,1]], "discs": [[0,0],[1,0],[0,1]], "contact_edges": [0, 1.5, 2]})"),
             Catch::Contains("contact_edges[1]: must be an integer"));
  CHECK_THAT(error_of(std::string(100, '[') + std::string(100, ']')), Catch::Contains("nested deeper"));
  CHECK_THAT(error_of("[1, 2] \xff"), Catch::Contains("not valid JSON"));
}

TEST_CASE("files that cannot be read give one line", "[scene_io]") {
  CHECK_THROWS_WITH(load_scene("/nonexistent/scene.json"), Catch::Contains("no such file"));
  CHECK_THROWS_WITH(load_scene("/tmp"), Catch::Contains("is a directory"));
}
