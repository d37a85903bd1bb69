// Contact selection on a 16k-triangle YCB scan (issue 19: selection + palm search + plan <= 2 s;
// this is the selection part), stage by stage: the sampler's BVH, one patch query, the sampled
// candidates, the cheap tuple tests over every triple, and the whole selection without and with
// the host's score (min_force + the 6-D epsilon, as configs/spatial_surface.yaml ranks). The
// baseline is the other programs' (the paper's equilibrium matrix), for ratios across them.
#include <benchmark/benchmark.h>

#include "../support/paper_example.hpp"

#include <filesystem>
#include <random>
#include <string>

#include "graspkit/config/config.hpp"
#include "graspkit/config/problem_config.hpp"
#include "graspkit/planning/spatial_plan.hpp"
#include "graspkit/planning/surface_selection.hpp"
#include "graspkit/geometry/surface_sampling.hpp"
#include "graspkit/mechanics/epsilon_spatial.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/mechanics/spatial_closure.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"

namespace {

namespace gk = graspkit;
namespace gm = graspkit::mechanics;

void BM_Baseline_EquilibriumMatrix(benchmark::State& state) {
  const gm::PlanarContacts c = gk::test::paper_contacts();
  for (auto _ : state) benchmark::DoNotOptimize(gm::equilibrium_matrix(c));
}
BENCHMARK(BM_Baseline_EquilibriumMatrix);

// The mustard bottle (16 384 triangles, 0.603 kg) as configs/spatial_surface.yaml loads it.
const gk::GraspProblem* bottle() {
  static const gk::GraspProblem* problem = [] {
    const std::filesystem::path file =
        std::filesystem::path(GRASPKIT_OBJECTS_DIR) / "mustard_bottle.stl";
    if (!std::filesystem::exists(file)) return static_cast<gk::GraspProblem*>(nullptr);
    const gk::Config config =
        gk::Config::load_file(std::string(GRASPKIT_SOURCE_DIR) + "/configs/spatial_surface.yaml",
                              {"object.mesh.file=" + file.string(), "object.mass=0.603"});
    return new gk::GraspProblem(gk::problem_from_config(config));
  }();
  return problem;
}

gk::geometry::TriangleMesh mesh_of(const gk::GraspProblem& p) {
  return {p.mesh.vertices_O_m, p.mesh.triangles};
}

#define NEED_BOTTLE()                                                             \
  const gk::GraspProblem* problem = bottle();                                     \
  if (!problem) {                                                                 \
    state.SkipWithError("mustard_bottle.stl not found in " GRASPKIT_OBJECTS_DIR); \
    return;                                                                       \
  }

void BM_SamplerBuild(benchmark::State& state) {
  NEED_BOTTLE();
  const gk::geometry::TriangleMesh mesh = mesh_of(*problem);
  for (auto _ : state) benchmark::DoNotOptimize(gk::geometry::SurfaceSampler(mesh));
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_SamplerBuild)->Unit(benchmark::kMillisecond);

// One patch query at the default edge_margin (8.42 mm) around a random surface point.
void BM_PatchQuery(benchmark::State& state) {
  NEED_BOTTLE();
  const gk::geometry::SurfaceSampler sampler(mesh_of(*problem));
  std::mt19937_64 rng(1);
  std::vector<gk::geometry::SurfacePoint> points;
  for (int k = 0; k < 256; ++k) points.push_back(sampler.sample(rng));
  std::vector<std::int32_t> scratch;
  std::size_t k = 0, touched = 0, queries = 0;
  for (auto _ : state) {
    const auto patch = sampler.patch_about_mean(points[k++ % points.size()].p_O, 8.42e-3, scratch);
    touched += static_cast<std::size_t>(patch.triangles);
    ++queries;
    benchmark::DoNotOptimize(patch);
  }
  state.counters["triangles_per_patch"] =
      static_cast<double>(touched) / static_cast<double>(queries);
}
BENCHMARK(BM_PatchQuery)->Unit(benchmark::kMicrosecond);

gk::SurfaceSelectionSettings defaults() { return {}; }

void BM_SampleCandidates(benchmark::State& state) {
  NEED_BOTTLE();
  std::size_t kept = 0;
  for (auto _ : state) {
    const gk::SurfaceSamples s = gk::sample_surface_candidates(*problem, defaults());
    kept = s.candidates.size();
    benchmark::DoNotOptimize(s);
  }
  state.counters["candidates"] = static_cast<double>(kept);
}
BENCHMARK(BM_SampleCandidates)->Unit(benchmark::kMillisecond);

// The point-contact prune over every triple of the default 150 candidates (551 300 triples).
void BM_TupleTests(benchmark::State& state) {
  NEED_BOTTLE();
  const gk::SurfaceSamples s = gk::sample_surface_candidates(*problem, defaults());
  const auto& c = s.candidates;
  const int m = static_cast<int>(c.size());
  std::size_t passed = 0, triples = 0;
  for (auto _ : state) {
    passed = triples = 0;
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        for (int d = b + 1; d < m; ++d) {
          const Eigen::Vector3d p[3] = {c[a].p_OC, c[b].p_OC, c[d].p_OC};
          const Eigen::Vector3d n[3] = {c[a].n_hat, c[b].n_hat, c[d].n_hat};
          passed += gm::point_contact_closure_prune(p, n, problem->friction).verdict ==
                    gm::TupleVerdict::kPasses;
          ++triples;
        }
  }
  state.counters["triples"] = static_cast<double>(triples);
  state.counters["passed"] = static_cast<double>(passed);
}
BENCHMARK(BM_TupleTests)->Unit(benchmark::kMillisecond);

// The host's score as configs/spatial_surface.yaml ranks: min_force, then the 6-D epsilon with
// the planned forces' torsion levers (what ferrari_canny computes).
gk::SelectionContext min_force_epsilon(const gk::GraspProblem& problem) {
  gk::SelectionContext context;
  double rho = 0.0;
  for (const auto& v : problem.mesh.vertices_O_m) rho = std::max(rho, v.norm());
  context.score_name = "epsilon_l1 (min_force + 6-D epsilon)";
  context.score = [problem, rho](const gk::ContactSet& set, std::string*) {
    const gk::ForcePlan plan =
        gk::distribute_spatial(problem, set, 0.01, gm::SpatialObjective::kMinForce, false, "mf");
    if (plan.status != gk::StageStatus::kOk) return std::nan("");
    std::vector<Eigen::Vector3d> p, n;
    std::vector<double> levers;
    for (std::size_t i = 0; i < set.contacts.size(); ++i) {
      p.push_back(set.contacts[i].p_OC);
      n.push_back(set.contacts[i].n_hat_O);
      levers.push_back(
          gm::torsion_lever_m(problem.fingertip.radius_m,
                              std::sqrt(plan.normal_n[i] / problem.fingertip.stiffness_n_per_m2)));
    }
    gm::SpatialEpsilonParams eps;
    eps.friction_coefficient = problem.friction;
    eps.torque_scale_m = rho;
    return gm::epsilon_l1_spatial(p, n, levers, eps).epsilon;
  };
  return context;
}

// Arg 0: no host score (the selector's own epsilon); 1: min_force + epsilon.
void BM_SelectOnSurface(benchmark::State& state) {
  NEED_BOTTLE();
  const gk::SelectionContext context =
      state.range(0) ? min_force_epsilon(*problem) : gk::SelectionContext{};
  std::size_t kept = 0;
  for (auto _ : state) {
    const gk::ContactSelection sel = gk::select_on_surface(*problem, context, defaults());
    kept = sel.candidates.size();
    benchmark::DoNotOptimize(sel);
  }
  state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_SelectOnSurface)->ArgName("host_score")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
