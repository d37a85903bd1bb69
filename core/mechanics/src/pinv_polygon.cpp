#include "graspkit/mechanics/pinv_polygon.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "graspkit/mechanics/cone_diagnosis.hpp"

namespace graspkit::mechanics {
namespace {

constexpr std::string_view kEq7[3] = {"Eq. 7 (n_1 >= 0)", "Eq. 7 (n_2 >= 0)", "Eq. 7 (n_3 >= 0)"};
constexpr std::string_view kEq8Upper[3] = {"Eq. 8 (t_1 <= mu n_1)", "Eq. 8 (t_2 <= mu n_2)",
                                           "Eq. 8 (t_3 <= mu n_3)"};
constexpr std::string_view kEq8Lower[3] = {"Eq. 8 (-mu n_1 <= t_1)", "Eq. 8 (-mu n_2 <= t_2)",
                                           "Eq. 8 (-mu n_3 <= t_3)"};
constexpr std::string_view kEq14Lower[3] = {"Eq. 14 (n_1 >= max(0, 1 - c_1)^2 n_alpha)",
                                            "Eq. 14 (n_2 >= max(0, 1 - c_2)^2 n_alpha)",
                                            "Eq. 14 (n_3 >= max(0, 1 - c_3)^2 n_alpha)"};
constexpr std::string_view kEq14Upper[3] = {"Eq. 14 (n_1 <= n_alpha)", "Eq. 14 (n_2 <= n_alpha)",
                                            "Eq. 14 (n_3 <= n_alpha)"};
constexpr std::uint32_t kStrictRows = 0b111;  // rows 0-2 are Eq. 7, which the paper makes strict

struct Attempt {
  HomogeneousCone3 cone;
  ConeGenerators gens;
  bool feasible = false;
};

Attempt attempt(const PaperBasis& E, double mu, int alpha, const std::array<double, 3>& c) {
  Attempt a;
  build_solution_cone(E, mu, alpha, c, a.cone);
  a.gens = extreme_rays_exact(a.cone);
  a.feasible = a.gens.shape == ConeShape::kPointed;
  for (int i = 0; i < kContactCount && a.feasible; ++i) {
    a.feasible = positive_somewhere(a.gens, a.cone.row(i));
  }
  return a;
}

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buf[320];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// Failure path only: names a smallest incompatible subset of the labelled rows.
std::string explain(const Attempt& a, const std::string& context) {
  if (a.gens.shape == ConeShape::kInvalid) {
    return context + ": the ray enumeration failed numerically (more rays than the cone can have)";
  }
  const std::uint32_t all = (1u << a.cone.size()) - 1u;
  const std::uint32_t subset = smallest_infeasible_subset(a.cone.rows(), all, kStrictRows);
  std::string out = context;
  if (a.gens.shape == ConeShape::kContainsLine) {
    // Sigma_a then misses one direction of the equilibrium forces, so an incompatibility found in
    // it is the paper's method's verdict, not necessarily the physics'.
    const Eigen::Vector3d& l = a.gens.lines[0];
    out += format(
        ": the basis E = [a_e1 a_e2 a_e3] of Eq. 5 is rank-deficient (E a_e = 0 for a_e = "
        "(%.6g, %.6g, %.6g)): the three tangent lines are concurrent or parallel, so the region "
        "in Sigma_a contains a line and the paper's ray sum is undefined",
        l.x(), l.y(), l.z());
    if (subset != 0) out += "; within Sigma_a, moreover, ";
  } else if (subset != 0) {
    out += ": ";
  } else {
    out += ": the solution region is empty or has some n_i = 0 everywhere (within tolerance)";
  }
  if (subset != 0) {
    out += "no force distribution with n_i > 0 satisfies ";
    bool first = true;
    for (int k = 0; k < a.cone.size(); ++k) {
      if (!(subset & (1u << k))) continue;
      if (!first) out += ", ";
      out += a.cone.label(k);
      first = false;
    }
    out += " together";
  }
  return out;
}

std::string eq14_context(int alpha, const std::array<double, 3>& c) {
  std::string s = format("(alpha = finger %d", alpha + 1);
  for (int i = 0; i < kContactCount; ++i) {
    if (i != alpha) s += format(", c_%d = %.6g", i + 1, c[i]);
  }
  return s + ")";
}

// Why Eq. 14 fails when Eqs. 7-8 do not, cheaply (the fallback path is common: 70 % of random
// grasps): over the Eqs. 7-8 cone each ratio n_i / n_alpha is a ratio of linear functions, so its
// range is spanned by the extreme rays. Eq. 14 asks for [max(0, 1 - c_i)^2, 1]. The exact
// smallest incompatible subset (explain()) costs ~20 us and is kept for plans that end
// infeasible.
std::string explain_eq14_ranges(const Attempt& eq, const PaperBasis& E, int alpha,
                                const std::array<double, 3>& c) {
  std::string out = ": Eq. 14 needs";
  std::string allowed = "; Eqs. 7-8 allow";
  bool separately_ok = true;
  const char* separator = " ";
  for (int i = 0; i < kContactCount; ++i) {
    if (i == alpha) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& r : eq.gens.ray_span()) {
      const double n_alpha = E.row(normal_slot(alpha)).dot(r);
      const double ratio = n_alpha > 0.0 ? E.row(normal_slot(i)).dot(r) / n_alpha : INFINITY;
      lo = std::min(lo, ratio);
      hi = std::max(hi, ratio);
    }
    const double lower = c[i] >= 1.0 ? 0.0 : (1.0 - c[i]) * (1.0 - c[i]);
    out += format("%sn_%d/n_%d in [%.4g, 1]", separator, i + 1, alpha + 1, lower);
    allowed += format("%sn_%d/n_%d in [%.4g, %.4g]", separator, i + 1, alpha + 1, lo, hi);
    separator = ", ";
    if (hi < lower || lo > 1.0) separately_ok = false;
  }
  return out + allowed + (separately_ok ? " (each range overlaps, but not both at once)" : "");
}

void finish(const Attempt& a, const EquilibriumMatrix& A, const PaperBasis& E, double f_max,
            PinvPolygonPlan& plan) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const auto& r : a.gens.ray_span()) s += r;
  plan.ray_sum = s;
  plan.a_e = s.normalized();
  const ForceVector unit = E * plan.a_e;
  double max_n = 0.0;
  for (int i = 0; i < kContactCount; ++i) max_n = std::max(max_n, unit(normal_slot(i)));
  plan.f_norm = f_max / max_n;
  plan.f_all = plan.f_norm * unit;
  for (int i = 0; i < kContactCount; ++i) {
    plan.n_N[i] = plan.f_all(normal_slot(i));
    plan.t_N[i] = plan.f_all(tangent_slot(i));
  }
  plan.rays = a.gens;
  plan.row_count = a.cone.size();
  plan.equilibrium_residual = equilibrium_residual(A, plan.f_all);
  plan.feasible = true;
}

