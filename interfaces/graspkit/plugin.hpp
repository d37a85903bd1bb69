#pragma once
// Writing a plugin library: one GRASPKIT_CLASS row per class, one GRASPKIT_PLUGIN_LIBRARY per
// library.
//
//   class MyPlanner : public graspkit::ForceDistributor {
//    public:
//     static constexpr graspkit::ParamDecl kParams[] = {{.name = "gain", ...}};
//     explicit MyPlanner(const graspkit::Params& params);
//     graspkit::ForcePlan distribute(const graspkit::GraspProblem&,
//                                    const graspkit::ContactSet&) override;
//   };
//   GRASPKIT_PLUGIN_LIBRARY(
//       GRASPKIT_CLASS(MyPlanner, graspkit::ForceDistributor, "my_planner", "What it does"))
//
// The table is a constant expression: opening the library runs no code of the plugin's. The
// library exports one extern "C" symbol, graspkit_plugin_table, and nothing else.
#include <cstddef>
#include <cstdint>
#include <iterator>

#include "graspkit/build_tag.hpp"
#include "graspkit/export.hpp"
#include "graspkit/interfaces.hpp"
#include "graspkit/params.hpp"

namespace graspkit {

// Bumped whenever PluginTable, ClassRow or ParamDecl change layout.
inline constexpr std::uint32_t kPluginAbi = 1;
inline constexpr const char* kEntryPointSymbol = "graspkit_plugin_table";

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

}  // namespace plugin_detail
}  // namespace graspkit

#define GRASPKIT_CLASS(Class, Interface, name, description)                                 \
  ::graspkit::ClassRow {                                                                     \
    name, Interface::kInterfaceName, Interface::kVersionMajor, Interface::kVersionMinor,     \
        description, &::graspkit::plugin_detail::create<Class, Interface>,                   \
        &::graspkit::plugin_detail::destroy<Interface>,                                      \
        ::graspkit::plugin_detail::params_of<Class>(),                                       \
        ::graspkit::plugin_detail::param_count_of<Class>()                                   \
  }

#define GRASPKIT_PLUGIN_LIBRARY(...)                                                        \
  namespace {                                                                                \
  constexpr ::graspkit::ClassRow graspkit_plugin_rows_[] = {__VA_ARGS__};                    \
  constexpr ::graspkit::PluginTable graspkit_plugin_table_ = {                               \
      ::graspkit::kPluginAbi, GRASPKIT_BUILD_TAG, graspkit_plugin_rows_,                     \
      std::size(graspkit_plugin_rows_)};                                                     \
  }                                                                                          \
  extern "C" GRASPKIT_EXPORT const ::graspkit::PluginTable* graspkit_plugin_table() {        \
    return &graspkit_plugin_table_;                                                          \
  }
