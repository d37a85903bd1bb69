#pragma once
// The paper's force planner (Sec. 4.2 and 5.2): equilibrium by the pseudo-inverse basis of Eq. 5,
// the solution cone of Eqs. 7-8 (optionally with Eq. 14), and the sum of its unit extreme rays.
//
// Contract:
// - exactly three contacts (PlanarContacts), object frame, SI units;
// - the solution region lives in Sigma_a, the coordinates a_e of exactly the basis E of Eq. 5;
//   s = sum of the unit extreme rays of that cone, a_e = s / |s|, f_all = f_norm E a_e with
//   f_norm chosen so that max_i n_i = f_max (paper Eq. 6);
// - Eq. 7 is strict (n_i > 0: a region whose every point has some n_i = 0 is infeasible), Eq. 8 and
//   Eq. 14 are closed (t_i = +-mu n_i and n_i = n_alpha are allowed);
// - Eq. 14 (maximize_psi): alpha = the finger with the largest p_i.n_hat_i (the lowest index on a
//   tie), dr_max = sqrt(f_max / k_e), c_i = (phi - sin phi) / (dr_max sin phi)
//   (p_alpha.n_alpha - p_i.n_i) >= 0 and, for i != alpha, n_i >= max(0, 1 - c_i)^2 n_alpha and
//   n_i <= n_alpha. The fingertip radius r cancels out of Eq. 13, so it is not an input here;
// - when E has rank < 3 (tangent lines concurrent or parallel) the region contains a line and the
//   ray sum is undefined: reported as infeasible, naming that cause;
// - the success path is allocation-free and throws nothing; reason strings are built only when the
//   plan fails or falls back.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "graspkit/mechanics/cone.hpp"
#include "graspkit/mechanics/equilibrium.hpp"
#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::mechanics {

enum class Eq14Fallback : std::uint8_t {
  kNone,     // Eq. 14 infeasible -> the plan is infeasible
  kBalance,  // Eq. 14 infeasible but Eqs. 7-8 feasible -> use the Eqs. 7-8 plan and say so
};

struct PinvPolygonParams {
  double friction_coefficient = 0.5;   // mu_0, >= 0
  double max_normal_force_N = 5.0;     // f_max, > 0
  double stiffness_N_per_m2 = 4.20e5;  // k_e, > 0 (only for Eq. 14: dr_max)
  double phi_rad = 0.25;               // rotation range of Eq. 11, in (0, pi) (only Eq. 14)
  bool maximize_psi = false;           // add Eq. 14
  Eq14Fallback fallback = Eq14Fallback::kNone;
};

inline constexpr std::string_view kMethodMaxPsi = "max_psi";
inline constexpr std::string_view kMethodEquilibrium = "equilibrium";
inline constexpr std::string_view kMethodFallback = "equilibrium (fallback: Eq. 14 infeasible)";

struct PinvPolygonPlan {
  bool feasible = false;
  std::string reason;            // why infeasible, or why the fallback was taken; else empty
  std::string_view method_used;  // one of kMethod*, empty when infeasible
  bool used_eq14 = false;
  int alpha = -1;               // 0-based finger alpha of Eq. 14 (set whenever maximize_psi)
  std::array<double, 3> c{};    // c_i of Eq. 14 (0 for alpha)
  std::array<double, 3> n_N{};  // normal forces
  std::array<double, 3> t_N{};  // friction forces along t_hat_i
  ForceVector f_all = ForceVector::Zero();
  Eigen::Vector3d a_e = Eigen::Vector3d::Zero();      // unit direction s / |s| in Sigma_a
  Eigen::Vector3d ray_sum = Eigen::Vector3d::Zero();  // s
  double f_norm = 0.0;                                // N, f_all = f_norm E a_e
  PaperBasis E = PaperBasis::Zero();
  ConeGenerators rays{};              // generators of the cone that was used (or that failed)
  int row_count = 0;                  // 9 or 13
  double equilibrium_residual = 0.0;  // |A f| / (|A|_F |f|)
};

[[nodiscard]] PinvPolygonPlan plan_pinv_polygon(const PlanarContacts& contacts,
                                                const PinvPolygonParams& params);

// The labelled H-rows, in a_e, of the Eqs. 7-8 (9 rows: n_i >= 0, then t_i <= mu n_i and
// -mu n_i <= t_i per finger) and, when alpha >= 0, the 4 Eq. 14 rows built from c. A combined row
// that is only cancellation noise (norm below 1e-13 of its terms' norms) is stored as exactly 0.
// Exposed so that tests and diagnostics can see exactly the cone the planner enumerates.
void build_solution_cone(const PaperBasis& E, double mu, int alpha, const std::array<double, 3>& c,
                         HomogeneousCone3& cone) noexcept;

}  // namespace graspkit::mechanics
