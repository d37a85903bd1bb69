#include "graspkit/mechanics/spatial_forces.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace graspkit::mechanics {
namespace {

// The mechanics stay free of fmt (an OBJECT library linked into tests without it): printf-style.
template <class... Args>
std::string format(const char* pattern, Args... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, pattern, args...);
  return buf;
}

constexpr int kMaxDim = kMaxSpatialForceVars + 1;

// The Newton systems are tiny (three soft contacts: 12 forces, 6 internal-force coordinates), so
// the barrier is a template on the dimension of z: fixed-size Eigen types for the common sizes
// (no runtime size dispatch, unrolled products), Eigen::Dynamic with fixed capacity otherwise.
template <int Dim>
struct BarrierTypes {
  static constexpr int kCap = Dim == Eigen::Dynamic ? kMaxDim : Dim;
  using Vec = Eigen::Matrix<double, Dim, 1, 0, kCap, 1>;
  using Mat = Eigen::Matrix<double, Dim, Dim, 0, kCap, kCap>;
  // One contact's (n, t1, t2, m) as a function of z: local = offset + J z. The fifth local
  // coordinate, the extra variable (phase I's u, max-Psi's s), is z(d) itself: the maps below
  // add its terms directly instead of multiplying by a unit row.
  using LocalJacobian = Eigen::Matrix<double, 4, Dim, 0, 4, kCap>;
};

// F(n) = mu n e(n)^2 with its first two derivatives in n: the true lever's cone row is
// a - |t|^2 / a - m^2 / F(n) > 0 (a = mu n). e^2 = (3 pi / 16)^2 dr (2r - dr), dr = sqrt(n / k)
// while dr < r (torsion_lever_m's cap: e^2 = (3 pi / 16)^2 r^2 beyond).
struct LeverTerm {
  double F, dF, d2F;
};

LeverTerm lever_term(const SpatialForceLimits& l, double n) {
  constexpr double kCoef2 =
      (3.0 * 3.14159265358979323846 / 16.0) * (3.0 * 3.14159265358979323846 / 16.0);
  const double k = l.stiffness_N_per_m2, r = l.radius_m, c = l.mu * kCoef2;
  if (n < k * r * r) {
    const double root = std::sqrt(n / k);  // dr
    const double s = 2.0 * r * root - n / k;
    const double ds = r / (k * root) - 1.0 / k;
    const double d2s = -r / (2.0 * k * k * root * root * root);
    return {c * n * s, c * (s + n * ds), c * (2.0 * ds + n * d2s)};
  }
  return {c * n * r * r, c * r * r, 0.0};
}

// Contact i's barrier terms with the true lever (main stages only, no shift), outside the
// Barrier template so that they are compiled once: the cone split as -log(c0) - log(a),
// c0 = a - |t|^2 / a - m^2 / F(n), a = mu n (the same -log h), the bounds and, when
// floor > -inf, the Psi row Phi_i(n) - floor (max_psi: floor is the variable s, the fifth local
// coordinate). Adds to phi; with g non-null also the gradient and the convex part of the Hessian
// over (n, t1, t2, m, s), and in concave_nn what the lever's curvature takes off H(0, 0) in the
// true Hessian. False outside the strict interior.
bool exact_local_terms(const SpatialForceProblem& p, int i, const Eigen::Matrix<double, 4, 1>& x,
                       bool max_psi, double floor, double& phi, Eigen::Matrix<double, 5, 1>* g,
                       Eigen::Matrix<double, 5, 5>* H, double* concave_nn) {
  const double k = p.limits.stiffness_N_per_m2, mu = p.limits.mu;
  const double n = x(0), t1 = x(1), t2 = x(2), m = x(3);
  const double a = mu * n;
  const double upper = p.limits.f_max - n, lower = n - p.n_lo[i];
  if (!(a > 0.0 && upper > 0.0 && lower > 0.0)) return false;
  const LeverTerm L = lever_term(p.limits, n);
  const double tt = t1 * t1 + t2 * t2;
  const double iF = 1.0 / L.F;
  const double c0 = a - tt / a - m * m * iF;
  const bool psi_constraint = std::isfinite(floor);
  double psi_c = 1.0;
  if (psi_constraint) {
    psi_c = p.margin[i].gain * std::sqrt(n / k) + p.margin[i].offset - floor;
    if (!(psi_c > 0.0)) return false;
  }
  if (!(c0 > 0.0)) return false;
  // One log of the product (each factor is O(f_max) or O(Psi): no under- or overflow).
  phi -= std::log(c0 * a * upper * lower * psi_c);
  if (!g) return true;
  // grad(c0) and the Hessian of q = |t|^2 / a + m^2 / F (c0 = a - q).
  Eigen::Matrix<double, 5, 1> gc;
  gc << mu + tt / (mu * n * n) + m * m * L.dF * iF * iF, -2.0 * t1 / a, -2.0 * t2 / a,
      -2.0 * m * iF, 0.0;
  Eigen::Matrix<double, 5, 5> Hq = Eigen::Matrix<double, 5, 5>::Zero();
  Hq(0, 0) = 2.0 * tt / (mu * n * n * n) + 2.0 * m * m * L.dF * L.dF * iF * iF * iF;
  Hq(0, 1) = Hq(1, 0) = -2.0 * t1 / (mu * n * n);
  Hq(0, 2) = Hq(2, 0) = -2.0 * t2 / (mu * n * n);
  Hq(1, 1) = Hq(2, 2) = 2.0 / a;
  Hq(0, 3) = Hq(3, 0) = -2.0 * m * L.dF * iF * iF;
  Hq(3, 3) = 2.0 * iF;
  // -m^2 F'' / F^2 is the lever's curvature: with F'' > 0 (dr < 3r/4) it makes q non-convex;
  // leaving it out of Hq keeps Hq positive semidefinite (its determinant in (n, m) is then 0).
  const double curvature = -m * m * L.d2F * iF * iF;
  const double ic = 1.0 / c0;
  if (curvature > 0.0) {
    Hq(0, 0) += curvature;
  } else {
    *concave_nn = -curvature * ic;
  }
  *g = -gc * ic;
  *H = gc * gc.transpose() * (ic * ic) + Hq * ic;
  const double ia = 1.0 / a, iu = 1.0 / upper, il = 1.0 / lower;
  (*g)(0) += -mu * ia + iu - il;
  (*H)(0, 0) += mu * mu * ia * ia + iu * iu + il * il;
  if (psi_constraint) {
    const double dpsi = p.margin[i].gain / (2.0 * std::sqrt(k * n));
    const double d2psi = -p.margin[i].gain / (4.0 * std::sqrt(k) * n * std::sqrt(n));
    const double es = max_psi ? -1.0 : 0.0;
    const double ip = 1.0 / psi_c, ip2 = ip * ip;
    (*g)(0) -= dpsi * ip;
    (*g)(4) -= es * ip;
    (*H)(0, 0) += dpsi * dpsi * ip2 - d2psi * ip;
    (*H)(0, 4) += dpsi * es * ip2;
    (*H)(4, 0) += dpsi * es * ip2;
    (*H)(4, 4) += es * es * ip2;
  }
  return true;
}

