// libFuzzer target: the exact certifier on small plans: a verdict or InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ics/certify/certify.hpp"
#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  ics::io::PlanSpec plan;
  try {
    plan = ics::io::parse_plan(ics::io::parse_json(text));
  } catch (const ics::io::InputError&) {
    return 0;
  }
  // Small plans only: each step costs milliseconds of exact arithmetic.
  if (plan.steps.size() > 4 || plan.scene.polygon.size() > 12) return 0;
  for (const auto& p : plan.scene.polygon)
    for (const auto& c : p)
      if (c.text.size() > 24) return 0;
  try {
    (void)ics::certify::certify_plan(plan);
  } catch (const ics::io::InputError&) {
  }
  return 0;
}
