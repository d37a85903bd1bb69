#pragma once
// Declared plugin parameters and the values bound to them.
//
// A plugin declares its parameters once, as a constant table (ParamDecl is constant-initialised,
// so nothing runs when the library is opened). The host validates a stage's `with:` block against
// the table (unknown key, wrong type, out of range, missing required value) before the plugin is
// constructed, and hands the plugin a Params holding exactly the declared names, with defaults
// filled in. A plugin therefore never sees an unchecked or misspelt key.
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "graspkit/export.hpp"

namespace graspkit {

enum class ParamType : std::uint8_t {
  kBool,
  kInt,
  kDouble,
  kString,  // optionally restricted to `choices`
  kVector,  // list of numbers
  kMatrix,  // list of lists of numbers (rows may differ in length; the plugin checks shape)
};

GRASPKIT_EXPORT const char* to_string(ParamType type);

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

struct ParamDecl {
  const char* name = "";
  ParamType type = ParamType::kDouble;
  // The default as YAML text ("true", "0.5", "balance", "[]"); nullptr means required.
  const char* default_yaml = nullptr;
  const char* unit = "";     // SI unit, "" for dimensionless
  double min = -kNoLimit;    // inclusive; applies to every number of a kInt/kDouble/kVector/kMatrix
  double max = kNoLimit;     // inclusive
  const char* choices = "";  // kString only: "none|balance"; "" means any string
  const char* doc = "";
};

using ParamMatrix = std::vector<std::vector<double>>;
using ParamValue =
    std::variant<bool, std::int64_t, double, std::string, std::vector<double>, ParamMatrix>;

// Thrown by a plugin's constructor when a value passes the declared type and range but is still
// wrong (a matrix of the wrong shape, say). The host turns it into a config error pointing at
// the key's line in the file.
class GRASPKIT_EXPORT ParamError : public std::runtime_error {
 public:
  ParamError(std::string key, const std::string& message);
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

class GRASPKIT_EXPORT Params {
 public:
  void set(std::string name, ParamValue value);
  bool has(std::string_view name) const;

  // Each getter throws ParamError if the name is absent or holds another type; a kInt value is
  // also readable as a double.
  bool get_bool(std::string_view name) const;
  std::int64_t get_int(std::string_view name) const;
  double get_double(std::string_view name) const;
  const std::string& get_string(std::string_view name) const;
  const std::vector<double>& get_vector(std::string_view name) const;
  const ParamMatrix& get_matrix(std::string_view name) const;

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }

 private:
  const ParamValue& at(std::string_view name) const;
  std::map<std::string, ParamValue, std::less<>> values_;
};

}  // namespace graspkit