constexpr double kBarrierGrowth = 50.0;  // t multiplies by this between centrings

template <int D>
inline constexpr int kSpatialPlusOne = D == Eigen::Dynamic ? Eigen::Dynamic : D + 1;

// The three problems the barrier method minimises: phase I (z = (y, u), find a strictly feasible
// point by shifting every constraint by u), max-Psi (z = (y, s)) and min-force (z = y).
enum class Stage { kPhaseOne, kMaxPsi, kMinForce };

template <int Dim>
struct Barrier {
  using Vec = typename BarrierTypes<Dim>::Vec;
  using Mat = typename BarrierTypes<Dim>::Mat;
  using LocalJacobian = typename BarrierTypes<Dim>::LocalJacobian;

  const SpatialForceProblem& p;
  Stage stage;
  int d;    // null-space dimension
  int dim;  // d, or d + 1 with the extra variable (u or s)
  double psi_ref;
  // Per contact: the rows of Z for its variables (and a unit row for the extra variable), and the
  // matching entries of x_p; built once, so an evaluation touches only its own contact's rows.
  std::array<LocalJacobian, kMaxSpatialContacts> J;
  std::array<Eigen::Matrix<double, 4, 1>, kMaxSpatialContacts> x_local;
  Vec force_gradient;  // d(sum n_i)/dz, for the min-force objective
  double force_at_zero = 0.0;

  Barrier(const SpatialForceProblem& problem, Stage s, int null_dim, int z_dim, double ref)
      : p(problem), stage(s), d(null_dim), dim(z_dim), psi_ref(ref) {
    force_gradient.setZero(dim);
    for (int i = 0; i < p.grasp.contact_count; ++i) {
      const int v = p.grasp.normal_var(i);
      J[i].setZero(4, dim);
      x_local[i].setZero();
      for (int j = 0; j < p.grasp.vars_per_contact; ++j) {
        J[i].row(j).head(d) = p.Z.row(v + j);
        x_local[i](j) = p.x_p(v + j);
      }
      force_gradient.head(d) += p.Z.row(v).transpose();
      force_at_zero += p.x_p(v);
    }
  }

  [[nodiscard]] bool extra() const noexcept { return dim > d; }

  // Adds contact i's gradient g over (n, t1, t2, m, extra) to grad in z.
  void map_gradient(int i, const Eigen::Matrix<double, 5, 1>& g, Vec& grad) const {
    grad.noalias() += J[i].transpose() * g.template head<4>();
    if (extra()) grad(d) += g(4);
  }

  // The same with the Hessian H over those coordinates added to hess.
  void map_local(int i, const Eigen::Matrix<double, 5, 1>& g, const Eigen::Matrix<double, 5, 5>& H,
                 Vec& grad, Mat& hess) const {
    map_gradient(i, g, grad);
    const LocalJacobian HJ = H.template topLeftCorner<4, 4>() * J[i];
    hess.noalias() += J[i].transpose() * HJ;
    if (!extra()) return;
    // J's column d is zero (the extra variable is no force), so the cross terms are one column.
    const Vec cross = J[i].transpose() * H.template topRightCorner<4, 1>();
    hess.col(d) += cross;
    hess.row(d) += cross.transpose();
    hess(d, d) += H(4, 4);
  }

  SpatialForces forces(const Vec& z) const { return p.x_p + p.Z * z.head(d); }

  // Barrier degree (the gap is degree / t): 2 for a second-order cone, 1 per half-space.
  [[nodiscard]] double degree() const noexcept {
    const int per_contact = 4 + (stage == Stage::kMinForce && !std::isfinite(p.psi_floor) ? 0 : 1);
    return static_cast<double>(per_contact * p.grasp.contact_count);
  }

  // Objective (scaled to O(1) over the feasible set) and its gradient in z.
  double objective(const Vec& z, Vec* grad) const {
    if (grad) grad->setZero(dim);
    switch (stage) {
      case Stage::kPhaseOne:
        if (grad) (*grad)(d) = 1.0 / p.limits.f_max;
        return z(d) / p.limits.f_max;
      case Stage::kMaxPsi:
        if (grad) (*grad)(d) = -1.0 / psi_ref;
        return -z(d) / psi_ref;
      case Stage::kMinForce:
        if (grad) *grad = force_gradient / p.limits.f_max;
        return (force_at_zero + force_gradient.dot(z)) / p.limits.f_max;
    }
    return 0.0;
  }

  // Contact i's terms with the true lever (exact_local_terms), mapped into z.
  bool exact_terms(int i, const Eigen::Matrix<double, 4, 1>& x, const Vec& z, Vec* grad, Mat* hess,
                   Mat* concave, double& phi) const {
    Eigen::Matrix<double, 5, 1> g_sum;
    Eigen::Matrix<double, 5, 5> H_sum;
    double concave_nn = 0.0;
    const double floor = stage == Stage::kMaxPsi ? z(d) : p.psi_floor;
    if (!exact_local_terms(p, i, x, stage == Stage::kMaxPsi, floor, phi, grad ? &g_sum : nullptr,
                           &H_sum, &concave_nn)) {
      return false;
    }
    if (!grad) return true;
    map_local(i, g_sum, H_sum, *grad, *hess);
    if (concave && concave_nn > 0.0) {
      concave->noalias() += concave_nn * J[i].row(0).transpose() * J[i].row(0);
    }
    return true;
  }

  // The main stages' cones use the true lever (SpatialForceProblem::exact_lever).
  [[nodiscard]] bool exact() const noexcept {
    return p.exact_lever && p.grasp.torsion() && stage != Stage::kPhaseOne;
  }

