#include "graspkit/mechanics/planar_contacts.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace graspkit::mechanics {
namespace {

using V3 = Eigen::Vector3d;

TEST(PlanarContacts, ProjectsAndNormalises) {
  const std::vector<V3> pts = {V3(0.012, -0.018, 0.028), V3(-0.0137, -0.0013, 0.028),
                               V3(0.00172, 0.0193, 0.028)};
  const std::vector<V3> nrm = {V3(-0.663, 0.749, 0.0), V3(2.0, 0.0, 0.0), V3(0.0, -0.5, 0.0)};
  const PlanarizeResult r = planarize_contacts(pts, nrm);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_DOUBLE_EQ(r.height_m, 0.028);
  EXPECT_NEAR(r.contacts.n_hat[0].norm(), 1.0, 1e-15);
  // -0.663 / sqrt(0.663^2 + 0.749^2) = -0.663 / 1.000284959... = -0.66281112...
  EXPECT_NEAR(r.contacts.n_hat[0].x(), -0.663 / std::sqrt(0.663 * 0.663 + 0.749 * 0.749), 1e-16);
  EXPECT_EQ(r.contacts.n_hat[1], Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(r.contacts.n_hat[2], Eigen::Vector2d(0.0, -1.0));
  EXPECT_EQ(r.contacts.p_OC[2], Eigen::Vector2d(0.00172, 0.0193));
  EXPECT_TRUE(check_planar_contacts(r.contacts, nullptr));
}

TEST(PlanarContacts, RejectsWrongCount) {
  const std::vector<V3> pts(4, V3::Zero());
  const std::vector<V3> nrm(4, V3::UnitX());
  const PlanarizeResult r = planarize_contacts(pts, nrm);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("exactly 3"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("got 4 points"), std::string::npos) << r.reason;
}

TEST(PlanarContacts, RejectsHeightMismatchNamingContactAndAmount) {
  const std::vector<V3> pts = {V3(0, 0, 0.028), V3(1e-2, 0, 0.028), V3(0, 1e-2, 0.028 + 2e-6)};
  const std::vector<V3> nrm = {V3::UnitX(), V3::UnitY(), -V3::UnitX()};
  const PlanarizeResult r = planarize_contacts(pts, nrm);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("contact 3"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("2e-06 m"), std::string::npos) << r.reason;
  // Within the 1e-9 m tolerance it is accepted.
  const std::vector<V3> close = {V3(0, 0, 0.028), V3(1e-2, 0, 0.028 + 5e-10), V3(0, 1e-2, 0.028)};
  EXPECT_TRUE(planarize_contacts(close, nrm).ok);
}

TEST(PlanarContacts, RejectsOutOfPlaneAndZeroNormals) {
  const std::vector<V3> pts = {V3(0, 0, 0), V3(1e-2, 0, 0), V3(0, 1e-2, 0)};
  std::vector<V3> nrm = {V3::UnitX(), V3(0, 1, 1e-3), -V3::UnitX()};
  PlanarizeResult r = planarize_contacts(pts, nrm);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("contact 2"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("0.001"), std::string::npos) << r.reason;
  nrm[1] = V3::Zero();
  r = planarize_contacts(pts, nrm);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("contact 2: the normal has zero length"), std::string::npos) << r.reason;
  nrm[1] = V3(0, std::nan(""), 0);
  EXPECT_FALSE(planarize_contacts(pts, nrm).ok);
}

TEST(PlanarContacts, CheckRejectsNonUnitNormal) {
  PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  c.n_hat = {Eigen::Vector2d(-0.663, 0.749), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, -1)};
  std::string why;
  EXPECT_FALSE(check_planar_contacts(c, &why));
  EXPECT_NE(why.find("contact 1"), std::string::npos) << why;
  c.n_hat[0].normalize();
  why.clear();
  EXPECT_TRUE(check_planar_contacts(c, &why));
  EXPECT_TRUE(why.empty());
}

}  // namespace
}  // namespace graspkit::mechanics
