#include "graspkit/mechanics/cone.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <vector>

#include "graspkit/mechanics/cone_diagnosis.hpp"

// cddlib 0.94m leaks its artificial ray when the cone is lower-dimensional or {0}
// (dd_AddArtificialRay / dd_AddRay memory that dd_FreePolyhedra never releases). The leak is inside
// the library, so LeakSanitizer is told to ignore frames from libcdd only; leaks of ours still
// fail.
extern "C" __attribute__((visibility("default"))) const char* __lsan_default_suppressions() { return "leak:libcdd.so\n"; }

namespace graspkit::mechanics {
namespace {

using V3 = Eigen::Vector3d;
using Rows = std::vector<V3>;

// Rays agree to far better than this on well-conditioned input (~1e-15); 1e-9 sits between that and
// cddlib's own 1e-7 zero tolerance, so a real disagreement cannot hide under it.
constexpr double kRayTol = 1e-9;

Eigen::Matrix3d projector(const ConeGenerators& g) {
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  for (const auto& l : g.line_span()) P += l * l.transpose();
  return P;
}

// Every ray of a is within tol of a ray of b, and the counts are equal.
::testing::AssertionResult same_generators(const ConeGenerators& a, const ConeGenerators& b,
                                           double tol = kRayTol) {
  if (a.shape != b.shape) {
    return ::testing::AssertionFailure() << "shape " << int(a.shape) << " vs " << int(b.shape);
  }
  if (a.line_count != b.line_count) {
    return ::testing::AssertionFailure() << "lines " << a.line_count << " vs " << b.line_count;
  }
  if ((projector(a) - projector(b)).norm() > tol) {
    return ::testing::AssertionFailure() << "different lineality spaces";
  }
  if (a.ray_count != b.ray_count) {
    return ::testing::AssertionFailure() << "rays " << a.ray_count << " vs " << b.ray_count;
  }
  for (const auto& r : a.ray_span()) {
    double best = 1e300;
    for (const auto& q : b.ray_span()) best = std::min(best, (r - q).norm());
    if (best > tol) {
      return ::testing::AssertionFailure()
             << "ray (" << r.transpose() << ") unmatched, nearest at " << best;
    }
  }
  return ::testing::AssertionSuccess();
}

// An independent check of extremality: the ray is feasible and lies on two independent rows.
::testing::AssertionResult is_extreme(const Rows& rows, const V3& x) {
  std::vector<V3> active;
  for (const auto& h : rows) {
    const double len = h.norm();
    if (len == 0.0) continue;
    const double d = h.dot(x) / len;
    if (d < -1e-10) return ::testing::AssertionFailure() << "infeasible by " << d;
    if (std::abs(d) < 1e-10) active.push_back(h / len);
  }
  for (std::size_t i = 0; i < active.size(); ++i) {
    for (std::size_t j = i + 1; j < active.size(); ++j) {
      if (active[i].cross(active[j]).norm() > 1e-8) return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure() << "fewer than two independent active rows";
}

ConeGenerators exact(const Rows& rows) { return extreme_rays_exact(rows); }
ConeGenerators cdd(const Rows& rows) { return extreme_rays_cdd(rows); }

TEST(Cone, HomogeneousCone3Capacity) {
  HomogeneousCone3 cone;
  for (int k = 0; k < kMaxConeRows; ++k) EXPECT_TRUE(cone.add_row(V3::UnitX(), "x"));
  EXPECT_FALSE(cone.add_row(V3::UnitY(), "y"));
  EXPECT_EQ(cone.size(), kMaxConeRows);
  EXPECT_EQ(cone.label(3), "x");
  Rows too_many(kMaxConeRows + 1, V3::UnitX());
  EXPECT_EQ(exact(too_many).shape, ConeShape::kInvalid);
  EXPECT_EQ(cdd(too_many).shape, ConeShape::kInvalid);
  EXPECT_EQ(exact({V3(1, std::nan(""), 0)}).shape, ConeShape::kInvalid);
}

TEST(Cone, RandomConesExactMatchesCdd) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, 13);
  int pointed = 0;
  int zero = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int m = count(rng);
    Rows rows(m);
    // Two thirds of the cones keep a random interior direction (so they are rarely {0}); the rest
    // are unconstrained random half-spaces.
    const V3 x0 = V3(g(rng), g(rng), g(rng)).normalized();
    const bool keep_interior = trial % 3 != 0;
    for (auto& h : rows) {
      h = V3(g(rng), g(rng), g(rng)) * std::exp(g(rng));  // random positive scale too
      if (keep_interior && h.dot(x0) < 0.0) h = -h;
    }
    const ConeGenerators a = exact(rows);
    const ConeGenerators b = cdd(rows);
    ASSERT_TRUE(same_generators(a, b)) << "trial " << trial << " m " << m;
    for (const auto& r : a.ray_span()) {
      EXPECT_NEAR(r.norm(), 1.0, 1e-15);
      if (a.shape == ConeShape::kPointed) {
        EXPECT_TRUE(is_extreme(rows, r)) << "trial " << trial;
      }
    }
    pointed += a.shape == ConeShape::kPointed;
    zero += a.shape == ConeShape::kZero;
  }
  // The generator mixes all three shapes; make sure the comparison exercised them.
  EXPECT_GT(pointed, 200);
  EXPECT_GT(zero, 50);
}

struct Degenerate {
  const char* name;
  Rows rows;
  ConeShape shape;
  Rows rays;  // expected unit rays (pointed part)
  int lines;
};

std::vector<Degenerate> degenerate_cases() {
  const V3 x = V3::UnitX(), y = V3::UnitY(), z = V3::UnitZ();
  const double e = 1e-5;  // nearly parallel, but well above cddlib's 1e-7 tolerance
  return {
      {"octant", {x, y, z}, ConeShape::kPointed, {x, y, z}, 0},
      {"redundant row", {x, y, z, V3(1, 1, 1), V3(1, 2, 0)}, ConeShape::kPointed, {x, y, z}, 0},
      {"duplicated rows", {x, y, z, x, y, z, x}, ConeShape::kPointed, {x, y, z}, 0},
      {"positive multiples",
       {1e-3 * x, 7.0 * x, 1e3 * y, z, 0.25 * z},
       ConeShape::kPointed,
       {x, y, z},
       0},
      {"nearly parallel, redundant", {x, y, z, V3(1, e, 0)}, ConeShape::kPointed, {x, y, z}, 0},
      {"nearly parallel, cutting",
       {x, y, z, V3(1, -e, 0)},
       ConeShape::kPointed,
       {x, z, V3(e, 1, 0).normalized()},
       0},
      {"zero rows", {V3::Zero(), x, V3::Zero(), y, z}, ConeShape::kPointed, {x, y, z}, 0},
      {"single ray", {x, -x, y, -y, z}, ConeShape::kPointed, {z}, 0},
      // x >= |z| and -x >= 0 force x = z = 0 without any exactly opposite pair; x + y >= 0 then
      // leaves the ray +y.
      {"single ray, skew",
       {V3(1, 0, 1), V3(1, 0, -1), V3(-1, 0, 0), V3(1, 1, 0)},
       ConeShape::kPointed,
       {y},
       0},
      {"flat quarter plane", {z, -z, x, y}, ConeShape::kPointed, {x, y}, 0},
      {"flat, one ray of a plane", {z, -z, x, y, -y}, ConeShape::kPointed, {x}, 0},
      {"zero cone", {x, y, z, -V3(1, 1, 1)}, ConeShape::kZero, {}, 0},
      {"zero cone, opposite pairs", {x, -x, y, -y, z, -z}, ConeShape::kZero, {}, 0},
      {"wedge containing a line", {x, y}, ConeShape::kContainsLine, {x, y}, 1},
      {"wedge with redundant rows",
       {x, y, V3(1, 1, 0), 2.0 * x},
       ConeShape::kContainsLine,
       {x, y},
       1},
      {"half-plane times line", {x, y, -y}, ConeShape::kContainsLine, {x}, 1},
      {"half-space", {z}, ConeShape::kContainsLine, {z}, 2},
      {"plane", {z, -3.0 * z}, ConeShape::kContainsLine, {}, 2},
      {"line", {x, -x, y, -y}, ConeShape::kContainsLine, {}, 1},
      {"everything", {V3::Zero()}, ConeShape::kContainsLine, {}, 3},
  };
}

TEST(Cone, DegenerateCasesExactAndCdd) {
  for (const Degenerate& d : degenerate_cases()) {
    SCOPED_TRACE(d.name);
    const ConeGenerators a = exact(d.rows);
    EXPECT_EQ(a.shape, d.shape);
    EXPECT_EQ(a.line_count, d.lines);
    ConeGenerators expected;
    expected.shape = d.shape;
    expected.line_count = d.lines;
    expected.lines = a.lines;  // the basis of L is not unique; its projector is compared below
    for (const auto& r : d.rays) expected.rays[expected.ray_count++] = r;
    EXPECT_TRUE(same_generators(a, expected));
    EXPECT_TRUE(same_generators(a, cdd(d.rows)));
    for (const auto& l : a.line_span()) {
      for (const auto& h : d.rows) EXPECT_NEAR(h.dot(l), 0.0, 1e-12);  // L = null(H)
    }
  }
}

TEST(Cone, EmptyInputIsWholeSpace) {
  const ConeGenerators a = exact({});
  EXPECT_EQ(a.shape, ConeShape::kContainsLine);
  EXPECT_EQ(a.line_count, 3);
  EXPECT_TRUE(same_generators(a, cdd({})));
}

TEST(Cone, RaysInvariantUnderRowOrderAndPositiveScaling) {
  std::mt19937 rng(77);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> logscale(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    Rows rows(9);
    const V3 x0 = V3(g(rng), g(rng), g(rng)).normalized();
    for (auto& h : rows) {
      h = V3(g(rng), g(rng), g(rng));
      if (h.dot(x0) < 0.0) h = -h;
    }
    Rows other = rows;
    std::shuffle(other.begin(), other.end(), rng);
    for (auto& h : other) h *= std::pow(10.0, logscale(rng));
    const ConeGenerators a = exact(rows);
    const ConeGenerators b = exact(other);
    // Normalising a scaled row changes it by ~1 ulp, so rays move by ~1e-16/sin(angle): 1e-12.
    ASSERT_TRUE(same_generators(a, b, 1e-12)) << "trial " << trial;
    V3 sa = V3::Zero(), sb = V3::Zero();
    for (const auto& r : a.ray_span()) sa += r;
    for (const auto& r : b.ray_span()) sb += r;
    EXPECT_LT((sa - sb).norm(), 1e-12 * std::max(1.0, sa.norm())) << "trial " << trial;
  }
}

TEST(ConeDiagnosis, SmallestInfeasibleSubset) {
  const V3 x = V3::UnitX(), y = V3::UnitY(), z = V3::UnitZ();
  // Row 0 (x > 0, strict) and row 4 (-x >= 0) are the only incompatible pair.
  const Rows rows = {x, y, z, V3(1, 1, 1), -x};
  const std::uint32_t strict = 0b00001;
  EXPECT_FALSE(strictly_feasible(rows, 0b11111, strict));
  EXPECT_TRUE(strictly_feasible(rows, 0b01111, strict));
  EXPECT_EQ(smallest_infeasible_subset(rows, 0b11111, strict), 0b10001u);
  // Without the strict flag the origin is feasible: nothing is incompatible.
  EXPECT_EQ(smallest_infeasible_subset(rows, 0b11111, 0), 0u);
  // A zero strict row can never be positive.
  const Rows zero_row = {V3::Zero(), y};
  EXPECT_EQ(smallest_infeasible_subset(zero_row, 0b11, 0b01), 0b01u);
  // Non-pointed subsets are handled: x > 0 with a half-space y >= 0 is feasible.
  EXPECT_TRUE(strictly_feasible(rows, 0b00011, strict));
}

}  // namespace
}  // namespace graspkit::mechanics