  // -sum log c_j, and (when grad is non-null) its gradient and Hessian in z. Returns +inf
  // outside the strict interior. With the exact lever `hess` is the Hessian's convex part and
  // `concave` (when non-null) what the lever's curvature adds to it: the true Hessian is
  // hess - concave.
  double value(const Vec& z, Vec* grad, Mat* hess, Mat* concave = nullptr) const {
    const double shift = stage == Stage::kPhaseOne ? z(d) : 0.0;
    const double k = p.limits.stiffness_N_per_m2;
    const double mu = p.limits.mu;
    const bool torsion = p.grasp.torsion();
    const bool shifted = stage == Stage::kPhaseOne;
    const bool psi_constraint =
        stage == Stage::kMaxPsi || (stage == Stage::kMinForce && std::isfinite(p.psi_floor));
    const bool exact_lever = exact();
    if (grad) {
      grad->setZero(dim);
      hess->setZero(dim, dim);
      if (concave) concave->setZero(dim, dim);
    }
    double phi = 0.0;
    for (int i = 0; i < p.grasp.contact_count; ++i) {
      const Eigen::Matrix<double, 4, 1> x = x_local[i] + J[i] * z;
      const double n = x(0), t1 = x(1), t2 = x(2), m = x(3);
      if (exact_lever) {
        if (!exact_terms(i, x, z, grad, hess, concave, phi)) return HUGE_VAL;
        continue;
      }
      const double inv_e2 = torsion ? 1.0 / (p.lever_m[i] * p.lever_m[i]) : 0.0;
      const double a = mu * n + shift;
      const double h = a * a - t1 * t1 - t2 * t2 - m * m * inv_e2;
      const double upper = p.limits.f_max - n + shift;
      const double lower = n - p.n_lo[i] + shift;
      if (!(a > 0.0 && h > 0.0 && upper > 0.0 && lower > 0.0)) return HUGE_VAL;
      double psi_c = 1.0;
      if (psi_constraint) {
        const double floor = stage == Stage::kMaxPsi ? z(d) : p.psi_floor;
        psi_c = p.margin[i].gain * std::sqrt(n / k) + p.margin[i].offset - floor;
        if (!(psi_c > 0.0)) return HUGE_VAL;
      }
      phi -= std::log(h) + std::log(upper) + std::log(lower) +
             (psi_constraint ? std::log(psi_c) : 0.0);
      if (!grad) continue;
      // The gradient and Hessian of this contact's terms over (n, t1, t2, m, extra); every
      // constraint involves one contact only, so the Hessian in x is block diagonal and is mapped
      // into z once per contact.
      Eigen::Matrix<double, 5, 1> g_sum;
      Eigen::Matrix<double, 5, 5> H_sum;
      // Second-order cone: h = (mu n + u)^2 - t1^2 - t2^2 - m^2 / e^2.
      Eigen::Matrix<double, 5, 1> gl;
      gl << 2.0 * a * mu, -2.0 * t1, -2.0 * t2, -2.0 * m * inv_e2, shifted ? 2.0 * a : 0.0;
      g_sum = -gl / h;
      H_sum.noalias() = gl * gl.transpose() / (h * h);
      H_sum.diagonal() -= Eigen::Matrix<double, 5, 1>(2.0 * mu * mu, -2.0, -2.0, -2.0 * inv_e2,
                                                      shifted ? 2.0 : 0.0) /
                          h;
      if (shifted) {
        H_sum(0, 4) -= 2.0 * mu / h;
        H_sum(4, 0) -= 2.0 * mu / h;
      }
      // The bounds: upper = f_max - n + u, lower = n - n_lo + u (linear: no Hessian of their own).
      const double e = shifted ? 1.0 : 0.0;
      const double iu = 1.0 / upper, il = 1.0 / lower;
      g_sum(0) += iu - il;
      g_sum(4) -= (iu + il) * e;
      const double iu2 = iu * iu, il2 = il * il;
      H_sum(0, 0) += iu2 + il2;
      H_sum(0, 4) += (il2 - iu2) * e;
      H_sum(4, 0) += (il2 - iu2) * e;
      H_sum(4, 4) += (iu2 + il2) * e;
      if (psi_constraint) {
        const double dpsi = p.margin[i].gain / (2.0 * std::sqrt(k * n));
        const double d2psi = -p.margin[i].gain / (4.0 * std::sqrt(k) * n * std::sqrt(n));
        const double es = stage == Stage::kMaxPsi ? -1.0 : 0.0;
        const double ip = 1.0 / psi_c, ip2 = ip * ip;
        g_sum(0) -= dpsi * ip;
        g_sum(4) -= es * ip;
        H_sum(0, 0) += dpsi * dpsi * ip2 - d2psi * ip;
        H_sum(0, 4) += dpsi * es * ip2;
        H_sum(4, 0) += dpsi * es * ip2;
        H_sum(4, 4) += es * es * ip2;
      }
      map_local(i, g_sum, H_sum, *grad, *hess);
    }
    return phi;
  }
};

template <int Dim>
struct CentreResult {
  typename BarrierTypes<Dim>::Vec z;
  int steps = 0;
  bool ok = true;  // false: the step limit was hit
};

// Damped Newton on t f0 + phi from a strictly feasible z. `stop` ends early (phase I: feasible).
template <int Dim, class Stop>
CentreResult<Dim> centre(const Barrier<Dim>& b, typename BarrierTypes<Dim>::Vec z, double t,
                         int max_steps, Stop stop) {
  using Vec = typename BarrierTypes<Dim>::Vec;
  using Mat = typename BarrierTypes<Dim>::Mat;
  CentreResult<Dim> out;
  Vec g0(b.dim), gb(b.dim);
  Mat H(b.dim, b.dim), Hc(b.dim, b.dim);
  for (;;) {
    if (out.steps >= max_steps) {
      out.ok = false;
      break;
    }
    const bool exact = b.exact();
    const double f = t * b.objective(z, &g0) + b.value(z, &gb, &H, exact ? &Hc : nullptr);
    const Vec grad = t * g0 + gb;
    Vec step;
    bool stepped = false;
    if (exact) {
      // The true Hessian where it is positive definite (Newton's local convergence on the
      // non-convex barrier), else its convex part below (a descent direction all the same).
      const Eigen::LLT<Mat> llt_true(H - Hc);
      if (llt_true.info() == Eigen::Success) {
        step = -llt_true.solve(grad);
        stepped = step.allFinite() && grad.dot(step) < 0.0;
      }
    }
    if (!stepped) step = -Eigen::LDLT<Mat>(H).solve(grad);
    if (!step.allFinite()) step = -grad;  // a singular Hessian: fall back to steepest descent
    const double decrement = -grad.dot(step);
    ++out.steps;
    if (decrement < 1e-9 || stop(z)) break;
    double alpha = 1.0;
    Vec trial = z + step;
    double ft = t * b.objective(trial, nullptr) + b.value(trial, nullptr, nullptr);
    while (!(ft <= f - 0.25 * alpha * decrement) && alpha > 1e-12) {
      alpha *= 0.5;
      trial = z + alpha * step;
      ft = t * b.objective(trial, nullptr) + b.value(trial, nullptr, nullptr);
    }
    if (alpha <= 1e-12) break;  // no progress possible at this precision
    z = trial;
    if (f - ft <= 1e-14 * std::abs(f)) break;  // converged to the precision of f
  }
  out.z = z;
  return out;
}

