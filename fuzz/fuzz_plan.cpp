// libFuzzer target: the plan parser; a parsed plan must write back and parse again identically.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ics/io/error.hpp"
#include "ics/io/plan_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ics::io::PlanSpec plan;
  try {
    plan = ics::io::parse_plan(ics::io::parse_json(text));
  } catch (const ics::io::InputError&) {
    return 0;
  }
  const std::string once = ics::io::plan_to_json(plan);
  const std::string twice = ics::io::plan_to_json(ics::io::parse_plan(ics::io::parse_json(once)));
  if (once != twice) std::abort();  // writing and reading must round-trip exactly
  return 0;
}
