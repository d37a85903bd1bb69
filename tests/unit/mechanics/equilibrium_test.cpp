#include "graspkit/mechanics/equilibrium.hpp"

#include <gtest/gtest.h>

#include "../../support/random_grasps.hpp"

#include "../../support/paper_example.hpp"

#include <Eigen/LU>
#include <cmath>
#include <random>

namespace graspkit::mechanics {
namespace {

using test::paper_contacts;

// Contacts anywhere in a 10 cm square with any normal direction (not necessarily a grasp).
PlanarContacts random_contacts(std::mt19937& rng) { return test::random_contact_triple(rng); }

TEST(Equilibrium, MatrixColumnsByHand) {
  // Finger 2 of the paper: n = (1, 0), t = (0, 1), p = (-0.0137, -0.0013).
  // p x n = -0.0137*0 - (-0.0013)*1 = 0.0013; p x t = -0.0137*1 - (-0.0013)*0 = -0.0137.
  const EquilibriumMatrix A = equilibrium_matrix(paper_contacts());
  EXPECT_EQ(A.col(2), Eigen::Vector3d(1.0, 0.0, 0.0013));
  EXPECT_EQ(A.col(3), Eigen::Vector3d(0.0, 1.0, -0.0137));
  // Finger 3: n = (0, -1), t = (1, 0), p = (0.00172, 0.0193): p x n = -0.00172, p x t = -0.0193.
  EXPECT_EQ(A.col(4), Eigen::Vector3d(0.0, -1.0, -0.00172));
  EXPECT_EQ(A.col(5), Eigen::Vector3d(1.0, 0.0, -0.0193));
}

TEST(Equilibrium, PaperBasisSolvesEq5) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const PlanarContacts c = random_contacts(rng);
    const EquilibriumMatrix A = equilibrium_matrix(c);
    const PaperBasisResult b = paper_basis(A);
    ASSERT_TRUE(b.ok) << b.reason;
    for (int i = 0; i < kContactCount; ++i) {
      EXPECT_EQ(b.E(normal_slot(i), i), 1.0);
      // A a_ei = 0: relative to |A| |a_ei|; LLT on a well-scaled 3x3 leaves ~1e-15, 1e-12 is
      // loose enough for random (sometimes ill-conditioned) triples and still catches any error.
      const double res = (A * b.E.col(i)).norm() / (A.norm() * b.E.col(i).norm());
      EXPECT_LT(res, 1e-12) << "trial " << trial << " i " << i;
    }
  }
}

TEST(Equilibrium, PaperBasisIsMinimumNorm) {
  // The minimum-norm solution of A_ni x = b is orthogonal to null(A_ni), which is the set of
  // null vectors of A with n_i = 0. Such vectors: E w with w chosen to cancel slot n_i.
  std::mt19937 rng(5);
  const PlanarContacts c = random_contacts(rng);
  const EquilibriumMatrix A = equilibrium_matrix(c);
  const PaperBasisResult b = paper_basis(A);
  ASSERT_TRUE(b.ok);
  for (int i = 0; i < kContactCount; ++i) {
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    // z = a_ej - E(n_i, j) a_ei and a_ek - E(n_i, k) a_ei both have n_i = 0 and A z = 0.
    for (int other : {j, k}) {
      ForceVector z = b.E.col(other) - b.E(normal_slot(i), other) * b.E.col(i);
      ASSERT_NEAR(z(normal_slot(i)), 0.0, 1e-15);
      ForceVector x = b.E.col(i);
      x(normal_slot(i)) = 0.0;  // the free part f_23 of Eq. 5
      EXPECT_NEAR(x.dot(z), 0.0, 1e-12 * x.norm() * z.norm()) << "i " << i;
    }
  }
}

TEST(Equilibrium, BasisDoesNotDependOnTheReferencePoint) {
  // Moving O_obj adds force rows to the moment row of A; Eq. 5's solutions are unchanged.
  PlanarContacts c = paper_contacts();
  const PaperBasis E0 = paper_basis(equilibrium_matrix(c)).E;
  for (auto& p : c.p_OC) p += Eigen::Vector2d(0.031, -0.017);
  const PaperBasis E1 = paper_basis(equilibrium_matrix(c)).E;
  EXPECT_LT((E0 - E1).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Equilibrium, DetectsSingularAniAniT) {
  // Finger 1 at (0.01, 0) with n = (-1, 0) has t = (0, -1), tangent line x = 0.01. Contacts 2 and
  // 3 both at (0.01, 0.02), on that line: A_n1 = [a_t1 a_n2 a_t2 a_n3 a_t3] then has rank 2.
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(0.01, 0.02), Eigen::Vector2d(0.01, 0.02)};
  c.n_hat = {Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, -1), Eigen::Vector2d(1, 0)};
  const PaperBasisResult b = paper_basis(equilibrium_matrix(c));
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.failed_finger, 0);
  EXPECT_NE(b.reason.find("contacts 2 and 3 coincide"), std::string::npos) << b.reason;
  EXPECT_TRUE(b.E.allFinite());
}

TEST(Equilibrium, ParallelNormalsGiveRankDeficientBasisNotNaN) {
  // All normals parallel: A_ni stays rank 3 (Eq. 5 is solvable) but the three tangent lines are
  // parallel, so a_e1, a_e2, a_e3 are linearly dependent (det of their n-rows and more: rank 2).
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(-0.01, -0.01), Eigen::Vector2d(0.01, -0.01), Eigen::Vector2d(0, 0.01)};
  c.n_hat = {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)};
  const PaperBasisResult b = paper_basis(equilibrium_matrix(c));
  ASSERT_TRUE(b.ok) << b.reason;
  EXPECT_TRUE(b.E.allFinite());
  const Eigen::Matrix3d gram = b.E.transpose() * b.E;
  EXPECT_LT(std::abs(gram.determinant()), 1e-12 * gram.norm() * gram.norm() * gram.norm());
}

TEST(Equilibrium, Residual) {
  const EquilibriumMatrix A = equilibrium_matrix(paper_contacts());
  const PaperBasis E = paper_basis(A).E;
  EXPECT_LT(equilibrium_residual(A, E.col(0)), 1e-15);
  ForceVector f = ForceVector::Zero();
  f(0) = 1.0;  // one push alone is not in equilibrium: |a_n1| / |A|_F
  EXPECT_NEAR(equilibrium_residual(A, f), A.col(0).norm() / A.norm(), 1e-16);
  EXPECT_EQ(equilibrium_residual(A, ForceVector::Zero()), 0.0);
}

}  // namespace
}  // namespace graspkit::mechanics