// The main stage as a primal-dual interior-point method (Boyd and Vandenberghe, section 11.7) on
// the barrier's own constraints, each a concave c_j(z) > 0: per contact the cone split as
// a - |v|^2 / a > 0 and a > 0 with a = mu n, v = (t1, t2, m / e) (-log of the two is the
// barrier's -log h, so the central path is the barrier's), the bounds and the Psi row. Its Newton
// steps move t by a factor ~10 a step instead of 50 a centring, with the multipliers lambda_j
// carrying what the centring would otherwise rebuild. It stops near the central point of the
// barrier's last t, where `centre` finishes: the answer is the central point the barrier's
// centrings end at. Used for every min-force solve (with a Psi floor too: the least-force
// tie-break) and for max-Psi with the true lever (solve_spatial_true_lever, whose answer no
// regression table pins); not for the convex max-Psi problems, whose answers moved within the
// non-unique maximisers beyond the regression table's tolerances (docs/spatial.md, "Tried and
// not kept"). With the true lever its M uses the convex part of the cone row's Hessian
// (Barrier::exact_terms); `centre` finishes with the true one.
constexpr int kRowsPerContact = 5;  // cone, a > 0, upper, lower, Psi
constexpr int kPrimalDualSteps = 100;
constexpr int kPhaseOneSteps = 40;

template <int Dim>
struct PrimalDual {
  using Vec = typename BarrierTypes<Dim>::Vec;
  using Mat = typename BarrierTypes<Dim>::Mat;
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  using Mat5 = Eigen::Matrix<double, 5, 5>;

  const Barrier<Dim>& b;
  int rows;  // rows per contact in use: 4, or 5 with the Psi row
  double f_scale, psi_scale;

  explicit PrimalDual(const Barrier<Dim>& barrier)
      : b(barrier),
        rows(barrier.stage == Stage::kMaxPsi ||
                     (barrier.stage == Stage::kMinForce && std::isfinite(barrier.p.psi_floor))
                 ? 5
                 : 4),
        f_scale(1.0 / barrier.p.limits.f_max),
        psi_scale(1.0 / barrier.psi_ref) {}

  [[nodiscard]] int count() const noexcept { return rows * b.p.grasp.contact_count; }

  Vec5 local(int i, const Vec& z) const {
    Vec5 x;
    x.template head<4>() = b.x_local[i] + b.J[i] * z;
    x(4) = b.extra() ? z(b.d) : 0.0;
    return x;
  }

  // Contact i's rows at local x: values c (scaled to O(1): forces by f_max, Psi by its scale)
  // and gradients (columns of G), with what curvature() needs of the same point in `at`.
  // False outside the strict interior.
  struct Point {
    Vec5 x;
    LeverTerm lever;
  };
  bool rows_at(int i, const Vec5& x, Vec5& c, Mat5& G, Point& at) const {
    const SpatialForceProblem& p = b.p;
    const double mu = p.limits.mu, k = p.limits.stiffness_N_per_m2;
    const double inv_e2 = p.grasp.torsion() ? 1.0 / (p.lever_m[i] * p.lever_m[i]) : 0.0;
    const double n = x(0), t1 = x(1), t2 = x(2), m = x(3);
    // Phase I shifts every row by u (the extra variable): a = mu n + u, bounds + u.
    const bool shifted = b.stage == Stage::kPhaseOne;
    const double u = shifted ? x(4) : 0.0;
    const double a = mu * n + u;
    if (!(a > 0.0)) return false;
    const double q = t1 * t1 + t2 * t2 + m * m * inv_e2;
    // With the true lever (main stages only, so no shift) q / a = |t|^2 / a + m^2 / F(n).
    const bool exact = b.exact();
    const LeverTerm L = exact ? lever_term(p.limits, n) : LeverTerm{1.0, 0.0, 0.0};
    at.x = x;
    at.lever = L;
    const double tt = t1 * t1 + t2 * t2;
    const double q_a = exact ? tt / a + m * m / L.F : q / a;
    c(0) = (a - q_a) * f_scale;
    c(1) = a * f_scale;
    c(2) = (p.limits.f_max - n + u) * f_scale;
    c(3) = (n - p.n_lo[i] + u) * f_scale;
    c(4) = 1.0;
    const double floor = b.stage == Stage::kMaxPsi ? x(4) : p.psi_floor;
    const double root_n = std::sqrt(n);
    if (rows == 5)
      c(4) = (p.margin[i].gain * root_n / std::sqrt(k) + p.margin[i].offset - floor) * psi_scale;
    if (!(c(0) > 0.0 && c(2) > 0.0 && c(3) > 0.0 && c(4) > 0.0)) return false;
    const double ia = 1.0 / a;
    G.setZero();
    G(0, 0) = mu * (1.0 + q * ia * ia) * f_scale;
    G(1, 0) = -2.0 * t1 * ia * f_scale;
    G(2, 0) = -2.0 * t2 * ia * f_scale;
    G(3, 0) = -2.0 * m * inv_e2 * ia * f_scale;
    G(0, 1) = mu * f_scale;
    G(0, 2) = -f_scale;
    G(0, 3) = f_scale;
    if (exact) {
      const double iF = 1.0 / L.F;
      G(0, 0) = (mu + tt * ia / n + m * m * L.dF * iF * iF) * f_scale;
      G(3, 0) = -2.0 * m * iF * f_scale;
    }
    if (shifted) {
      G(4, 0) = (1.0 + q * ia * ia) * f_scale;
      G(4, 1) = G(4, 2) = G(4, 3) = f_scale;
    }
    if (rows == 5) {
      G(0, 4) = p.margin[i].gain / (2.0 * std::sqrt(k) * root_n) * psi_scale;
      G(4, 4) = b.stage == Stage::kMaxPsi ? -psi_scale : 0.0;
    }
    return true;
  }