bool check_params(const PinvPolygonParams& p, std::string& reason) {
  if (!std::isfinite(p.friction_coefficient) || p.friction_coefficient < 0.0) {
    reason =
        format("friction coefficient mu must be finite and >= 0, got %g", p.friction_coefficient);
    return false;
  }
  if (!std::isfinite(p.max_normal_force_N) || p.max_normal_force_N <= 0.0) {
    reason = format("f_max must be finite and > 0 N, got %g", p.max_normal_force_N);
    return false;
  }
  if (p.maximize_psi) {
    if (!std::isfinite(p.stiffness_N_per_m2) || p.stiffness_N_per_m2 <= 0.0) {
      reason = format("k_e must be finite and > 0 N/m^2, got %g", p.stiffness_N_per_m2);
      return false;
    }
    if (!(p.phi_rad > 0.0 && p.phi_rad < std::numbers::pi)) {
      reason = format("phi must be in (0, pi) rad for Eq. 14, got %g", p.phi_rad);
      return false;
    }
  }
  return true;
}

}  // namespace

namespace {

// a u + b v, or exactly 0 when it is only cancellation noise (below 1e-13 of the terms' size):
// a row that is identically zero in exact arithmetic must not become a random plane.
Eigen::Vector3d combine(double a, const Eigen::Vector3d& u, double b,
                        const Eigen::Vector3d& v) noexcept {
  const Eigen::Vector3d w = a * u + b * v;
  const double scale = std::abs(a) * u.norm() + std::abs(b) * v.norm();
  return w.norm() <= 1e-13 * scale ? Eigen::Vector3d::Zero() : w;
}

}  // namespace

