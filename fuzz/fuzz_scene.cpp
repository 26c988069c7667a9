// libFuzzer target: the JSON reader and the scene parser must reject garbage with InputError only.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ics/io/error.hpp"
#include "ics/io/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto spec = ics::io::parse_scene(ics::io::parse_json(text), "", false);
    (void)ics::io::scene_to_json(spec);
    if (spec.discs || spec.grasp_at) (void)ics::io::to_kernel(spec);
  } catch (const ics::io::InputError&) {
  }
  return 0;
}
