// The spatial indices (issue 18): the 6-D L1 epsilon (goal <= 200 us with 8 edges) and the
// spatial monte_carlo_contact against the 16k-triangle YCB scans (goal >= 2 million samples/s),
// with the planar epsilon and FCL's sphere-mesh distance as in-process comparisons.
#include <benchmark/benchmark.h>

#include "../support/paper_example.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <string>

#include "graspkit/geometry/collision.hpp"
#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/spatial_pose_error.hpp"
#include "graspkit/geometry/sphere_reach.hpp"
#include "graspkit/mechanics/epsilon_quality.hpp"
#include "graspkit/mechanics/epsilon_spatial.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"

namespace gm = graspkit::mechanics;
namespace gg = graspkit::geometry;
using V3 = Eigen::Vector3d;

namespace {

// The same baseline as the other benchmark programs, so ratios compare across them.
void BM_Baseline_EquilibriumMatrix(benchmark::State& state) {
  const gm::PlanarContacts c = graspkit::test::paper_contacts();
  for (auto _ : state) benchmark::DoNotOptimize(gm::equilibrium_matrix(c));
}
BENCHMARK(BM_Baseline_EquilibriumMatrix);

// Three contacts around a 30 mm cylinder at three heights (the reference script's "tri" grasp).
struct Grasp {
  std::vector<V3> p, n;
};
Grasp triangle_grasp() {
  Grasp g;
  const double z[3] = {0.01, 0.03, 0.02};
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 3.0;
    g.p.emplace_back(0.03 * std::cos(a), 0.03 * std::sin(a), z[k]);
    g.n.emplace_back(-std::cos(a), -std::sin(a), 0.0);
  }
  return g;
}

// 6-D epsilon per grasp: 8 edges, without (arg 0) and with (arg 1) the soft-finger torsion points.
void BM_EpsilonSpatial(benchmark::State& state) {
  const Grasp g = triangle_grasp();
  const std::vector<double> levers =
      state.range(0) ? std::vector<double>{0.004, 0.005, 0.006} : std::vector<double>{};
  gm::SpatialEpsilonParams params{0.5, 8, 0.04, gm::ForceNormalization::kUnitForce};
  for (auto _ : state) benchmark::DoNotOptimize(gm::epsilon_l1_spatial(g.p, g.n, levers, params));
}
BENCHMARK(BM_EpsilonSpatial)->ArgName("torsion")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The planar epsilon (cddlib, 3-D wrench space) on the paper's contacts, 8 edges.
void BM_EpsilonPlanar(benchmark::State& state) {
  const gm::PlanarContacts c = graspkit::test::paper_contacts();
  gm::EpsilonParams params{0.5, 8, 0.03};
  for (auto _ : state) benchmark::DoNotOptimize(gm::epsilon_l1(c.p_OC, c.n_hat, params));
}
BENCHMARK(BM_EpsilonPlanar)->Unit(benchmark::kMicrosecond);

// A YCB scan centred on its bounding box (O_obj at the centre), and three fingertips pressed
// 2 mm deep at the vertices nearest the centre in three 120 deg sectors about z, normals from the
// adjacent faces (area-weighted).
struct YcbGrasp {
  gg::TriangleMesh mesh;
  std::vector<V3> p_OR;
};

const YcbGrasp* ycb_grasp(const std::string& file) {
  static std::map<std::string, std::unique_ptr<YcbGrasp>> cache;
  if (auto it = cache.find(file); it != cache.end()) return it->second.get();
  const std::filesystem::path path = std::filesystem::path(GRASPKIT_OBJECTS_DIR) / file;
  auto& slot = cache[file];
  if (!std::filesystem::exists(path)) return nullptr;
  const gg::MeshLoadResult loaded = gg::load_mesh(path);
  if (!loaded.ok) return nullptr;
  slot = std::make_unique<YcbGrasp>();
  slot->mesh = gg::clean_mesh(loaded.mesh);
  const gg::MeshReport report = gg::check_mesh(slot->mesh);
  const V3 centre = (report.bbox_min_m + report.bbox_max_m) / 2;
  for (V3& v : slot->mesh.vertices_m) v -= centre;
  std::vector<V3> normal(slot->mesh.vertices_m.size(), V3::Zero());
  for (const auto& t : slot->mesh.triangles) {
    const V3 a = slot->mesh.vertices_m[t[0]], b = slot->mesh.vertices_m[t[1]],
             c = slot->mesh.vertices_m[t[2]];
    const V3 area_normal = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) normal[t[k]] += area_normal;
  }
  // In each 120 deg sector about z, the vertex nearest the centre: a grasp around the waist.
  for (int k = 0; k < 3; ++k) {
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < slot->mesh.vertices_m.size(); ++i) {
      const V3& v = slot->mesh.vertices_m[i];
      const double a = std::atan2(v.y(), v.x()) + std::numbers::pi;  // [0, 2 pi]
      if (static_cast<int>(a / (2.0 * std::numbers::pi / 3.0)) % 3 != k) continue;
      if (v.norm() < best_distance) {
        best_distance = v.norm();
        best = i;
      }
    }
    const V3 n_hat = -normal[best].normalized();  // into the object
    slot->p_OR.push_back(slot->mesh.vertices_m[best] - (0.012 - 0.002) * n_hat);
  }
  return slot.get();
}

