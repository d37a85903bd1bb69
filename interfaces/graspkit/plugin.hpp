#pragma once
// Writing a plugin library: one GRASPKIT_CLASS row per class, one GRASPKIT_PLUGIN_LIBRARY per
// library.
//
//   class MyPlanner : public graspkit::ForceDistributor {
//    public:
//     static constexpr graspkit::ParamDecl kParams[] = {{.name = "gain", ...}};
//     // IndexEvaluators also declare what they report (optional; see OutputDecl):
//     //   static constexpr graspkit::OutputDecl kOutputs[] = {{.name = "score", ...}};
//     explicit MyPlanner(const graspkit::Params& params);
//     graspkit::ForcePlan distribute(const graspkit::GraspProblem&,
//                                    const graspkit::ContactSet&) override;
//   };
//   GRASPKIT_PLUGIN_LIBRARY(
//       GRASPKIT_CLASS(MyPlanner, graspkit::ForceDistributor, "my_planner", "What it does"))
//
// The table is a constant expression: opening the library runs no code of the plugin's. The
// library exports one extern "C" symbol, graspkit_plugin_table, and nothing else.
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <type_traits>

#include "graspkit/build_tag.hpp"
#include "graspkit/export.hpp"
#include "graspkit/interfaces.hpp"
#include "graspkit/params.hpp"

namespace graspkit {

// The table layout. Bumped whenever PluginTable, ClassRow, ParamDecl or OutputDecl change
// layout. ABI 2 = ABI 1 + PluginTable::class_outputs appended (nothing else moved), so this
// host reads ABI 1 tables too (their classes declare no outputs). GRASPKIT_PLUGIN_LIBRARY writes
// ABI 1 when no class of the library declares outputs, so such a library still loads into a
// graspkit that reads ABI 1 only.
inline constexpr std::uint32_t kPluginAbi = 2;
inline constexpr std::uint32_t kPluginAbiOldest = 1;
inline constexpr const char* kEntryPointSymbol = "graspkit_plugin_table";

// What an IndexEvaluator reports, declared statically like its parameters, so that tables,
// JSON and comparisons print units and the ranking knows the direction without running the
// plugin. Optional: a plugin without kOutputs keeps working; its values are then printed with the
// unit "?". When a class declares outputs, the host checks every report against them (the
// primary named as declared; no scalar or per-contact value that is not declared).
enum class OutputKind : std::uint8_t {
  kScalar,      // IndexReport::scalars[name]
  kPerContact,  // IndexReport::per_contact[name], one value per contact
};

// Which way the primary scalar ranks grasps; kNone for every other output.
enum class Better : std::uint8_t { kNone, kLarger, kSmaller };

struct OutputDecl {
  const char* name = "";
  OutputKind kind = OutputKind::kScalar;
  const char* unit = "";  // SI text: "m rad", "N", "m", "1" (dimensionless), "count", "flag"
  const char* doc = "";   // one line: what the value means
  // The scalar IndexReport::primary names (exactly one per class that declares outputs), with
  // its direction: kLarger or kSmaller.
  bool primary = false;
  Better better = Better::kNone;
};

// One per class row (ABI >= 2): the class's OutputDecl array, or {nullptr, 0}.
struct ClassOutputs {
  const OutputDecl* outputs;
  std::size_t count;
};

struct ClassRow {
  const char* name;
  const char* interface_name;
  unsigned version_major;
  unsigned version_minor;
  const char* description;
  // create returns a pointer to the *interface* subobject (Interface*), as void*.
  void* (*create)(const Params& params);
  void (*destroy)(void* object);
  const ParamDecl* params;
  std::size_t param_count;
};

struct PluginTable {
  std::uint32_t abi;
  const char* build_tag;
  const ClassRow* classes;
  std::size_t class_count;
  // ABI >= 2 only (read only when abi >= 2): class_count entries, parallel to classes; may be
  // null (no class declares outputs).
  const ClassOutputs* class_outputs = nullptr;
};

// What GRASPKIT_CLASS writes: the row, and the outputs that go into PluginTable::class_outputs.
struct ClassEntry {
  ClassRow row;
  ClassOutputs outputs;
};

namespace plugin_detail {

template <class Class, class Interface>
void* create(const Params& params) {
  return static_cast<Interface*>(new Class(params));
}

template <class Interface>
void destroy(void* object) {
  delete static_cast<Interface*>(object);
}

// A class without parameters need not declare kParams.
template <class Class>
constexpr const ParamDecl* params_of() {
  if constexpr (requires { Class::kParams; }) {
    return std::data(Class::kParams);
  } else {
    return nullptr;
  }
}
template <class Class>
constexpr std::size_t param_count_of() {
  if constexpr (requires { Class::kParams; }) {
    return std::size(Class::kParams);
  } else {
    return 0;
  }
}

// A class without outputs (every interface but IndexEvaluator, or an IndexEvaluator written
// before IndexEvaluator 1.2) need not declare kOutputs.
template <class Class, class Interface>
constexpr ClassOutputs outputs_of() {
  if constexpr (requires { Class::kOutputs; }) {
    static_assert(std::is_same_v<Interface, IndexEvaluator>,
                  "kOutputs is declared by IndexEvaluators only");
    return {std::data(Class::kOutputs), std::size(Class::kOutputs)};
  } else {
    return {nullptr, 0};
  }
}

template <std::size_t N>
constexpr std::array<ClassRow, N> rows_of(const ClassEntry (&entries)[N]) {
  std::array<ClassRow, N> rows{};
  for (std::size_t i = 0; i < N; ++i) rows[i] = entries[i].row;
  return rows;
}
template <std::size_t N>
constexpr std::array<ClassOutputs, N> outputs_of_entries(const ClassEntry (&entries)[N]) {
  std::array<ClassOutputs, N> outputs{};
  for (std::size_t i = 0; i < N; ++i) outputs[i] = entries[i].outputs;
  return outputs;
}
// ABI 1 when no class declares outputs: such a library loads into older hosts too.
template <std::size_t N>
constexpr std::uint32_t abi_of(const ClassEntry (&entries)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    if (entries[i].outputs.count > 0) return kPluginAbi;
  }
  return kPluginAbiOldest;
}

}  // namespace plugin_detail
}  // namespace graspkit