void build_solution_cone(const PaperBasis& E, double mu, int alpha, const std::array<double, 3>& c,
                         HomogeneousCone3& cone) noexcept {
  cone.clear();
  const auto n_row = [&](int i) -> Eigen::Vector3d { return E.row(normal_slot(i)).transpose(); };
  const auto t_row = [&](int i) -> Eigen::Vector3d { return E.row(tangent_slot(i)).transpose(); };
  for (int i = 0; i < kContactCount; ++i) cone.add_row(n_row(i), kEq7[i]);
  for (int i = 0; i < kContactCount; ++i) {
    cone.add_row(combine(mu, n_row(i), -1.0, t_row(i)), kEq8Upper[i]);
    cone.add_row(combine(mu, n_row(i), 1.0, t_row(i)), kEq8Lower[i]);
  }
  if (alpha < 0) return;
  for (int i = 0; i < kContactCount; ++i) {
    if (i == alpha) continue;
    // Where c_i >= 1, Phi(i) >= Phi(alpha) for any n_i >= 0: the lower bound is vacuous.
    const double lower = c[i] >= 1.0 ? 0.0 : (1.0 - c[i]) * (1.0 - c[i]);
    cone.add_row(combine(1.0, n_row(i), -lower, n_row(alpha)), kEq14Lower[i]);
    cone.add_row(combine(1.0, n_row(alpha), -1.0, n_row(i)), kEq14Upper[i]);
  }
}

PinvPolygonPlan plan_pinv_polygon(const PlanarContacts& contacts, const PinvPolygonParams& params) {
  PinvPolygonPlan plan;
  if (!check_planar_contacts(contacts, &plan.reason)) return plan;
  if (!check_params(params, plan.reason)) return plan;

  const EquilibriumMatrix A = equilibrium_matrix(contacts);
  PaperBasisResult basis = paper_basis(A);
  if (!basis.ok) {
    plan.reason = std::move(basis.reason);
    return plan;
  }
  plan.E = basis.E;
  const double mu = params.friction_coefficient;

  if (!params.maximize_psi) {
    const Attempt eq = attempt(plan.E, mu, -1, plan.c);
    if (eq.feasible) {
      finish(eq, A, plan.E, params.max_normal_force_N, plan);
      plan.method_used = kMethodEquilibrium;
    } else {
      plan.rays = eq.gens;
      plan.row_count = eq.cone.size();
      plan.reason = explain(eq, "Eqs. 7-8 infeasible");
    }
    return plan;
  }

  std::array<double, 3> pn{};
  for (int i = 0; i < kContactCount; ++i) pn[i] = contacts.p_OC[i].dot(contacts.n_hat[i]);
  int alpha = 0;
  for (int i = 1; i < kContactCount; ++i) {
    if (pn[i] > pn[alpha]) alpha = i;
  }
  const double dr_max = std::sqrt(params.max_normal_force_N / params.stiffness_N_per_m2);
  const double phi = params.phi_rad;
  const double gain = (phi - std::sin(phi)) / (dr_max * std::sin(phi));
  for (int i = 0; i < kContactCount; ++i) plan.c[i] = i == alpha ? 0.0 : gain * (pn[alpha] - pn[i]);
  plan.alpha = alpha;

  const Attempt psi = attempt(plan.E, mu, alpha, plan.c);
  if (psi.feasible) {
    finish(psi, A, plan.E, params.max_normal_force_N, plan);
    plan.method_used = kMethodMaxPsi;
    plan.used_eq14 = true;
    return plan;
  }
  const Attempt eq = attempt(plan.E, mu, -1, plan.c);
  if (!eq.feasible) {
    plan.rays = eq.gens;
    plan.row_count = eq.cone.size();
    plan.reason = explain(eq, "Eqs. 7-8 infeasible (so Eq. 14 is too)");
    return plan;
  }
  if (params.fallback == Eq14Fallback::kBalance) {
    std::string why = "Eq. 14 infeasible " + eq14_context(alpha, plan.c) +
                      explain_eq14_ranges(eq, plan.E, alpha, plan.c);
    finish(eq, A, plan.E, params.max_normal_force_N, plan);
    plan.method_used = kMethodFallback;
    plan.reason = std::move(why);
    return plan;
  }
  plan.rays = psi.gens;
  plan.row_count = psi.cone.size();
  plan.reason = explain(psi, "Eq. 14 infeasible " + eq14_context(alpha, plan.c));
  return plan;
}

}  // namespace graspkit::mechanics