  // sum_j lambda_j (-Hessian of c_j) of contact i at the point rows_at() evaluated.
  void curvature(int i, const Point& at, const double* lambda, Mat5& hess) const {
    const SpatialForceProblem& p = b.p;
    const double mu = p.limits.mu, k = p.limits.stiffness_N_per_m2;
    const double inv_e2 = p.grasp.torsion() ? 1.0 / (p.lever_m[i] * p.lever_m[i]) : 0.0;
    const Vec5& x = at.x;
    const double n = x(0), t1 = x(1), t2 = x(2), m = x(3);
    const bool shifted = b.stage == Stage::kPhaseOne;
    const double a = mu * n + (shifted ? x(4) : 0.0);
    const double ia = 1.0 / a;
    const double l0 = lambda[0] * f_scale;
    hess.setZero();
    if (b.exact()) {
      // The convex part of the Hessian of q / a (as Barrier::exact_terms): the lever's
      // curvature -m^2 F'' / F^2 only where it is positive.
      const LeverTerm& L = at.lever;
      const double tt = t1 * t1 + t2 * t2, iF = 1.0 / L.F;
      hess(0, 0) = l0 * (2.0 * tt * ia / (n * n) + 2.0 * m * m * L.dF * L.dF * iF * iF * iF +
                         std::max(0.0, -m * m * L.d2F * iF * iF));
      hess(0, 1) = hess(1, 0) = -l0 * 2.0 * t1 * ia / n;
      hess(0, 2) = hess(2, 0) = -l0 * 2.0 * t2 * ia / n;
      hess(1, 1) = hess(2, 2) = l0 * 2.0 * ia;
      hess(0, 3) = hess(3, 0) = -l0 * 2.0 * m * L.dF * iF * iF;
      hess(3, 3) = l0 * 2.0 * iF;
    } else {
      // -Hessian of the cone row: the Hessian of q / a over (n, t1, t2, m, u), a = mu n + u
      // (da = w . dx with w = (mu, 0, 0, 0, 1 in phase I else 0)).
      const double q = t1 * t1 + t2 * t2 + m * m * inv_e2;
      const double w[2] = {mu, shifted ? 1.0 : 0.0};
      const int wi[2] = {0, 4};
      const double dr[3] = {t1, t2, m * inv_e2};
      const double diag[3] = {1.0, 1.0, inv_e2};
      for (int r = 0; r < 2; ++r) {
        for (int col = 0; col < 2; ++col) {
          hess(wi[r], wi[col]) = l0 * 2.0 * w[r] * w[col] * q * ia * ia * ia;
        }
        for (int j = 0; j < 3; ++j) {
          hess(wi[r], j + 1) = hess(j + 1, wi[r]) = -l0 * 2.0 * w[r] * dr[j] * ia * ia;
        }
      }
      for (int j = 0; j < 3; ++j) hess(j + 1, j + 1) = l0 * 2.0 * diag[j] * ia;
    }
    if (rows == 5) {
      hess(0, 0) +=
          lambda[4] * psi_scale * p.margin[i].gain / (4.0 * std::sqrt(k) * n * std::sqrt(n));
    }
  }

  // The barrier's value from rows_at's c (each row scaled by a constant, so this differs from
  // Barrier::value by a constant, which the line search's comparisons cancel).
  double barrier_value(const Vec5& c) const {
    double prod = c(0) * c(1) * c(2) * c(3);
    if (rows == 5) prod *= c(4);
    return -std::log(prod);
  }
};

struct PrimalDualResult {
  bool ok = false;
  bool stopped = false;  // `stop` ended it (phase I: a strictly feasible point found)
  int steps = 0;
  double dual_residual_rel = HUGE_VAL;  // at the hand-over (ok and not stopped)
};

