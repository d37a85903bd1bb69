// ContactSelector `fixed`: the contacts are written in the config.
#include <cmath>
#include <string>

#include "graspkit/plugin.hpp"

namespace graspkit::plugins {
namespace {

class FixedContacts final : public ContactSelector {
 public:
  static constexpr ParamDecl kParams[] = {
      {.name = "points",
       .type = ParamType::kMatrix,
       .default_yaml = nullptr,
       .unit = "m",
       .doc = "contact points [[x, y], ...] or [[x, y, z], ...] in the object frame; a missing z "
              "is grasp.contact_height"},
      {.name = "normals",
       .type = ParamType::kMatrix,
       .default_yaml = nullptr,
       .doc = "normals into the object, one per point, any length (normalised)"},
  };

  explicit FixedContacts(const Params& params) {
    const ParamMatrix& points = params.get_matrix("points");
    const ParamMatrix& normals = params.get_matrix("normals");
    if (points.empty()) throw ParamError("points", "needs at least one contact point");
    if (normals.size() != points.size()) {
      throw ParamError("normals", "has " + std::to_string(normals.size()) +
                                      " rows but points has " + std::to_string(points.size()));
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& p = points[i];
      const auto& n = normals[i];
      if (p.size() != 2 && p.size() != 3) {
        throw ParamError("points", "row " + std::to_string(i) + " has " + std::to_string(p.size()) +
                                       " numbers; a point is [x, y] or [x, y, z]");
      }
      if (n.size() != 2 && n.size() != 3) {
        throw ParamError("normals", "row " + std::to_string(i) + " has " +
                                        std::to_string(n.size()) +
                                        " numbers; a normal is [x, y] or [x, y, z]");
      }
      Eigen::Vector3d normal(n[0], n[1], n.size() == 3 ? n[2] : 0.0);
      // Normals are directions: only a zero vector has none.
      if (!(normal.norm() > 1e-12)) {
        throw ParamError("normals", "row " + std::to_string(i) + " has zero length");
      }
      Row row;
      row.p = Eigen::Vector3d(p[0], p[1], p.size() == 3 ? p[2] : 0.0);
      row.has_z = p.size() == 3;
      row.n_hat = normal.normalized();
      rows_.push_back(row);
    }
  }

  // Contacts as written: nothing to rank or filter, so the context is not used.
  ContactSelection select(const GraspProblem& problem,
                          const SelectionContext& /*context*/) override {
    ContactSet set;
    for (const Row& row : rows_) {
      Contact c;
      c.p_OC = row.p;
      if (!row.has_z) c.p_OC.z() = problem.contact_height_m;
      c.n_hat_O = row.n_hat;
      set.contacts.push_back(c);
    }
    ContactSelection selection;
    selection.candidates.push_back(std::move(set));
    return selection;
  }

 private:
  struct Row {
    Eigen::Vector3d p;
    bool has_z = false;
    Eigen::Vector3d n_hat;
  };
  std::vector<Row> rows_;
};

}  // namespace
}  // namespace graspkit::plugins

GRASPKIT_PLUGIN_LIBRARY(GRASPKIT_CLASS(graspkit::plugins::FixedContacts, graspkit::ContactSelector,
                                       "fixed",
                                       "Contacts given in the config (points and normals)"))