#define GRASPKIT_CLASS(Class, Interface, name, description)                    \
  ::graspkit::ClassEntry {                                                     \
    ::graspkit::ClassRow{name,                                                 \
                         Interface::kInterfaceName,                            \
                         Interface::kVersionMajor,                             \
                         Interface::kVersionMinor,                             \
                         description,                                          \
                         &::graspkit::plugin_detail::create<Class, Interface>, \
                         &::graspkit::plugin_detail::destroy<Interface>,       \
                         ::graspkit::plugin_detail::params_of<Class>(),        \
                         ::graspkit::plugin_detail::param_count_of<Class>()},  \
        ::graspkit::plugin_detail::outputs_of<Class, Interface>()              \
  }

#define GRASPKIT_PLUGIN_LIBRARY(...)                                                   \
  namespace {                                                                          \
  constexpr ::graspkit::ClassEntry graspkit_plugin_entries_[] = {__VA_ARGS__};         \
  constexpr auto graspkit_plugin_rows_ =                                               \
      ::graspkit::plugin_detail::rows_of(graspkit_plugin_entries_);                    \
  constexpr auto graspkit_plugin_outputs_ =                                            \
      ::graspkit::plugin_detail::outputs_of_entries(graspkit_plugin_entries_);         \
  constexpr ::graspkit::PluginTable graspkit_plugin_table_ = {                         \
      ::graspkit::plugin_detail::abi_of(graspkit_plugin_entries_), GRASPKIT_BUILD_TAG, \
      graspkit_plugin_rows_.data(), graspkit_plugin_rows_.size(),                      \
      graspkit_plugin_outputs_.data()};                                                \
  }                                                                                    \
  extern "C" GRASPKIT_EXPORT const ::graspkit::PluginTable* graspkit_plugin_table() {  \
    return &graspkit_plugin_table_;                                                    \
  }