// From the strictly feasible z, to near the central point at t_final; z is updated in place.
template <int Dim, class Stop>
PrimalDualResult primal_dual(const Barrier<Dim>& b, typename BarrierTypes<Dim>::Vec& z,
                             double t_final, int max_steps, Stop stop) {
  using Vec = typename BarrierTypes<Dim>::Vec;
  using Mat = typename BarrierTypes<Dim>::Mat;
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  using Mat5 = Eigen::Matrix<double, 5, 5>;
  using Point = typename PrimalDual<Dim>::Point;
  const PrimalDual<Dim> pd(b);
  const int nc = b.p.grasp.contact_count;
  const int rows = pd.rows;
  const int m = pd.count();
  std::array<double, kRowsPerContact * kMaxSpatialContacts> lambda{}, dlambda{}, lt{};
  // The rows at z (c, G, at), kept from the accepted trial of the last line search; the trial's
  // own during the search.
  std::array<Vec5, kMaxSpatialContacts> c, dlocal, c_trial;
  std::array<Mat5, kMaxSpatialContacts> G, G_trial;
  std::array<Point, kMaxSpatialContacts> at, at_trial;
  PrimalDualResult out;
  double value_z = 0.0;  // the barrier at z (PrimalDual::barrier_value's constant aside)
  // Multipliers of the central point at t = 1 (the barrier's first t): lambda_j c_j = 1 / t.
  for (int i = 0; i < nc; ++i) {
    if (!pd.rows_at(i, pd.local(i, z), c[i], G[i], at[i])) return out;
    value_z += pd.barrier_value(c[i]);
    for (int j = 0; j < rows; ++j) lambda[rows * i + j] = 1.0 / c[i](j);
  }
  // t's growth a step. Max-Psi (true lever only) fails over to the centrings on some of the
  // benchmark's plans above ~5 (steps a plan with torsion: 4: 31, 5: 30, 6: 40, 10: 38, 20: 56),
  // min-force is best near 10 (25-28).
  const double kGrowth = b.stage == Stage::kMaxPsi ? 4.0 : 10.0;
  // How far a multiplier may drift from its central value 1 / (t c_j) (see below). 10 stalled
  // two of the benchmark's 64 min-force plans (line-search steps of 1/8 for 90 steps: the
  // multiplier of a row the start put near its bound pinned at the clamp); 1000: none, and
  // 24.4 steps a min-force plan instead of 28.3, 28.8 a max-Psi one instead of 31.1.
  constexpr double kSafe = 1000.0;
  constexpr double kCentred = 1.5;  // mu of B&V: t = kGrowth m / (surrogate gap)
  Vec g0(b.dim), rhs(b.dim);
  Mat M(b.dim, b.dim);
  while (out.steps < max_steps) {
    double gap = 0.0, lc_min = HUGE_VAL, lc_max = 0.0;
    for (int i = 0; i < nc; ++i) {
      for (int j = 0; j < rows; ++j) {
        const double lc = lambda[rows * i + j] * c[i](j);
        gap += lc;
        lc_min = std::min(lc_min, lc);
        lc_max = std::max(lc_max, lc);
      }
    }
    const double t = std::min(kGrowth * m / gap, t_final);
    // Hand over to `centre` once every lambda_j c_j is within a factor of 1 / t_final: from there
    // its Newton steps at t_final converge at once (far off-centre they would be damped).
    if (t >= t_final && lc_max * t_final < kCentred && lc_min * t_final > 1.0 / kCentred) {
      out.ok = true;
      // The dual residual g0 - sum_j lambda_j grad c_j, relative to g0: with the gap below
      // gap_rel, what says how near a KKT point z is (the caller may then skip the centring).
      Vec residual(b.dim);
      b.objective(z, &residual);
      const double scale = residual.norm();
      for (int i = 0; i < nc; ++i) {
        Vec5 w = Vec5::Zero();
        for (int j = 0; j < rows; ++j) w -= lambda[rows * i + j] * G[i].col(j);
        b.map_gradient(i, w, residual);
      }
      out.dual_residual_rel = residual.norm() / scale;
      break;
    }
    b.objective(z, &g0);
    rhs = -g0;
    M.setZero();
    for (int i = 0; i < nc; ++i) {
      Mat5 H;
      pd.curvature(i, at[i], &lambda[rows * i], H);
      Vec5 r = Vec5::Zero();
      for (int j = 0; j < rows; ++j) {
        const double l = lambda[rows * i + j], cj = c[i](j);
        // H += (l / cj) g g^T by hand: Eigen's rank-1 product was not inlined here (10 % of a
        // min-force plan's time). Only the cone row's gradient (j = 0) is dense; the others
        // (a > 0, the bounds, the Psi row) have entries in local rows 0 and 4 alone
        // (rows_at), so theirs touch four entries (17 % of a plan's instructions were the
        // full 5 x 5 updates); the same products in the same order.
        const double w = l / cj;
        if (j == 0) {
          for (int col = 0; col < 5; ++col) {
            for (int row = 0; row < 5; ++row) H(row, col) += (w * G[i](row, j)) * G[i](col, j);
          }
        } else {
          const double g0 = G[i](0, j), g4 = G[i](4, j);
          H(0, 0) += (w * g0) * g0;
          H(4, 0) += (w * g4) * g0;
          H(0, 4) += (w * g0) * g4;
          H(4, 4) += (w * g4) * g4;
        }
        r += G[i].col(j) / (t * cj);
      }
      b.map_local(i, r, H, rhs, M);
    }
    // M is positive definite (the convex part of each row's Hessian, weighted by lambda > 0). A
    // start next to a bound can make its range so large that the factorisation fails in
    // rounding: the caller's centrings then take over (a pivoted LDL^T solve of that M went on,
    // but to points of the tie-break's least-total face far from where the centrings end:
    // docs/spatial.md).
    const Eigen::LLT<Mat> llt(M);
    const Vec dz = llt.solve(rhs);
    ++out.steps;
    if (llt.info() != Eigen::Success || !dz.allFinite()) return out;
    double s_max = 1.0;
    for (int i = 0; i < nc; ++i) {
      dlocal[i].template head<4>() = b.J[i] * dz;
      dlocal[i](4) = b.extra() ? dz(b.d) : 0.0;
      for (int j = 0; j < rows; ++j) {
        const int k = rows * i + j;
        const double dc = G[i].col(j).dot(dlocal[i]);
        dlambda[k] = (1.0 / t - lambda[k] * c[i](j) - lambda[k] * dc) / c[i](j);
        if (dlambda[k] < 0.0) s_max = std::min(s_max, -lambda[k] / dlambda[k]);
      }
    }
    // Armijo on the barrier function at this t: dz is its descent direction (M is positive
    // definite and the right-hand side is -grad / t), and it needs values only; each trial's
    // rows are those of the next step when it is accepted.
    const double f0 = t * b.objective(z, nullptr) + value_z;
    const double slope = -t * rhs.dot(dz);
    double s = 0.99 * s_max;
    Vec trial;
    for (;;) {
      trial = z + s * dz;
      double value_trial = 0.0;
      bool inside = true;
      for (int i = 0; i < nc && inside; ++i) {
        inside = pd.rows_at(i, pd.local(i, trial), c_trial[i], G_trial[i], at_trial[i]);
        if (inside) value_trial += pd.barrier_value(c_trial[i]);
      }
      if (inside && t * b.objective(trial, nullptr) + value_trial <= f0 + 0.01 * s * slope) {
        value_z = value_trial;
        break;
      }
      s *= 0.5;
      if (s < 1e-12) return out;  // no progress: the caller falls back to the centrings
    }
    for (int k = 0; k < m; ++k) lt[k] = lambda[k] + s * dlambda[k];
    z = trial;
    lambda = lt;
    for (int i = 0; i < nc; ++i) {
      c[i] = c_trial[i];
      G[i] = G_trial[i];
      at[i] = at_trial[i];
    }
    if (stop(z)) {
      out.ok = out.stopped = true;
      return out;
    }
    // Keep each lambda_j within a factor kSafe of its central value 1 / (t c_j): a multiplier
    // far below it (a constraint the start put close to its bound) would leave that bound's
    // curvature out of M, and the steps would run into it.
    for (int i = 0; i < nc; ++i) {
      for (int j = 0; j < rows; ++j) {
        const double central = 1.0 / (t * c[i](j));
        double& l = lambda[rows * i + j];
        l = std::clamp(l, central / kSafe, central * kSafe);
      }
    }
  }
  return out;
}

}  // namespace

