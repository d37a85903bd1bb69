// The plugin table validator on tables no macro would write: every pointer behind a count,
// names, types, ranges. A table from GRASPKIT_PLUGIN_LIBRARY passes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "../../../core/host/src/plugin_table_check.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;

void* create(const Params&) { return nullptr; }
void destroy(void*) {}

constexpr ParamDecl kGood[] = {{.name = "gain", .min = 0.0, .max = 1.0}};

ClassRow row(const char* name = "a") {
  return {name, "graspkit.ContactSelector", 1, 0, "d", create, destroy, kGood, 1};
}

TEST(PluginTableCheck, AGoodTablePasses) {
  const ClassRow rows[] = {row("a"), row("b")};
  EXPECT_EQ(plugin_table_problem({kPluginAbi, "tag", rows, 2}), "");
  EXPECT_EQ(plugin_table_problem({kPluginAbi, "tag", nullptr, 0}), "");
}

TEST(PluginTableCheck, NullPointersBehindCounts) {
  EXPECT_EQ(plugin_table_problem({kPluginAbi, "tag", nullptr, 3}),
            "classes is null but class_count is 3");
  ClassRow r = row();
  r.params = nullptr;
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &r, 1}),
              HasSubstr("('a') has params null but param_count 1"));
  r = row();
  r.create = nullptr;
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &r, 1}), HasSubstr("null create"));
  r = row(nullptr);
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &r, 1}),
              HasSubstr("class row 0 has no name"));
  r = row();
  r.interface_name = nullptr;
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &r, 1}), HasSubstr("no interface name"));
}

TEST(PluginTableCheck, ImplausibleCountsDuplicatesAndBadParameters) {
  const ClassRow r = row();
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &r, std::size_t{1} << 40}),
              HasSubstr("more than 4096"));
  const ClassRow twice[] = {row("a"), row("a")};
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", twice, 2}),
              HasSubstr("'a' is listed twice"));
  const ParamDecl bad_range[] = {{.name = "x", .min = 2.0, .max = 1.0}};
  ClassRow p = row();
  p.params = bad_range;
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &p, 1}),
              HasSubstr("parameter 0 has min > max"));
  const ParamDecl nan_bound[] = {{.name = "x", .min = std::numeric_limits<double>::quiet_NaN()}};
  p.params = nan_bound;
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &p, 1}), HasSubstr("NaN bound"));
  const ParamDecl unnamed[] = {{.name = nullptr}};
  p.params = unnamed;
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &p, 1}),
              HasSubstr("parameter 0 has no name"));
  const ParamDecl doubled[] = {{.name = "x"}, {.name = "x"}};
  p.params = doubled;
  p.param_count = 2;
  EXPECT_THAT(plugin_table_problem({kPluginAbi, "tag", &p, 1}), HasSubstr("'x' twice"));
}

}  // namespace
}  // namespace graspkit
