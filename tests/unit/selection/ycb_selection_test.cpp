// The five YCB scans (/work/shared/objects, google_16k: 16 384 triangles each) with their YCB
// masses through configs/spatial_surface.yaml, as `graspkit plan ... --set object.mesh.file=...
// --set object.mass=...` runs it: each selects a force-closed tuple whose planned forces hold the
// weight, or is infeasible with the reason naming the weight and the limit. Skipped by name when
// the folder is absent.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include "../../support/sanitizer.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {
namespace {

namespace fs = std::filesystem;

struct Ycb {
  const char* file;
  double mass_kg;  // the YCB object list
};
const Ycb kObjects[] = {{"cracker_box.obj", 0.411},
                        {"mustard_bottle.stl", 0.603},
                        {"mug.obj", 0.118},
                        {"banana.ply", 0.066},
                        {"power_drill.stl", 0.895}};

void PrintTo(const Ycb& y, std::ostream* os) { *os << y.file << ", " << y.mass_kg << " kg"; }

class YcbSelection : public ::testing::TestWithParam<Ycb> {};

TEST_P(YcbSelection, SelectsAHoldingTupleOrNamesTheLimit) {
  const fs::path dir = GRASPKIT_OBJECTS_DIR;
  if (!fs::is_directory(dir)) GTEST_SKIP() << "object meshes folder not found: " << dir;
  const Ycb& o = GetParam();
  std::vector<std::string> overrides = {"object.mesh.file=" + (dir / o.file).string(),
                                        "object.mass=" + std::to_string(o.mass_kg),
                                        // The forces of the chosen tuple from the distributor that
                                        // ranked it (min_force): the test is about the selection.
                                        "stages.forces.plugin=min_force"};
  if (test::kSanitized) {
    overrides.push_back("stages.contacts.with.samples=60");
    overrides.push_back("stages.contacts.with.max_scored=40");
  }
  const Config config = Config::load_file(
      std::string(GRASPKIT_SOURCE_DIR) + "/configs/spatial_surface.yaml", overrides);
  const PluginLoader loader(loader_options(config));
  const Pipeline pipeline(config, loader);
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = pipeline.plan();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double select_s = 0.0;
  for (const StageTiming& t : r.timing) {
    if (t.stage == "contacts") select_s = t.seconds;
  }
  std::printf("[ ycb      ] %-18s %.3f kg: %s in %.2f s (selection %.2f s)%s%s\n", o.file,
              o.mass_kg, r.feasible ? "selected" : "infeasible", s, select_s,
              r.feasible ? "" : ": ", r.reason.c_str());
  if (r.feasible) {
    EXPECT_FALSE(r.selection.candidates.empty());
    EXPECT_LE(r.forces.diagnostics.at("equilibrium_residual_rel"), 1e-9);
    EXPECT_NEAR(r.forces.diagnostics.at("weight_n"), o.mass_kg * 9.81, 1e-9);
    EXPECT_GT(r.contacts.scores.at("epsilon_l1_closure_test"), 0.0);
  } else {
    EXPECT_THAT(r.reason, ::testing::HasSubstr("weight"));
    EXPECT_THAT(r.reason, ::testing::HasSubstr("exceeds"));
    EXPECT_THAT(r.reason, ::testing::HasSubstr("f_max = 5 N"));
  }
}

INSTANTIATE_TEST_SUITE_P(Scans, YcbSelection, ::testing::ValuesIn(kObjects),
                         [](const ::testing::TestParamInfo<Ycb>& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace graspkit
