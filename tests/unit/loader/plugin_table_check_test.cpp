// The plugin table validator on tables no macro would write: every pointer behind a count,
// names, types, ranges. A table from GRASPKIT_PLUGIN_LIBRARY passes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "../../../core/host/src/plugin_table_check.hpp"
#include "graspkit/host/manifest.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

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

// Declared outputs (ABI 2, IndexEvaluator 1.2): one primary scalar with a direction, no
// direction elsewhere, names once per kind, IndexEvaluators only; an ABI 1 table's
// class_outputs is never read (the field is past the end of an ABI 1 table).
TEST(PluginTableCheck, DeclaredOutputs) {
  ClassRow index = row("i");
  index.interface_name = IndexEvaluator::kInterfaceName;
  const OutputDecl good[] = {
      {.name = "psi", .unit = "m rad", .primary = true, .better = Better::kLarger},
      {.name = "psi", .kind = OutputKind::kPerContact, .unit = "m rad"},  // same name, other kind
  };
  ClassOutputs outputs{good, 2};
  const auto check = [&](const ClassRow& r, std::uint32_t abi = kPluginAbi) {
    return plugin_table_problem({abi, "tag", &r, 1, &outputs});
  };
  EXPECT_EQ(check(index), "");
  EXPECT_THAT(check(row("c")), HasSubstr("class 'c' declares outputs but is a "
                                         "graspkit.ContactSelector (only IndexEvaluators do)"));
  EXPECT_EQ(check(row("c"), 1), "");  // ABI 1: not read
  const OutputDecl no_primary[] = {{.name = "psi", .unit = "m rad"}};
  outputs = {no_primary, 1};
  EXPECT_THAT(check(index), HasSubstr("declares 0 primary outputs (needs exactly one)"));
  const OutputDecl two[] = {{.name = "a", .primary = true, .better = Better::kLarger},
                            {.name = "b", .primary = true, .better = Better::kSmaller}};
  outputs = {two, 2};
  EXPECT_THAT(check(index), HasSubstr("declares 2 primary outputs"));
  const OutputDecl undirected[] = {{.name = "a", .primary = true}};
  outputs = {undirected, 1};
  EXPECT_THAT(check(index), HasSubstr("primary output 'a' has no direction"));
  const OutputDecl directed[] = {{.name = "a", .primary = true, .better = Better::kLarger},
                                 {.name = "b", .better = Better::kSmaller}};
  outputs = {directed, 2};
  EXPECT_THAT(check(index), HasSubstr("output 'b' has a direction but is not the primary"));
  const OutputDecl per_contact_primary[] = {
      {.name = "a", .kind = OutputKind::kPerContact, .primary = true, .better = Better::kLarger}};
  outputs = {per_contact_primary, 1};
  EXPECT_THAT(check(index), HasSubstr("output 'a' is primary but not a scalar"));
  const OutputDecl reserved[] = {{.name = "units", .primary = true, .better = Better::kLarger}};
  outputs = {reserved, 1};
  EXPECT_THAT(check(index), HasSubstr("output 0 is named 'units', a key the plan JSON's index "
                                      "object uses itself"));
  const OutputDecl twice[] = {{.name = "a", .primary = true, .better = Better::kLarger},
                              {.name = "a"}};
  outputs = {twice, 2};
  EXPECT_THAT(check(index), HasSubstr("declares output 'a' twice"));
  const OutputDecl unnamed[] = {{.name = nullptr}};
  outputs = {unnamed, 1};
  EXPECT_THAT(check(index), HasSubstr("output 0 has no name"));
  outputs = {nullptr, 3};
  EXPECT_THAT(check(index), HasSubstr("has outputs null but output count 3"));
  outputs = {nullptr, 0};
  EXPECT_EQ(check(index), "");
}

// The macro writes ABI 1 when no class declares outputs (so the library loads into hosts that
// read ABI 1 only) and ABI 2 when one does, with class_outputs parallel to the rows.
class Plain final : public IndexEvaluator {
 public:
  explicit Plain(const Params&) {}
  IndexReport evaluate(const GraspProblem&, const ContactSet&, const ForcePlan&) override {
    return {};
  }
};
class Declared final : public IndexEvaluator {
 public:
  static constexpr OutputDecl kOutputs[] = {
      {.name = "s", .unit = "N", .primary = true, .better = Better::kSmaller}};
  explicit Declared(const Params&) {}
  IndexReport evaluate(const GraspProblem&, const ContactSet&, const ForcePlan&) override {
    return {};
  }
};
constexpr ClassEntry kPlainOnly[] = {GRASPKIT_CLASS(Plain, IndexEvaluator, "plain", "p")};
constexpr ClassEntry kBoth[] = {GRASPKIT_CLASS(Plain, IndexEvaluator, "plain", "p"),
                                GRASPKIT_CLASS(Declared, IndexEvaluator, "declared", "d")};
static_assert(plugin_detail::abi_of(kPlainOnly) == 1);
static_assert(plugin_detail::abi_of(kBoth) == 2);

TEST(PluginTableCheck, TheMacroWritesOutputsParallelToTheRows) {
  constexpr auto rows = plugin_detail::rows_of(kBoth);
  constexpr auto outputs = plugin_detail::outputs_of_entries(kBoth);
  EXPECT_EQ(outputs[0].count, 0u);
  ASSERT_EQ(outputs[1].count, 1u);
  EXPECT_STREQ(outputs[1].outputs[0].unit, "N");
  EXPECT_EQ(plugin_table_problem({kPluginAbi, "tag", rows.data(), 2, outputs.data()}), "");
}

// The manifest carries the outputs (key `outputs`, written only for classes that declare some,
// so manifests of other plugins read and print as before) and reads them back equal.
TEST(PluginTableCheck, ManifestsCarryTheOutputs) {
  constexpr auto rows = plugin_detail::rows_of(kBoth);
  constexpr auto outputs = plugin_detail::outputs_of_entries(kBoth);
  const PluginTable table{kPluginAbi, "tag", rows.data(), 2, outputs.data()};
  const std::string text = manifest_text(table, "lib.so");
  EXPECT_THAT(text, HasSubstr("outputs:"));
  const Manifest manifest = parse_manifest(text, "/tmp/x.plugin.yaml");
  ASSERT_EQ(manifest.classes.size(), 2u);
  EXPECT_TRUE(manifest.classes[0].outputs.empty());
  ASSERT_EQ(manifest.classes[1].outputs.size(), 1u);
  const OutputInfo& s = manifest.classes[1].outputs[0];
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.unit, "N");
  EXPECT_TRUE(s.primary);
  EXPECT_EQ(s.better, Better::kSmaller);
  EXPECT_EQ(manifest_disagreement(manifest, table), "");
  // A manifest that lost the declaration no longer matches the library.
  Manifest stale = manifest;
  stale.classes[1].outputs.clear();
  EXPECT_THAT(manifest_disagreement(stale, table), HasSubstr("class 'declared' differs"));

  constexpr auto plain_rows = plugin_detail::rows_of(kPlainOnly);
  const PluginTable plain{plugin_detail::abi_of(kPlainOnly), "tag", plain_rows.data(), 1};
  EXPECT_THAT(manifest_text(plain, "lib.so"), Not(HasSubstr("outputs")));
  EXPECT_THAT(manifest_text(plain, "lib.so"), HasSubstr("abi: 1\n"));
}

}  // namespace
}  // namespace graspkit
