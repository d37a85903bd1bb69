// IndexEvaluators monte_carlo_contact and ferrari_canny as pipeline stages on the paper config.
#include <gtest/gtest.h>

#include <cmath>

#include "graspkit/pipeline/pipeline.hpp"
#include "graspkit/config/problem_config.hpp"

namespace graspkit {
namespace {

const std::string kConfig = std::string(GRASPKIT_SOURCE_DIR) + "/configs/paper_pentagon.yaml";

PlanResult plan(const std::vector<std::string>& overrides) {
  const Config config = Config::load_file(kConfig, overrides);
  const PluginLoader loader(loader_options(config));
  return Pipeline(config, loader).plan();
}

// Eq. 16 targets of the paper: with no pose error at all every fingertip presses (dr > 0), so
// the fraction is 1 with zero standard error; with 6 mm (beyond every dr_i, about 3.4 mm) and
// 0.25 rad some samples lose contact.
TEST(MonteCarloContactPlugin, PaperTargets) {
  const PlanResult none =
      plan({"stages.index={plugin: monte_carlo_contact, with: {samples: 1000, "
            "max_translation: 0, phi: 0}}"});
  ASSERT_TRUE(none.feasible) << none.reason;
  EXPECT_EQ(none.index->scalars.at("kept_fraction"), 1.0);
  EXPECT_EQ(none.index->scalars.at("kept_stderr"), 0.0);
  const PlanResult r =
      plan({"stages.index={plugin: monte_carlo_contact, with: {samples: 4000, "
            "max_translation: 0.006}}"});
  ASSERT_TRUE(r.feasible) << r.reason;
  const double p = r.index->scalars.at("kept_fraction");
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1.0);
  EXPECT_NEAR(r.index->scalars.at("kept_stderr"), std::sqrt(p * (1 - p) / 4000), 1e-15);
  EXPECT_EQ(r.index->scalars.at("phi_rad"), 0.25);  // grasp.phi when phi < 0
  EXPECT_EQ(r.index->per_contact.at("kept_fraction_finger").size(), 3u);
  for (double f : r.index->per_contact.at("kept_fraction_finger")) EXPECT_GE(f, p);
}

// ferrari_canny on the printed contacts: the reference value of tests/reference/
// epsilon_reference.py (paper_mu05_e2) is for rho = 0.03 m.
TEST(FerrariCannyPlugin, PaperContactsMatchTheReference) {
  const PlanResult r = plan({"stages.index={plugin: ferrari_canny, with: {torque_scale: 0.03}}"});
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_NEAR(r.index->scalars.at("epsilon_l1"), 0.236255963898, 1e-9);
  EXPECT_EQ(r.index->scalars.at("force_closure"), 1.0);
  // Default rho: the largest vertex distance of the pentagon from O_obj, vertex E (28.3, 19.3) mm.
  const PlanResult d = plan({"stages.index={plugin: ferrari_canny}"});
  EXPECT_NEAR(d.index->scalars.at("torque_scale_m"), std::hypot(0.0283, 0.0193), 1e-15);
}

}  // namespace
}  // namespace graspkit