SpatialForceProblemResult make_spatial_force_problem(const SpatialGrasp& grasp,
                                                     const SpatialForceLimits& limits,
                                                     double phi_rad,
                                                     std::span<const Eigen::Vector3d> axes) {
  SpatialForceProblemResult out;
  const SpatialForceLimits& l = limits;
  if (!(l.mu > 0.0) || !std::isfinite(l.mu) || !(l.f_max > 0.0) || !std::isfinite(l.f_max) ||
      !(l.n_min > 0.0) || !(l.n_min < l.f_max) || !(l.stiffness_N_per_m2 > 0.0) ||
      !(l.radius_m > 0.0) || !(phi_rad > 0.0) || axes.empty()) {
    out.reason = format(
        "needs mu > 0 (got %g), 0 < n_min < f_max (got %g and %g N), k_e > 0, r > 0, phi > 0 "
        "and at least one rotation axis",
        l.mu, l.n_min, l.f_max);
    return out;
  }
  SpatialForceProblem& p = out.problem;
  p.grasp = grasp;
  p.limits = limits;
  const int m = grasp.var_count();
  double length = 1e-3;  // the moment rows in N m become N over the grasp's size
  for (int i = 0; i < grasp.contact_count; ++i) {
    length = std::max(length, grasp.contacts[i].p_OC.norm());
  }
  Eigen::Matrix<double, 6, 1> row_scale;
  row_scale << 1.0, 1.0, 1.0, 1.0 / length, 1.0 / length, 1.0 / length;
  const GraspMap G = row_scale.asDiagonal() * grasp.G;
  const Wrench w = row_scale.asDiagonal() * grasp.w_ext;
  using GT = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxSpatialForceVars, 6>;
  Eigen::ColPivHouseholderQR<GT> qr(GT(G.transpose()));
  qr.setThreshold(1e-10);
  p.rank = static_cast<int>(qr.rank());
  const NullSpaceBasis Q = qr.householderQ() * NullSpaceBasis::Identity(m, m);
  p.Z = Q.rightCols(m - p.rank);
  // Least-norm particular solution in the row space: x_p = Q1 c with (G Q1) c = -w.
  const NullSpaceBasis Q1 = Q.leftCols(p.rank);
  const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxSpatialForceVars> GQ1 = G * Q1;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSpatialForceVars, 1> c =
      GQ1.colPivHouseholderQr().solve(-w);
  p.x_p = Q1 * c;
  const double miss = (G * p.x_p + w).norm();
  if (miss > 1e-9 * (w.norm() + 1e-12)) {
    out.reason = format(
        "the contacts cannot balance the external wrench with any forces (gravity's wrench lies "
        "%.3g N outside the span of the contact wrenches: e.g. two point contacts cannot "
        "resist a moment about the line through them)",
        miss);
    return out;
  }
  if (m - p.rank == 0) {
    // No internal force: the only balanced set is x_p, still subject to the cones.
    p.Z.resize(m, 0);
  }
  for (int i = 0; i < grasp.contact_count; ++i) {
    p.margin[i] = spatial_margin_terms(grasp.contacts[i].p_OC, grasp.contacts[i].n_hat, l.radius_m,
                                       phi_rad, axes);
    p.n_lo[i] = l.n_min;
    p.lever_m[i] = torsion_lever_m(l.radius_m, std::sqrt(l.n_min / l.stiffness_N_per_m2));
  }
  out.ok = true;
  return out;
}

double spatial_phi(const SpatialForceProblem& p, int i, double n) noexcept {
  return p.margin[i].gain * std::sqrt(std::max(0.0, n) / p.limits.stiffness_N_per_m2) +
         p.margin[i].offset;
}

double spatial_psi_scale(const SpatialForceProblem& p) noexcept {
  double s = 1e-12;
  for (int i = 0; i < p.grasp.contact_count; ++i) {
    s = std::max(s, p.margin[i].gain * std::sqrt(p.limits.f_max / p.limits.stiffness_N_per_m2));
  }
  return s;
}

double spatial_tie_break_floor(const SpatialForceProblem& p, double psi_star) noexcept {
  return psi_star - kTieBreakPsiSlack * std::max(std::abs(psi_star), spatial_psi_scale(p));
}

double spatial_psi(const SpatialForceProblem& p, const SpatialForces& x) noexcept {
  double psi = HUGE_VAL;
  for (int i = 0; i < p.grasp.contact_count; ++i) {
    psi = std::min(psi, spatial_phi(p, i, x(p.grasp.normal_var(i))));
  }
  return psi;
}

