// Internal: writing an exact-text number into nlohmann JSON without changing what it says.
#pragma once

#include <nlohmann/json.hpp>

#include "ics/io/number.hpp"

namespace ics::io::detail {

/// A number stays a JSON number only when that spells exactly the same text; otherwise
/// (rationals, long decimals) it is written as a string, so no written value is changed.
inline nlohmann::ordered_json number_json(const Number& n) {
  if (n.text.find('/') == std::string::npos) {
    auto j = nlohmann::ordered_json::parse(n.text, nullptr, false);
    if (!j.is_discarded() && j.is_number() && j.dump() == n.text) return j;
  }
  return nlohmann::ordered_json(n.text);
}

}  // namespace ics::io::detail
