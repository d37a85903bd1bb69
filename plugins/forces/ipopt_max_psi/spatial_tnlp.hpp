#pragma once
// One convex solve of the spatial force problem (graspkit/mechanics/spatial_forces.hpp) as an
// Ipopt::TNLP: the inner solver ipopt_max_psi uses on spatial problems, driven by the same
// torsion-lever loop as spatial_max_psi (solve_spatial_forces), so both answer the same problem.
//
// Variables: the contact forces (n_i, t1_i, t2_i[, m_i / e_i] per contact: the torsion carried
// as the force m_i / e_i, in N like the others; as m_i in N m, ~1e-4, Ipopt's steps in it were
// 1e3 times too large for the cone and it wandered off) and, for kMaxPsi, the epigraph variable
// u = s / psi_ref (O(1); psi_ref is the largest Phi_i at f_max, so Ipopt's absolute tolerances
// mean the same on Psi as on the forces). x below is the forces with m_i itself.
//   kMaxPsi:   minimize -u          kMinForce: minimize sum_i n_i / f_max
//   subject to B x = B x_p                           rows 0..r-1 (equilibrium, linear)
//              (mu^2 n_i - |w_i|^2 / n_i) / (mu^2 f_max) >= kConeMargin,  w_i = (t1, t2, m / e)
//              (Phi_i(n_i) - floor) / psi_ref - u >= 0   (kMaxPsi: floor 0; kMinForce with a
//                                                    finite psi_floor: u absent)
//              n_lo_i <= n_i <= f_max                (variable bounds, kept exactly)
// B is an orthonormal basis of the complement of the null space Z, so B x = B x_p is exactly
// G x + w_ext = 0, and its residual is in N.
// The cone row is the second-order cone |w| <= mu n written for n > 0 (the bounds keep
// n_i >= n_lo_i > 0) with the quadratic-over-linear |w|^2 / n, which is jointly convex: the row
// is concave and smooth, so the problem Ipopt sees is convex and Newton's linearisation of it
// is good everywhere. The other forms failed here: mu^2 n^2 - |w|^2 >= 0 is not concave and
// Ipopt wandered for hundreds of iterations from an infeasible start; mu n - |w| has a kink at
// w = 0 where a contact carries no tangential load, and smoothing it (sqrt(|w|^2 + eps^2))
// made the linearisation useless near w = 0 (Ipopt diverged). kConeMargin keeps the answer
// strictly inside the cone (by ~mu f_max kConeMargin / 2 N) after Ipopt's constraint
// tolerance, as the torsion-lever loop needs (it restarts from the last answer); it costs
// ~1e-9 relative of the optimum.
// The Lagrangian Hessian has one dense block per contact over (n, t1, t2[, m / e]).
//
// Lever::kExact (torsion only): the true soft-finger limit in one solve, instead of the fixed
// levers of the torsion loop. The torsion variable is w_i = m_i / e_ref (e_ref = e(f_max), the
// largest lever: w is in N like the others) and the cone row is
//   (mu^2 n - |t|^2 / n - w^2 H(n)) / (mu^2 f_max) >= kConeMargin,
//   H(n) = e_ref^2 / (n e(n)^2),  e(n) = (3 pi / 16) sqrt(dr (2r - dr)),  dr = min(sqrt(n / k), r),
// i.e. |(t, m / e(n))| < mu n at the depth the row's own n gives, with H, H' and H'' exact
// (ExactLever below). w^2 H(n) is not convex (H ~ n^-1.5 for dr << r), so this problem is not
// convex: Ipopt's answer is a local optimum, found from the same start as the convex solves
// (docs/spatial.md, "ipopt_max_psi on spatial problems", for how it compares with the loop's).
#include <IpTNLP.hpp>

#include "graspkit/mechanics/spatial_forces.hpp"

namespace graspkit::plugins {

// H(n) = e_ref^2 / (n e(n)^2) of the exact-lever cone row and its first two derivatives.
struct ExactLever {
  double h = 0.0, dh = 0.0, d2h = 0.0;
};
// e_ref = e(f_max) for the limits' radius and stiffness (m).
[[nodiscard]] double exact_lever_reference_m(const mechanics::SpatialForceLimits& limits);
// n > 0 (N). Continuous in H' at dr = r, where the contact disc stops growing.
[[nodiscard]] ExactLever exact_lever(const mechanics::SpatialForceLimits& limits, double e_ref_m,
                                     double n_N);

class SpatialTnlp final : public Ipopt::TNLP {
 public:
  static constexpr double kConeMargin = 1e-9;

  // kFixed: the torsion loop's convex solve with problem.lever_m; kExact: see above (torsion only).
  enum class Lever { kFixed, kExact };

  // A finished solve's primal-dual point in Ipopt's variables, to warm-start the next torsion
  // round (same objective, so the same variables and rows; only bounds and levers moved).
  struct Duals {
    Eigen::VectorXd x, z_L, z_U, lambda;
    mechanics::SpatialForces forces;  // what forces() returned with them
    mechanics::SpatialObjective objective = mechanics::SpatialObjective::kMaxPsi;
    bool valid = false;
  };

  // start: forces to begin from (any point; Ipopt moves it inside the bounds), or null.
  // warm: duals of the solve that returned *start (then Ipopt starts from them), or null.
  SpatialTnlp(const mechanics::SpatialForceProblem& problem, mechanics::SpatialObjective objective,
              const mechanics::SpatialForces* start, const Duals* warm = nullptr,
              Lever lever = Lever::kFixed);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // After the solve: the last point (forces projected onto exact equilibrium) and the count.
  [[nodiscard]] const mechanics::SpatialForces& forces() const { return forces_; }
  [[nodiscard]] int iterations() const { return iterations_; }
  [[nodiscard]] const Duals& duals() const { return duals_; }

 private:
  [[nodiscard]] bool epigraph() const { return objective_ == mechanics::SpatialObjective::kMaxPsi; }
  [[nodiscard]] bool psi_rows() const;
  [[nodiscard]] int var_count() const { return problem_.grasp.var_count(); }
  [[nodiscard]] int eq_rows() const { return static_cast<int>(B_.rows()); }
  // Size of one contact's Hessian block, (n, t1, t2[, m / e]), and its lower-triangle count.
  [[nodiscard]] int block_size() const { return problem_.grasp.vars_per_contact; }
  [[nodiscard]] int block_entries() const { return block_size() * (block_size() + 1) / 2; }
  [[nodiscard]] bool exact() const { return exact_; }

  mechanics::SpatialForceProblem problem_;
  mechanics::SpatialObjective objective_;
  bool exact_ = false;
  double e_ref_ = 1.0;  // m, kExact only
  mechanics::SpatialForces start_;
  double psi_ref_ = 1.0;
  double cone_scale_ = 1.0;  // 1 / (mu^2 f_max)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, mechanics::kMaxSpatialForceVars,
                mechanics::kMaxSpatialForceVars>
      B_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, mechanics::kMaxSpatialForceVars, 1> Bx_p_;
  // x = scale_ * (Ipopt's variables): e_i (kFixed) or e_ref (kExact) for m_i, else 1
  mechanics::SpatialForces scale_;
  mechanics::SpatialForces forces_;
  const Duals* warm_ = nullptr;
  Duals duals_;
  int iterations_ = 0;
};

}  // namespace graspkit::plugins
