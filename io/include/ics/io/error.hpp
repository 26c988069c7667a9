// The one exception type of file input: names the field and the problem in one line.
#pragma once

#include <stdexcept>
#include <string>

namespace ics::io {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field.empty() ? message : field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace ics::io
