#pragma once
// The paper's worked example (Sec. 6, method.md): its three contacts as printed, the first normal
// normalised (|(-0.663, 0.749)| = 1.000285 as printed), for tests and benchmarks.
#include "graspkit/mechanics/planar_contacts.hpp"

namespace graspkit::test {

inline mechanics::PlanarContacts paper_contacts() {
  mechanics::PlanarContacts c;
  c.p_OC = {Eigen::Vector2d(0.0120, -0.0180), Eigen::Vector2d(-0.0137, -0.00130),
            Eigen::Vector2d(0.00172, 0.0193)};
  c.n_hat = {Eigen::Vector2d(-0.663, 0.749).normalized(), Eigen::Vector2d(1, 0),
             Eigen::Vector2d(0, -1)};
  return c;
}

}  // namespace graspkit::test
