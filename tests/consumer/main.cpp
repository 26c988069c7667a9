// Uses the installed libraries: a MaxICS in floating point and exactly, the complete test, a certified plan.
#include <cmath>
#include <cstdio>

#include "ics/certify/certify.hpp"
#include "ics/io/plan_io.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/kernel/complete.hpp"
#include "ics/kernel/max_ics.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer SCENE PLAN\n");
    return 2;
  }
  const ics::kernel::Scene paper = ics::kernel::paper_triangle_scene(0.0);
  const auto m = ics::kernel::max_ics(paper, 0, ics::kernel::Vec2(0, -1));
  const auto c = ics::kernel::caged(paper);
  const ics::io::SceneSpec spec = ics::io::load_scene(argv[1]);
  const auto exact = ics::certify::exact_max_ics(spec, 0, ics::io::parse_number("0", "dx"),
                                                 ics::io::parse_number("-1", "dy"), 20, false);
  const ics::certify::Report rep = ics::certify::certify_plan(ics::io::load_plan(argv[2]));
  std::printf("max_ics %.10f caged %d exact %s verdict %s\n", m.max_ics, c.caged() ? 1 : 0, exact.value.c_str(),
              ics::certify::to_string(rep.verdict));
  return std::abs(m.max_ics - 0.3961434957) < 1e-9 && c.caged() && rep.verdict == ics::certify::Verdict::Certified ? 0 : 1;
}
