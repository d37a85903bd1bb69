// The L1 epsilon quality (mechanics/epsilon_quality.hpp) against values computed independently
// by tests/reference/epsilon_reference.py (pure Python, brute-force facets instead of cddlib).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../../support/paper_example.hpp"
#include "graspkit/mechanics/epsilon_quality.hpp"

namespace graspkit::mechanics {
namespace {

using V = Eigen::Vector2d;

double eps(const std::vector<V>& p, const std::vector<V>& n, double mu, int edges, double rho) {
  EpsilonParams params{mu, edges, rho};
  const EpsilonResult r = epsilon_l1(p, n, params);
  EXPECT_TRUE(r.ok) << r.reason;
  return r.epsilon;
}

struct Case {
  const char* name;
  std::vector<V> p, n;
  double mu;
  int edges;
  double rho;
  double expected;  // /usr/bin/python3 tests/reference/epsilon_reference.py
};

std::vector<Case> cases() {
  const auto paper = test::paper_contacts();
  const std::vector<V> pp(paper.p_OC.begin(), paper.p_OC.end());
  const std::vector<V> pn = {{-0.663, 0.749}, {1, 0}, {0, -1}};  // normalised inside
  std::vector<V> tp, tn;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * std::numbers::pi * k / 3;
    tp.emplace_back(0.015 * std::cos(a), 0.015 * std::sin(a));
    tn.emplace_back(-std::cos(a), -std::sin(a));
  }
  const double s = 0.02;
  return {
      {"square_mu05_e2",
       {{s, 0}, {0, s}, {-s, 0}, {0, -s}},
       {{-1, 0}, {0, -1}, {1, 0}, {0, 1}},
       0.5,
       2,
       0.025,
       0.3577708764},
      {"triangle_mu03_e4", tp, tn, 0.3, 4, 0.02, 0.215510914175},
      {"paper_mu05_e2", pp, pn, 0.5, 2, 0.03, 0.236255963898},
      {"paper_mu05_e8", pp, pn, 0.5, 8, 0.03, 0.236255963898},
  };
}

TEST(Epsilon, MatchesTheIndependentReference) {
  for (const Case& c : cases()) {
    // The reference prints 12 significant digits; both sides are double computations of the
    // same hull, so 1e-9 absolute is far above rounding and far below any real difference.
    EXPECT_NEAR(eps(c.p, c.n, c.mu, c.edges, c.rho), c.expected, 1e-9) << c.name;
  }
}

// No force closure -> 0: frictionless contacts (a flat hull) and parallel normals.
TEST(Epsilon, ZeroWithoutForceClosure) {
  const std::vector<V> p = {{0.01, 0}, {-0.01, 0}, {0, 0.01}};
  EXPECT_EQ(eps(p, {{-1, 0}, {1, 0}, {0, -1}}, 0.0, 2, 0.02), 0.0);
  EXPECT_EQ(eps(p, {{1, 0}, {1, 0}, {1, 0}}, 0.5, 2, 0.02), 0.0);
}

// Scaling the torque coordinate changes epsilon (it is not scale-free); a larger rho shrinks the
// torque axis, so the ball can only shrink or stay (monotone), and more cone edges only add
// points, so epsilon never decreases with edges.
TEST(Epsilon, DependsOnRhoAndEdgesMonotonically) {
  const auto c = test::paper_contacts();
  const std::vector<V> p(c.p_OC.begin(), c.p_OC.end()), n(c.n_hat.begin(), c.n_hat.end());
  const double a = eps(p, n, 0.5, 2, 0.01), b = eps(p, n, 0.5, 2, 0.1);
  EXPECT_GT(a, b);
  double last = 0;
  for (int e : {2, 3, 5, 9}) {
    const double v = eps(p, n, 0.5, e, 0.03);
    EXPECT_GE(v, last - 1e-12) << e;
    last = v;
  }
}

TEST(Epsilon, BadInputIsAReasonNotACrash) {
  EpsilonParams params{0.5, 1, 0.02};
  const std::vector<V> p = {{0, 0}}, n = {{1, 0}};
  EXPECT_FALSE(epsilon_l1(p, n, params).ok);
  params.cone_edges = 2;
  params.torque_scale_m = 0;
  EXPECT_FALSE(epsilon_l1(p, n, params).ok);
}

}  // namespace
}  // namespace graspkit::mechanics
