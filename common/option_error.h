#pragma once
// Validation of option structs: one exception that names the option, its value and what
// it must be, so a message can point at the value wherever the options came from (code,
// the command line, or a YAML file through YamlMap::Validate).

#include <stdexcept>
#include <string>

namespace mjr {

/// A bad option value. what() is "field (value) requirement", e.g.
/// "rate_hz (0) must be within [0.001, 1000]".
class OptionError : public std::invalid_argument {
 public:
  OptionError(std::string field, std::string value, std::string requirement)
      : std::invalid_argument(field + " (" + value + ") " + requirement),
        field_(std::move(field)),
        requirement_(std::move(requirement)) {}
  const std::string& field() const { return field_; }
  const std::string& requirement() const { return requirement_; }  ///< "must be ..."

 private:
  std::string field_, requirement_;
};

/// Throws OptionError unless `v` is finite and within [lo, hi].
void RequireWithin(const std::string& field, double v, double lo, double hi);

}  // namespace mjr
