// libFuzzer target: the floating-point kernel on parsed scenes: MaxICS along fixed directions
// must return a status (never crash, never hang), and Ok results must be finite and >= 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ics/io/error.hpp"
#include "ics/io/scene_io.hpp"
#include "ics/kernel/max_ics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ics::kernel::Scene s;
  try {
    const auto spec = ics::io::parse_scene(ics::io::parse_json(text));
    if (spec.polygon.size() > 64) return 0;
    s = ics::io::to_kernel(spec);
  } catch (const ics::io::InputError&) {
    return 0;
  }
  for (int k = 0; k < 3; ++k)
    for (const auto& d : {ics::kernel::Vec2(0, -1), ics::kernel::Vec2(1, 0.5), ics::kernel::Vec2(-0.3, 1)}) {
      const auto r = ics::kernel::max_ics(s, k, d);
      if (r.status == ics::kernel::MaxIcsStatus::Ok && !(r.max_ics >= 0 && std::isfinite(r.max_ics))) std::abort();
    }
  return 0;
}