namespace {

// The barrier's main stage (max-Psi or min-force) from the strictly feasible y, with z of
// dimension Dim.
template <int Dim, class VecY>
SpatialSolveResult finish_barrier(const SpatialForceProblem& p, Stage stage, const VecY& y,
                                  double psi_ref, int budget, const SpatialSolveOptions& options,
                                  SpatialSolveResult& out) {
  const int d = static_cast<int>(p.Z.cols());
  const Barrier<Dim> b(p, stage, d, stage == Stage::kMaxPsi ? d + 1 : d, psi_ref);
  typename BarrierTypes<Dim>::Vec z(b.dim);
  z.head(d) = y;
  if (stage == Stage::kMaxPsi) z(d) = spatial_psi(p, b.forces(z)) - psi_ref;
  if (!std::isfinite(b.value(z, nullptr, nullptr))) {
    out.reason = "the start is not strictly inside the Psi floor";
    return out;
  }
  bool converged = false;
  // The barrier's last t: the first of 1, 50, 50^2, ... whose gap degree / t is below gap_rel.
  double t_final = 1.0;
  while (!(b.degree() / t_final < options.gap_rel)) t_final *= kBarrierGrowth;
  if (options.primal_dual && (stage == Stage::kMinForce || b.exact())) {
    typename BarrierTypes<Dim>::Vec zp = z;
    // A primal-dual run that needs more than kPrimalDualSteps (seen: a start on a bound's edge
    // whose steps stall) gives way to the centrings from the same start.
    const PrimalDualResult pd = primal_dual(b, zp, t_final, std::min(budget, kPrimalDualSteps),
                                            [](const auto&) { return false; });
    budget -= pd.steps;
    out.newton_steps += pd.steps;
    // Min-force without a floor has a single optimum: where the primal-dual steps hand over
    // with a dual residual below gap_rel (on the benchmark's plans: 4e-11 median, 1.4e-7 worst)
    // the point is within the gap of it, and the centring (~2 steps, 8 % of a plan) would move
    // it by less (regression table: forces 5e-11 f_max from the centred ones). The tie-break's
    // residuals go to 6e-3: it always finishes.
    if (pd.ok) {
      const bool at_kkt = stage == Stage::kMinForce && !std::isfinite(p.psi_floor) &&
                          pd.dual_residual_rel <= options.gap_rel;
      CentreResult<Dim> c;
      c.z = zp;
      if (!at_kkt) c = centre(b, zp, t_final, budget, [](const auto&) { return false; });
      out.newton_steps += c.steps;
      out.feasible = true;
      out.converged = c.ok;
      out.x = b.forces(c.z);
      out.psi_m_rad = spatial_psi(p, out.x);
      if (!c.ok) out.reason = "the Newton step limit was reached before the gap closed";
      return out;
    }
  }
  for (double t = 1.0;; t *= kBarrierGrowth) {
    const bool last = b.degree() / t < options.gap_rel;  // t is t_final
    const auto c = centre(b, z, t, budget, [](const auto&) { return false; });
    budget -= c.steps;
    out.newton_steps += c.steps;
    z = c.z;
    if (last) {
      converged = c.ok;
      break;
    }
    if (budget <= 0) break;
  }
  out.feasible = true;
  out.converged = converged;
  out.x = b.forces(z);
  out.psi_m_rad = spatial_psi(p, out.x);
  if (!converged) out.reason = "the Newton step limit was reached before the gap closed";
  return out;
}

// solve_spatial_barrier for a null space of dimension D (Eigen::Dynamic: any).
template <int D>
SpatialSolveResult solve_barrier_sized(const SpatialForceProblem& p, SpatialObjective objective,
                                       const SpatialForces* start,
                                       const SpatialSolveOptions& options) {
  using VecY = typename BarrierTypes<D>::Vec;
  using VecZ = typename BarrierTypes<kSpatialPlusOne<D>>::Vec;
  SpatialSolveResult out;
  const int d = static_cast<int>(p.Z.cols());
  const double f_max = p.limits.f_max;
  const double psi_ref = spatial_psi_scale(p);
  int budget = options.max_newton_steps;

  // A strictly feasible y: the caller's start, or phase I.
  VecY y(d);
  bool have_start = false;
  if (start && start->size() == p.grasp.var_count()) {
    y = p.Z.transpose() * (*start - p.x_p);
    VecZ z(d + 1);
    z << y, 0.0;
    // With the exact lever the start must be strictly inside the true cones (and the Psi floor):
    // the main stage's own test (phase I's levers at n_lo are stricter).
    // (Its last coordinate, phase I's shift, is 0 and unused by the min-force rows.)
    const Barrier<kSpatialPlusOne<D>> check(p, p.exact_lever ? Stage::kMinForce : Stage::kPhaseOne,
                                            d, d + 1, psi_ref);
    // Any strictly feasible start is kept. The torsion rounds' starts sit 1e-6 n_i above their
    // raised lower bounds; from there the main stage costs fewer Newton steps than phase I from
    // scratch plus the main stage (over the benchmark's prisms, 280 against 360 a max-Psi plan),
    // and the answer is the same central point (the regression table in mechanics_cone_test).
    // A min-force start must be kept: the tie-break's set (Psi above spatial_tie_break_floor)
    // is too thin for phase I, which ignores Psi.
    have_start = std::isfinite(check.value(z, nullptr, nullptr));
  }
  if (!have_start) {
    const Barrier<kSpatialPlusOne<D>> b(p, Stage::kPhaseOne, d, d + 1, psi_ref);
    VecZ z = VecZ::Zero(d + 1);
    const SpatialForces x = p.x_p;
    double u = 0.0;
    for (int i = 0; i < p.grasp.contact_count; ++i) {
      const int v = p.grasp.normal_var(i);
      const double e2 = p.grasp.torsion() ? p.lever_m[i] * p.lever_m[i] : 1.0;
      const double m = p.grasp.torsion() ? x(v + 3) : 0.0;
      const double tv = std::sqrt(x(v + 1) * x(v + 1) + x(v + 2) * x(v + 2) + m * m / e2);
      u = std::max({u, tv - p.limits.mu * x(v), x(v) - f_max, p.n_lo[i] - x(v)});
    }
    z(d) = u + f_max;
    bool feasible = false;
    if (options.primal_dual &&
        ((objective == SpatialObjective::kMinForce && !std::isfinite(p.psi_floor)) ||
         p.exact_lever)) {
      // Phase I by primal-dual steps too (min-force, and max-Psi with the true lever: the convex
      // max-Psi answer may depend on the start within its non-unique maximisers, which the
      // regression table pins; the true-lever one is held to its Psi only). A point it
      // finds is strictly feasible, the same test the centrings stop on; when it finds none in
      // kPhaseOneSteps the centrings decide from the same start.
      double t_last = 1.0;
      while (!(b.degree() / t_last < 1e-12)) t_last *= kBarrierGrowth;
      VecZ zp = z;
      const PrimalDualResult pd =
          primal_dual(b, zp, t_last, std::min(budget, kPhaseOneSteps),
                      [&](const VecZ& zz) { return zz(d) < -1e-3 * f_max; });
      budget -= pd.steps;
      out.newton_steps += pd.steps;
      if (pd.stopped) {
        feasible = true;
        z = zp;
      }
    }
    for (double t = 1.0; !feasible; t *= kBarrierGrowth) {
      const auto c = centre(b, z, t, budget, [&](const VecZ& zz) { return zz(d) < -1e-3 * f_max; });
      budget -= c.steps;
      out.newton_steps += c.steps;
      z = c.z;
      if (z(d) < 0.0) {
        feasible = true;
        break;
      }
      if (b.degree() / t < 1e-12 || budget <= 0) break;
    }
    if (!feasible) {
      const double weight = p.grasp.w_ext.head<3>().norm();
      out.reason = format(
          "no balanced set of contact forces lies inside the friction cones (mu = %g) with "
          "%g <= n_i <= f_max = %g N%s",
          p.limits.mu, p.limits.n_min, f_max,
          (weight > 0.0 ? format(" while holding the object's weight (%.3g N)", weight)
                        : std::string(" (the contacts are not in force closure)"))
              .c_str());
      return out;
    }
    y = z.head(d);
  }

  if (objective == SpatialObjective::kMaxPsi) {
    return finish_barrier<kSpatialPlusOne<D>>(p, Stage::kMaxPsi, y, psi_ref, budget, options, out);
  }
  return finish_barrier<D>(p, Stage::kMinForce, y, psi_ref, budget, options, out);
}

}  // namespace

SpatialSolveResult solve_spatial_barrier(const SpatialForceProblem& p, SpatialObjective objective,
                                         const SpatialForces* start,
                                         const SpatialSolveOptions& options) {
  // Three contacts: 3 internal-force coordinates without torsion, 6 with.
  switch (p.Z.cols()) {
    case 3:
      return solve_barrier_sized<3>(p, objective, start, options);
    case 6:
      return solve_barrier_sized<6>(p, objective, start, options);
    default:
      return solve_barrier_sized<Eigen::Dynamic>(p, objective, start, options);
  }
}

}  // namespace graspkit::mechanics
