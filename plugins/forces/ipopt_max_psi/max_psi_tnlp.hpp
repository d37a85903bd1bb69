#pragma once
// The max-Psi problem (graspkit/mechanics/max_psi_problem.hpp) as an Ipopt::TNLP, in two modes.
//
// kMaxPsi, the epigraph form. Variables x = [n1 t1 n2 t2 n3 t3 u] (7), with Psi = gain u:
//   minimize   -u
//   subject to B f = 0                          rows 0-2   (equalities, linear)
//              t_i - mu n_i <= 0                rows 3+2i  (linear)
//             -t_i - mu n_i <= 0                rows 4+2i  (linear)
//              u - sqrt(n_i) <= c_i             rows 9+i   (convex: -sqrt is convex)
//              n_min <= n_i <= f_max            (variable bounds)
// with c_i = offset_i / gain. Row 9+i is (s - Phi_i(n_i)) / gain with s = gain u: the epigraph
// variable is carried in units of sqrt(N) instead of m rad. The feasible set and the maximizer are
// the same; only the scale changes. This matters: s is ~2e-3 while the forces are ~1, and Ipopt's
// termination test is absolute, so in m rad a tolerance of 1e-10 would leave Psi uncertain to
// ~1e-7 relative; in sqrt(N) units u ~ 1..3 and Psi comes out to ~1e-10 relative.
// B is an orthonormal basis of the row space of A (B^T B = I - Z Z^T), so B f = 0 is exactly
// A f = 0, and |B f| is in N and equals the distance from f to exact equilibrium: Ipopt's
// constr_viol_tol then bounds what the final projection onto equilibrium moves. With A itself
// the moment row is in N m, and a residual of 1e-10 N m at 20 mm lever arms would allow a
// projection of 5e-9 N (seen: friction violated by 8e-9 N after projection).
// The Lagrangian Hessian has only the three n_i diagonal entries: d2/dn2 (-sqrt(n)) =
// 1 / (4 n^1.5) (that is gain / (4 n^1.5) of -Phi_i, divided by gain), times the multiplier of
// row 9+i.
//
// kLeastForce, the tie-break. Variables f (6):
//   minimize   sum_i n_i
//   subject to B f = 0, |t_i| <= mu n_i, lower_i <= n_i <= f_max
// where lower_i = max(n_min, ((s_target - offset_i) / gain)^2) is Phi_i(n_i) >= s_target written
// as the bound it is (Phi_i is increasing), so this second solve is a linear program.
#include <IpTNLP.hpp>
#include <array>

#include "graspkit/mechanics/max_psi_problem.hpp"

namespace graspkit::plugins {

class MaxPsiTnlp final : public Ipopt::TNLP {
 public:
  enum class Mode { kMaxPsi, kLeastForce };

  // kMaxPsi: start is [f0, u0]; lower_n is ignored (n_min is used).
  // kLeastForce: start is [f0, unused]; lower_n[i] is the bound on n_i (<= f_max).
  MaxPsiTnlp(const mechanics::MaxPsiProblem& problem, Mode mode,
             const Eigen::Matrix<double, 7, 1>& start, const std::array<double, 3>& lower_n);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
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
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // After the solve: the last point Ipopt reported (the solution when it succeeded), its
  // SolverReturn, and the iteration count (Statistics() is null after some failures; this is not).
  const Eigen::Matrix<double, 7, 1>& x() const { return x_; }
  bool finalized() const { return finalized_; }
  Ipopt::SolverReturn solver_return() const { return solver_return_; }
  int iterations() const { return iterations_; }

 private:
  bool epigraph() const { return mode_ == Mode::kMaxPsi; }

  mechanics::MaxPsiProblem problem_;
  Mode mode_;
  Eigen::Matrix<double, 7, 1> start_;
  std::array<double, 3> lower_n_;
  std::array<double, 3> c_{};  // offset_i / gain
  Eigen::Matrix<double, 3, 6> B_;  // orthonormal rows spanning the row space of A
  Eigen::Matrix<double, 7, 1> x_ = Eigen::Matrix<double, 7, 1>::Zero();
  bool finalized_ = false;
  Ipopt::SolverReturn solver_return_ = Ipopt::INTERNAL_ERROR;
  int iterations_ = 0;
};

}  // namespace graspkit::plugins
