// The host's check of a ForcePlan against the ForceDistributor contract (result_checks.hpp).
// The mechanics are graspkit's own (mechanics/spatial_contacts.hpp): the same grasp map, cone
// and residual the spatial planners use; a planar plan is read as a spatial one with t2 = 0, no
// torsion and no gravity (the paper plans internal forces only), which is the same equilibrium.
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "graspkit/mechanics/spatial_contacts.hpp"
#include "graspkit/pipeline/result_checks.hpp"

namespace graspkit {
namespace {

std::string force_plan_sizes(const GraspProblem& problem, std::size_t count,
                             const ForcePlan& plan) {
  const auto wrong = [&](const char* field, std::size_t size) {
    return fmt::format("{} has {} entries for {} contacts", field, size, count);
  };
  if (plan.normal_n.size() != count) return wrong("normal_n", plan.normal_n.size());
  if (plan.tangential_n.size() != count) return wrong("tangential_n", plan.tangential_n.size());
  if (plan.force_O_n.size() != count) return wrong("force_O_n", plan.force_O_n.size());
  // Spatial plans fill the 2.0 fields; planar ones may leave them empty.
  const bool spatial = problem.model == GraspModel::kSpatial;
  const auto sized = [&](std::size_t size) { return size == count || (!spatial && size == 0); };
  if (!sized(plan.tangential_2d_n.size()))
    return wrong("tangential_2d_n", plan.tangential_2d_n.size());
  if (!sized(plan.tangent_frame_O.size()))
    return wrong("tangent_frame_O", plan.tangent_frame_O.size());
  const bool no_torsion = !spatial || problem.torsion == TorsionModel::kNone;
  if (plan.torsion_nm.size() != count && !(no_torsion && plan.torsion_nm.empty()))
    return wrong("torsion_nm", plan.torsion_nm.size());
  return "";
}

std::string force_plan_finite(const ForcePlan& plan) {
  for (std::size_t i = 0; i < plan.normal_n.size(); ++i) {
    if (!std::isfinite(plan.normal_n[i]))
      return fmt::format("contact {} normal force {} N is not finite", i + 1, plan.normal_n[i]);
    if (!std::isfinite(plan.tangential_n[i])) {
      return fmt::format("contact {} tangential force {} N is not finite", i + 1,
                         plan.tangential_n[i]);
    }
    if (!plan.force_O_n[i].allFinite())
      return fmt::format("contact {} force_O_n is not finite", i + 1);
  }
  for (std::size_t i = 0; i < plan.tangential_2d_n.size(); ++i) {
    if (!plan.tangential_2d_n[i].allFinite())
      return fmt::format("contact {} tangential_2d_n is not finite", i + 1);
  }
  for (std::size_t i = 0; i < plan.tangent_frame_O.size(); ++i) {
    if (!plan.tangent_frame_O[i][0].allFinite() || !plan.tangent_frame_O[i][1].allFinite())
      return fmt::format("contact {} tangent_frame_O is not finite", i + 1);
  }
  for (std::size_t i = 0; i < plan.torsion_nm.size(); ++i) {
    if (!std::isfinite(plan.torsion_nm[i]))
      return fmt::format("contact {} torsion {} N m is not finite", i + 1, plan.torsion_nm[i]);
  }
  return "";
}

// The planar tangent of the ForcePlan contract: t_hat = z x n_hat.
Eigen::Vector3d force_check_planar_tangent(const Eigen::Vector3d& n_hat) {
  return Eigen::Vector3d::UnitZ().cross(n_hat).normalized();
}

}  // namespace

std::string check_force_plan(const GraspProblem& problem, const ContactSet& contacts,
                             const ForcePlan& plan) {
  const std::size_t count = contacts.contacts.size();
  if (std::string bad = force_plan_sizes(problem, count, plan); !bad.empty()) return bad;
  if (std::string bad = force_plan_finite(plan); !bad.empty()) return bad;
  const bool spatial = problem.model == GraspModel::kSpatial;
  const bool torsion = spatial && problem.torsion == TorsionModel::kSoft;
  std::vector<Eigen::Vector3d> points, normals;
  for (const Contact& c : contacts.contacts) {
    points.push_back(c.p_OC);
    normals.push_back(c.n_hat_O.normalized());  // unit within kUnitNormalTolerance already
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double n = plan.normal_n[i];
    if (n < -kForceTolerance_n)
      return fmt::format("contact {} normal force {:.6g} N is negative", i + 1, n);
    if (n > problem.f_max_n + kForceTolerance_n) {
      return fmt::format("contact {} normal force {:.6g} N is above f_max = {:.6g} N", i + 1, n,
                         problem.f_max_n);
    }
    if (!spatial && std::abs(plan.tangential_n[i]) > problem.friction * n + kForceTolerance_n) {
      return fmt::format(
          "contact {} is outside its friction cone: |t| = {:.6g} N > mu n = {:.6g} x {:.6g} N",
          i + 1, std::abs(plan.tangential_n[i]), problem.friction, n);
    }
    if (!spatial && !plan.torsion_nm.empty() && std::abs(plan.torsion_nm[i]) > kForceTolerance_n) {
      return fmt::format("contact {} torsion {:.6g} N m in a planar plan (no torsion)", i + 1,
                         plan.torsion_nm[i]);
    }
    Eigen::Vector3d expected = n * normals[i];
    if (spatial) {
      const mechanics::TangentFrame frame = mechanics::tangent_frame(normals[i]);
      const std::array<Eigen::Vector3d, 2>& given = plan.tangent_frame_O[i];
      if (!((given[0] - frame.t1_hat).norm() <= kFrameTolerance &&
            (given[1] - frame.t2_hat).norm() <= kFrameTolerance)) {
        return fmt::format(
            "contact {} tangent frame t1 ({:.4f}, {:.4f}, {:.4f}), t2 ({:.4f}, {:.4f}, {:.4f}) is "
            "not the contract's (t1 ({:.4f}, {:.4f}, {:.4f}), t2 ({:.4f}, {:.4f}, {:.4f}); "
            "mechanics::tangent_frame)",
            i + 1, given[0].x(), given[0].y(), given[0].z(), given[1].x(), given[1].y(),
            given[1].z(), frame.t1_hat.x(), frame.t1_hat.y(), frame.t1_hat.z(), frame.t2_hat.x(),
            frame.t2_hat.y(), frame.t2_hat.z());
      }
      const Eigen::Vector2d& t = plan.tangential_2d_n[i];
      if (!(std::abs(plan.tangential_n[i] - t.x()) <= kForceTolerance_n)) {
        return fmt::format(
            "contact {} tangential_n {:.6g} N is not t1 = {:.6g} N of "
            "tangential_2d_n",
            i + 1, plan.tangential_n[i], t.x());
      }
      if (!torsion && !plan.torsion_nm.empty() &&
          std::abs(plan.torsion_nm[i]) > kForceTolerance_n) {
        return fmt::format("contact {} torsion {:.6g} N m with grasp.torsion none", i + 1,
                           plan.torsion_nm[i]);
      }
      expected += t.x() * frame.t1_hat + t.y() * frame.t2_hat;
    } else {
      expected += plan.tangential_n[i] * force_check_planar_tangent(normals[i]);
    }
    const Eigen::Vector3d& f = plan.force_O_n[i];
    if (!((f - expected).norm() <= kForceTolerance_n)) {
      return fmt::format(
          "contact {} force_O_n ({:.6g}, {:.6g}, {:.6g}) N is not n n_hat + t t_hat = ({:.6g}, "
          "{:.6g}, {:.6g}) N (off by {:.3g} N)",
          i + 1, f.x(), f.y(), f.z(), expected.x(), expected.y(), expected.z(),
          (f - expected).norm());
    }
  }
  const double mass_kg = spatial ? problem.object_mass_kg : 0.0;
  const mechanics::SpatialGraspResult made = mechanics::make_spatial_grasp(
      points, normals, torsion, mass_kg, problem.p_OBcm_m, problem.gravity_O_m_s2);
  if (!made.ok) return "cannot check equilibrium: " + made.reason;
  const mechanics::SpatialGrasp& g = made.grasp;
  mechanics::SpatialForces x = mechanics::SpatialForces::Zero(g.var_count());
  for (int i = 0; i < g.contact_count; ++i) {
    const int v = g.normal_var(i);
    const auto k = static_cast<std::size_t>(i);
    x(v) = plan.normal_n[k];
    x(v + 1) = spatial ? plan.tangential_2d_n[k].x() : plan.tangential_n[k];
    x(v + 2) = spatial ? plan.tangential_2d_n[k].y() : 0.0;
    if (torsion) x(v + 3) = plan.torsion_nm[k];
  }
  if (spatial) {
    for (int i = 0; i < g.contact_count; ++i) {
      const double outside = mechanics::cone_violation_n(g, x, i, problem.friction,
                                                         problem.fingertip.stiffness_n_per_m2,
                                                         problem.fingertip.radius_m);
      if (outside > kForceTolerance_n) {
        return fmt::format(
            "contact {} is {:.6g} N outside its friction cone{} (mu = {:.6g}, n = "
            "{:.6g} N)",
            i + 1, outside, torsion ? " (soft-finger, with torsion)" : "", problem.friction,
            x(g.normal_var(i)));
      }
    }
  }
  const double residual = mechanics::spatial_equilibrium_residual(g, x);
  if (!(residual <= kEquilibriumTolerance)) {
    const mechanics::Wrench net = g.G * x + g.w_ext;
    return fmt::format(
        "the forces are not in equilibrium{}: net force ({:.3g}, {:.3g}, {:.3g}) N, moment "
        "({:.3g}, {:.3g}, {:.3g}) N m about O_obj (relative residual {:.3g} > {:g})",
        mass_kg > 0.0 ? " with gravity" : "", net(0), net(1), net(2), net(3), net(4), net(5),
        residual, kEquilibriumTolerance);
  }
  return "";
}

}  // namespace graspkit