const char* const kYcbFiles[] = {"banana.ply", "mug.obj", "power_drill.stl", "cracker_box.obj",
                                 "mustard_bottle.stl"};

// Samples per second (items_per_second): 20000 samples per iteration (the plugin's default),
// 2 mm and grasp.phi's default 0.25 rad, uniform. The hierarchy is built once, outside the loop.
void BM_SpatialMonteCarlo_Ycb(benchmark::State& state, const std::string& file) {
  const YcbGrasp* g = ycb_grasp(file);
  if (g == nullptr) {
    state.SkipWithError(("cannot load " + file).c_str());
    return;
  }
  const gg::SphereReach solid(g->mesh);
  gg::SpatialMonteCarloParams p;
  p.samples = 20000;
  p.max_translation_m = 0.002;
  p.phi_rad = 0.25;
  double kept = 0.0;
  for (auto _ : state) {
    const auto r = gg::spatial_monte_carlo_contact(solid, g->p_OR, 0.012, p);
    kept = r.fraction();
    ++p.seed;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.samples));
  state.counters["kept_fraction"] = kept;
  state.counters["triangles"] = static_cast<double>(solid.triangle_count());
}

// One reach query against the banana, the fingertip centre of a pose-error sample: SphereReach
// (own hierarchy, early exit) against FCL's sphere distance (BVHModel<OBBRSSd>, nearest triangle
// and pseudo-normal sign), same points.
std::vector<V3> banana_query_points(const YcbGrasp& g) {
  std::vector<V3> points;
  for (int k = 0; k < 1024; ++k) {
    const double a = 0.25 * std::sin(0.7 * k), b = 0.25 * std::cos(1.3 * k);
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(a, V3::UnitZ()) * Eigen::AngleAxisd(b, V3::UnitX())).toRotationMatrix();
    points.push_back(R * g.p_OR[k % g.p_OR.size()]);
  }
  return points;
}

void BM_ReachQuery_SphereReach(benchmark::State& state) {
  const YcbGrasp* g = ycb_grasp("banana.ply");
  if (g == nullptr) {
    state.SkipWithError("cannot load banana.ply");
    return;
  }
  const gg::SphereReach solid(g->mesh);
  const std::vector<V3> points = banana_query_points(*g);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solid.reaches(points[i], 0.012));
    i = (i + 1) % points.size();
  }
}

void BM_ReachQuery_Fcl(benchmark::State& state) {
  const YcbGrasp* g = ycb_grasp("banana.ply");
  if (g == nullptr) {
    state.SkipWithError("cannot load banana.ply");
    return;
  }
  const gg::CollisionObject solid(g->mesh);
  const std::vector<V3> points = banana_query_points(*g);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solid.distance_sphere(points[i], 0.012).penetrating);
    i = (i + 1) % points.size();
  }
}

}  // namespace

// The mesh benchmarks exist only for the scans that are there: each missing one is named.
int main(int argc, char** argv) {
  const std::filesystem::path dir = GRASPKIT_OBJECTS_DIR;
  for (const char* file : kYcbFiles) {
    const std::string name = std::string("BM_SpatialMonteCarlo_Ycb/") + file;
    if (!std::filesystem::exists(dir / file)) {
      std::fprintf(stderr, "skipping %s: %s not found\n", name.c_str(), (dir / file).c_str());
      continue;
    }
    benchmark::RegisterBenchmark(name.c_str(), BM_SpatialMonteCarlo_Ycb, std::string(file))
        ->Unit(benchmark::kMillisecond);
  }
  if (std::filesystem::exists(dir / "banana.ply")) {
    benchmark::RegisterBenchmark("BM_ReachQuery_SphereReach", BM_ReachQuery_SphereReach);
    benchmark::RegisterBenchmark("BM_ReachQuery_Fcl", BM_ReachQuery_Fcl);
  } else {
    std::fprintf(stderr, "skipping BM_ReachQuery_*: %s not found\n", (dir / "banana.ply").c_str());
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
