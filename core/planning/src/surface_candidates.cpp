// Step 1 of the surface selection (surface_selection.hpp): the candidate contacts.
#include "graspkit/planning/surface_selection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "graspkit/geometry/mesh.hpp"
#include "graspkit/geometry/surface_sampling.hpp"

namespace graspkit {
namespace {

// Draws per sample asked for before sampling gives up: a surface where fewer than 1 in 50 points
// has a flat patch has too few to choose from anyway, and the reason then says how many it found.
constexpr std::size_t kDrawsPerSample = 50;

geometry::TriangleMesh solid_surface(const GraspProblem& problem) {
  if (!problem.mesh.triangles.empty()) {
    geometry::TriangleMesh mesh;
    mesh.vertices_m = problem.mesh.vertices_O_m;
    mesh.triangles = problem.mesh.triangles;
    return mesh;
  }
  return geometry::prism_mesh(problem.prism.polygon_O_m, problem.prism.height_m);
}

}  // namespace

double contact_disc_radius_at_f_max(const GraspProblem& problem) {
  const double r = problem.fingertip.radius_m;
  const double dr = std::min(r, std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2));
  return std::sqrt(dr * (2.0 * r - dr));
}

SurfaceSamples sample_surface_candidates(const GraspProblem& problem,
                                         const SurfaceSelectionSettings& settings) {
  SurfaceSamples out;
  const geometry::SurfaceSampler surface(solid_surface(problem));
  if (surface.empty()) {
    out.error = "the object has no surface to sample (no mesh and no prism)";
    return out;
  }
  const double margin =
      settings.edge_margin_m < 0.0 ? contact_disc_radius_at_f_max(problem) : settings.edge_margin_m;
  const double spacing2 = settings.min_spacing_m * settings.min_spacing_m;
  std::mt19937_64 rng(settings.seed);
  std::vector<std::int32_t> scratch;
  const std::size_t draws = kDrawsPerSample * settings.samples;
  for (std::size_t d = 0; d < draws && out.candidates.size() < settings.samples; ++d) {
    const geometry::SurfacePoint s = surface.sample(rng);
    if (spacing2 > 0.0 &&
        std::any_of(out.candidates.begin(), out.candidates.end(), [&](const SurfaceCandidate& c) {
          return (c.p_OC - s.p_O).squaredNorm() < spacing2;
        })) {
      ++out.dropped["sample: within min_spacing of another"];
      continue;
    }
    SurfaceCandidate c{s.p_O, s.n_in_O, s.triangle};
    if (margin > 0.0) {
      // The contact normal is the patch's mean normal (the disc presses on the patch, not on
      // one facet). The spread test is on the mean resultant length rather than the largest
      // facet deviation: a scan's facets are noisy one by one (on mug.obj 6630 of 6944 drawn
      // 8.4 mm patches had a facet more than 34 deg off their mean) while their mean is smooth;
      // an edge still fails it as soon as a few percent of the disc lie on the other face.
      const geometry::SurfacePatch patch = surface.patch_about_mean(s.p_O, margin, scratch);
      if (patch.n_in_mean_O.isZero()) {
        ++out.dropped["sample: no patch"];
        continue;
      }
      if (patch.mean_resultant < std::cos(settings.max_normal_spread_rad)) {
        ++out.dropped["sample: edge or tight curve within edge_margin"];
        continue;
      }
      c.n_hat = patch.n_in_mean_O;
    }
    const double r = problem.fingertip.radius_m;
    if (settings.support_plane && (c.p_OC - r * c.n_hat).z() < r) {
      ++out.dropped["sample: fingertip would reach below the support plane"];
      continue;
    }
    out.candidates.push_back(c);
  }
  return out;
}

}  // namespace graspkit
