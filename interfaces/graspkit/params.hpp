#pragma once
// Declared plugin parameters and the values bound to them.
//
// A plugin declares its parameters once, as a constant table (ParamDecl is constant-initialised,
// so nothing runs when the library is opened). The host validates a stage's `with:` block against
// the table (unknown key, wrong type, out of range, missing required value) before the plugin is
// constructed, and hands the plugin a Params holding exactly the declared names, with defaults
// filled in. A plugin therefore never sees an unchecked or misspelt key.
#include <array>
#include <cstddef>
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

// Parameter tables joined at compile time, for plugins that share part of their table (the
// triple-based ContactSelectors extend kTripleSelectionParams, graspkit/planning/triple_selection.hpp):
//   static constexpr auto kParams = concat_params(kOwnFirst, kShared, kOwnLast);
// Each argument is a C array or a std::array of ParamDecl, copied in order; the result is a
// std::array, which GRASPKIT_CLASS takes like a C array.
namespace param_detail {
template <class Table>
struct TableSize;
template <std::size_t N>
struct TableSize<ParamDecl[N]> {
  static constexpr std::size_t value = N;
};
template <std::size_t N>
struct TableSize<std::array<ParamDecl, N>> {
  static constexpr std::size_t value = N;
};
template <class Table>
constexpr std::size_t append(ParamDecl* out, const Table& table) {
  std::size_t n = 0;
  for (const ParamDecl& decl : table) out[n++] = decl;
  return n;
}
}  // namespace param_detail

template <class... Tables>
constexpr std::array<ParamDecl, (param_detail::TableSize<Tables>::value + ...)> concat_params(
    const Tables&... tables) {
  std::array<ParamDecl, (param_detail::TableSize<Tables>::value + ...)> out{};
  std::size_t at = 0;
  ((at += param_detail::append(out.data() + at, tables)), ...);
  return out;
}

// A copy of `table` in which parameter `name` has the description `doc` (a shared parameter
// that one plugin explains in its own words). An unknown name throws, which in a constant
// expression is a compile error.
template <std::size_t N>
constexpr std::array<ParamDecl, N> with_doc(std::array<ParamDecl, N> table, std::string_view name,
                                            const char* doc) {
  bool found = false;
  for (ParamDecl& decl : table) {
    if (std::string_view(decl.name) == name) {
      decl.doc = doc;
      found = true;
    }
  }
  if (!found) throw std::invalid_argument("with_doc: no parameter of that name");
  return table;
}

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
