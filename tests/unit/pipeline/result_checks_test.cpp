// The host's checks of stage results (core/pipeline result_checks.hpp): valid results from the
// shipped mechanics pass, and each broken rule is refused with a message that locates it.
#include "graspkit/pipeline/result_checks.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <span>

#include "graspkit/kinematics/forward.hpp"
#include "graspkit/kinematics/hand_loader.hpp"
#include "graspkit/mechanics/max_psi_exact.hpp"
#include "graspkit/planning/max_psi_plan.hpp"
#include "graspkit/planning/spatial_plan.hpp"

namespace graspkit {
namespace {

using ::testing::HasSubstr;
using V3 = Eigen::Vector3d;

constexpr double kCheckNaN = std::numeric_limits<double>::quiet_NaN();

// The paper's pentagon (configs/paper_pentagon.yaml) and its three printed contacts (Sec. 6.1).
GraspProblem paper_problem() {
  GraspProblem p;
  p.contact_height_m = 0.028;
  p.prism.height_m = 0.1;
  p.prism.polygon_O_m = {{-0.0137, 0.0193},
                         {-0.0137, -0.0257},
                         {0.00227415046091570, -0.0266091298323270},
                         {0.0293108655353287, -0.00267676388528312},
                         {0.0283, 0.0193}};
  return p;
}

ContactSet paper_contacts() {
  ContactSet c;
  c.contacts = {{V3(0.0120, -0.0180, 0.028), V3(-0.663, 0.749, 0).normalized()},
                {V3(-0.0137, -0.00130, 0.028), V3(1, 0, 0)},
                {V3(0.00172, 0.0193, 0.028), V3(0, -1, 0)}};
  return c;
}

// The exact max-Psi plan (the exact_max_psi plugin's computation).
ForcePlan paper_plan(const GraspProblem& problem, const ContactSet& contacts) {
  const MaxPsiSetup setup = max_psi_setup(problem, contacts, 0.01);
  EXPECT_TRUE(setup.ok) << setup.reason;
  ForcePlan plan;
  fill_force_plan(setup.problem, mechanics::solve_max_psi_exact(setup.problem).f, 1e-9, plan);
  EXPECT_EQ(plan.status, StageStatus::kOk) << plan.reason;
  return plan;
}

ContactSelection selection_of(const ContactSet& set) {
  ContactSelection s;
  s.candidates = {set};
  return s;
}

TEST(ResultChecksContacts, ThePapersContactsPass) {
  EXPECT_EQ(check_contact_selection(paper_problem(), selection_of(paper_contacts()), 3), "");
}

TEST(ResultChecksContacts, EachBrokenRuleIsLocated) {
  const GraspProblem p = paper_problem();
  ContactSet set = paper_contacts();
  set.contacts.pop_back();
  EXPECT_EQ(check_contact_selection(p, selection_of(set), 3),
            "candidate 1 has 2 contacts for the hand's 3 fingers");

  set = paper_contacts();
  set.contacts[1].p_OC.y() = kCheckNaN;
  EXPECT_THAT(check_contact_selection(p, selection_of(set), 3),
              HasSubstr("candidate 1: contact 2 point (-0.0137, nan, 0.028) m is not finite"));

  set = paper_contacts();
  set.contacts[2].n_hat_O = V3(0, -1.00001, 0);  // 1e-5 off: ten times the tolerance
  EXPECT_THAT(check_contact_selection(p, selection_of(set), 3),
              HasSubstr("contact 3 normal has length 1.00001, not 1"));

  // Contact 2 lies on the edge x = -13.7 mm; 5 mm further out is off the object (1 mm allowed).
  set = paper_contacts();
  set.contacts[1].p_OC.x() -= 0.005;
  EXPECT_THAT(check_contact_selection(p, selection_of(set), 3),
              HasSubstr("candidate 1: contact 2 at (-18.7, -1.3, 28.0) mm is 5.00 mm off"));

  set = paper_contacts();
  set.contacts[1].n_hat_O = V3(-1, 0, 0);  // pointing out of the object
  EXPECT_THAT(check_contact_selection(p, selection_of(set), 3),
              HasSubstr("180 deg from the surface's"));

  set = paper_contacts();
  set.labels = {"a", "b"};
  EXPECT_THAT(check_contact_selection(p, selection_of(set), 3),
              HasSubstr("has 2 labels for 3 contacts"));

  // Without a hand any count will do, the same in every candidate.
  set = paper_contacts();
  set.contacts.pop_back();
  EXPECT_EQ(check_contact_selection(p, selection_of(set), 0), "");
  ContactSelection mixed = selection_of(set);
  mixed.candidates.push_back(paper_contacts());
  EXPECT_EQ(check_contact_selection(p, mixed, 0), "candidate 2 has 3 contacts, candidate 1 has 2");

  // A later candidate is checked too.
  set = paper_contacts();
  set.labels = {"a", "b"};
  ContactSelection two = selection_of(paper_contacts());
  two.candidates.push_back(set);
  EXPECT_THAT(check_contact_selection(p, two, 3), HasSubstr("candidate 2 has 2 labels"));
}

TEST(ResultChecksForces, TheExactMaxPsiPlanPasses) {
  const GraspProblem p = paper_problem();
  EXPECT_EQ(check_force_plan(p, paper_contacts(), paper_plan(p, paper_contacts())), "");
}

TEST(ResultChecksForces, EachBrokenRuleIsLocatedWithItsNumbers) {
  const GraspProblem p = paper_problem();
  const ContactSet c = paper_contacts();
  const ForcePlan good = paper_plan(p, c);

  ForcePlan plan = good;
  plan.tangential_n.pop_back();
  EXPECT_EQ(check_force_plan(p, c, plan), "tangential_n has 2 entries for 3 contacts");

  plan = good;
  plan.normal_n[1] = -0.5;
  EXPECT_EQ(check_force_plan(p, c, plan), "contact 2 normal force -0.5 N is negative");

  plan = good;
  plan.normal_n[0] = kCheckNaN;
  EXPECT_EQ(check_force_plan(p, c, plan), "contact 1 normal force nan N is not finite");

  plan = good;
  plan.normal_n[2] = 5.5;
  EXPECT_EQ(check_force_plan(p, c, plan), "contact 3 normal force 5.5 N is above f_max = 5 N");

  // |t| = 3 N > mu n = 0.5 x n_1, n_1 <= f_max = 5 N.
  plan = good;
  plan.tangential_n[0] = -3.0;
  EXPECT_THAT(check_force_plan(p, c, plan),
              HasSubstr("contact 1 is outside its friction cone: |t| = 3 N > mu n = 0.5 x "));

  // Consistent vectors, inside the cone, below f_max, but 0.1 N more on finger 1: the net force
  // is 0.1 n_hat_1 = (-0.0663, 0.0749) N (normalised: |(-0.663, 0.749)| = 1.000285).
  plan = good;
  plan.normal_n[0] += 0.1;
  plan.force_O_n[0] += 0.1 * c.contacts[0].n_hat_O;
  EXPECT_THAT(check_force_plan(p, c, plan),
              HasSubstr("the forces are not in equilibrium: net force (-0.0663, 0.0749, 0) N"));

  plan = good;
  plan.force_O_n[2] += V3(0, 0, 0.01);
  EXPECT_THAT(check_force_plan(p, c, plan), HasSubstr("contact 3 force_O_n ("));
  EXPECT_THAT(check_force_plan(p, c, plan), HasSubstr("0.01) N is not n n_hat + t t_hat"));
  EXPECT_THAT(check_force_plan(p, c, plan), HasSubstr("0) N (off by 0.01 N)"));
}

// Spatial: the pentagon as a 48.1 g solid held against gravity, soft torsion (spatial_max_psi).
struct SpatialCase {
  GraspProblem problem = paper_problem();
  ContactSet contacts = paper_contacts();
  ForcePlan plan;
  SpatialCase() {
    problem.model = GraspModel::kSpatial;
    problem.object_mass_kg = 0.0481;
    problem.p_OBcm_m = V3(0.005, -0.002, 0.05);
    plan = distribute_spatial(problem, contacts, 0.01, mechanics::SpatialObjective::kMaxPsi, false,
                              "test");
    EXPECT_EQ(plan.status, StageStatus::kOk) << plan.reason;
  }
};

TEST(ResultChecksForces, TheSpatialMaxPsiPlanWithGravityAndTorsionPasses) {
  const SpatialCase s;
  EXPECT_EQ(check_force_plan(s.problem, s.contacts, s.plan), "");
}

TEST(ResultChecksForces, SpatialRulesAreChecked) {
  const SpatialCase s;
  // Without the weight the fingers' forces no longer balance: 0.0481 kg x 9.81 = 0.472 N of
  // net force upwards is left.
  GraspProblem weightless = s.problem;
  weightless.object_mass_kg = 0.0;
  const std::string unbalanced = check_force_plan(weightless, s.contacts, s.plan);
  EXPECT_THAT(unbalanced, HasSubstr("the forces are not in equilibrium: net force ("));
  EXPECT_THAT(unbalanced, HasSubstr(", 0.472) N"));
  EXPECT_THAT(unbalanced, HasSubstr("> 1e-09)"));

  ForcePlan plan = s.plan;
  plan.torsion_nm.pop_back();
  EXPECT_EQ(check_force_plan(s.problem, s.contacts, plan),
            "torsion_nm has 2 entries for 3 contacts");

  // Torsion beyond the soft finger's ellipse: |m| / e alone exceeds mu n.
  plan = s.plan;
  const double depth_m = std::sqrt(plan.normal_n[0] / s.problem.fingertip.stiffness_n_per_m2);
  plan.torsion_nm[0] = 2.0 * s.problem.friction * plan.normal_n[0] *
                       mechanics::torsion_lever_m(s.problem.fingertip.radius_m, depth_m);
  EXPECT_THAT(check_force_plan(s.problem, s.contacts, plan), HasSubstr("contact 1 is "));
  EXPECT_THAT(check_force_plan(s.problem, s.contacts, plan),
              HasSubstr("N outside its friction cone (soft-finger, with torsion)"));

  plan = s.plan;
  std::swap(plan.tangent_frame_O[1][0], plan.tangent_frame_O[1][1]);
  EXPECT_THAT(check_force_plan(s.problem, s.contacts, plan),
              HasSubstr("contact 2 tangent frame t1 (0.0000, 0.0000, 1.0000)"));

  plan = s.plan;
  plan.tangential_n[2] += 0.1;
  EXPECT_THAT(check_force_plan(s.problem, s.contacts, plan), HasSubstr("contact 3 tangential_n"));
}

TEST(ResultChecksIndex, FinitePrimaryAndOneEntryPerContact) {
  const ContactSet c = paper_contacts();
  IndexReport r;
  r.primary = "psi";
  r.scalars = {{"psi", 0.0018}, {"spread", std::numeric_limits<double>::infinity()}};
  r.per_contact["phi"] = {1.0, 2.0, 3.0};
  r.curves.push_back({"dr", "theta", {0.0, 0.1}, {{1, 2}, {3, 4}, {5, 6}}});
  EXPECT_EQ(check_index_report(c, r), "");  // only the primary scalar must be finite

  IndexReport bad = r;
  bad.scalars["psi"] = kCheckNaN;
  EXPECT_EQ(check_index_report(c, bad), "primary scalar psi = nan is not finite");
  bad.scalars["psi"] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_index_report(c, bad), "primary scalar psi = -inf is not finite");
  bad = r;
  bad.primary = "epsilon";
  EXPECT_EQ(check_index_report(c, bad), "primary scalar 'epsilon' is not among its scalars");
  bad.primary.clear();
  EXPECT_THAT(check_index_report(c, bad), HasSubstr("names no primary scalar"));
  bad = r;
  bad.per_contact["phi"].pop_back();
  EXPECT_EQ(check_index_report(c, bad), "per-contact 'phi' has 2 values for 3 contacts");
  bad = r;
  bad.curves[0].y[1].push_back(7);
  EXPECT_EQ(check_index_report(c, bad), "curve 'dr' row 2 has 3 values for 2 x values");
}

// With declared outputs (IndexEvaluator 1.2) the report must match them: the declared primary,
// and nothing reported that is not declared (a declared value may be absent). Without a
// declaration the same reports pass.
TEST(ResultChecksIndex, ReportsMatchTheDeclaredOutputs) {
  const ContactSet c = paper_contacts();
  IndexReport r;
  r.primary = "psi";
  r.scalars = {{"psi", 0.0018}, {"psi_finger", 2}};
  r.per_contact["phi"] = {1.0, 2.0, 3.0};
  std::vector<OutputInfo> declared(4);
  declared[0] = {"psi", OutputKind::kScalar, "m rad", "", true, Better::kLarger};
  declared[1] = {"psi_finger", OutputKind::kScalar, "1", "", false, Better::kNone};
  declared[2] = {"phi", OutputKind::kPerContact, "m rad", "", false, Better::kNone};
  declared[3] = {"spare", OutputKind::kScalar, "N", "", false, Better::kNone};  // not reported
  EXPECT_EQ(check_index_report(c, r, declared), "");

  IndexReport bad = r;
  bad.scalars["extra"] = 1.0;
  EXPECT_EQ(check_index_report(c, bad, declared),
            "reports scalar 'extra', which its outputs (kOutputs) do not declare");
  EXPECT_EQ(check_index_report(c, bad), "");  // undeclared: no such rule
  bad = r;
  bad.per_contact["psi"] = {1.0, 2.0, 3.0};  // declared as a scalar, not per contact
  EXPECT_EQ(check_index_report(c, bad, declared),
            "reports per-contact 'psi', which its outputs (kOutputs) do not declare");
  bad = r;
  bad.scalars["spare"] = 1.0;
  bad.primary = "spare";
  EXPECT_EQ(check_index_report(c, bad, declared),
            "names 'spare' as its primary scalar, but declares 'psi' as the primary");
  EXPECT_EQ(output_unit(declared, "phi", OutputKind::kPerContact), "m rad");
  EXPECT_EQ(output_unit(declared, "phi", OutputKind::kScalar), "?");
  EXPECT_EQ(output_unit({}, "psi", OutputKind::kScalar), "?");
}

// The reference hand (configs/hands) at mid-range joints; the targets are its own fingertips,
// so the answer is exact.
struct IkCase {
  IkRequest request;
  IkResult result;
  IkCase() {
    const kinematics::HandLoadResult loaded =
        kinematics::load_hand(GRASPKIT_SOURCE_DIR "/configs/hands/reference_hand.yaml");
    request.hand = std::make_shared<const HandModel>(loaded.hand);
    for (const FingerModel& finger : request.hand->fingers) {
      std::vector<double> q;
      for (const JointModel& joint : finger.joints)
        q.push_back(0.5 * (joint.lower_rad + joint.upper_rad));
      request.p_HF_targets.push_back(kinematics::fingertip_position(finger, q));
      result.q_rad.insert(result.q_rad.end(), q.begin(), q.end());
      result.reachable.push_back(true);
      result.residual_m.push_back(0.0);
    }
  }
};

TEST(ResultChecksIk, ExactAnglesPassAndEachBrokenRuleIsLocated) {
  const IkCase k;
  EXPECT_EQ(check_ik_result(k.request, k.result, 1e-6), "");

  IkResult r = k.result;
  r.q_rad.pop_back();
  EXPECT_EQ(check_ik_result(k.request, r, 1e-6),
            "returned 8 joint angles for a hand with 9 joints");

  r = k.result;
  r.residual_m.pop_back();
  EXPECT_EQ(check_ik_result(k.request, r, 1e-6), "returned 2 residuals for 3 fingers");

  const JointModel& joint = k.request.hand->fingers[1].joints[0];
  r = k.result;
  r.q_rad[3] = joint.upper_rad + 0.01;
  EXPECT_THAT(check_ik_result(k.request, r, 1e-6),
              HasSubstr("finger 2 joint '" + joint.name + "' angle"));
  EXPECT_THAT(check_ik_result(k.request, r, 1e-6), HasSubstr("is outside its limits"));

  r = k.result;
  r.reachable[2] = false;
  EXPECT_EQ(check_ik_result(k.request, r, 1e-6), "status ok, but finger 3 is marked unreachable");

  // Finger 1's targets moved 2 mm: FK of the same angles misses by 2 mm (0.001 mm allowed by
  // the stage's reach_tolerance, plus kFingertipTolerance_m).
  IkRequest moved = k.request;
  moved.p_HF_targets[0].x() += 0.002;
  EXPECT_THAT(check_ik_result(moved, k.result, 1e-6), HasSubstr("2 mm from its target"));
  // A larger declared reach_tolerance accepts it, when the residual claims the miss.
  IkResult claimed = k.result;
  claimed.residual_m[0] = 0.002;
  EXPECT_EQ(check_ik_result(moved, claimed, 0.003), "");

  r = k.result;
  r.residual_m[1] = 0.0005;
  EXPECT_EQ(check_ik_result(k.request, r, 1e-6),
            "finger 2: claims residual 0.5 mm, but forward kinematics of the returned angles is 0 "
            "mm from the target");
}

TEST(ResultChecksActuator, ReportFieldsNamedOnceAndFinite) {
  ExecutionReport r;
  r.fields = {{"converged", true},
              {"held", std::monostate{}},
              {"csv", std::string("a.csv")},
              {"final_position_error_m", 1e-4}};
  EXPECT_EQ(check_execution_report(r), "");
  ExecutionReport bad = r;
  bad.fields[3].second = kCheckNaN;
  EXPECT_EQ(check_execution_report(bad),
            "report field 'final_position_error_m' = nan is not finite");
  bad = r;
  bad.fields.emplace_back("", 1.0);
  EXPECT_EQ(check_execution_report(bad), "report field 5 has no name");
  bad = r;
  bad.fields.emplace_back("held", false);
  EXPECT_EQ(check_execution_report(bad), "report field 'held' appears twice");
}

TEST(ResultChecks, TheViolationNamesStagePluginAndLibrary) {
  const StageInfo stage{"forces", "bad_forces", "/somewhere/lib/libfixture_x.so", {}, {}};
  EXPECT_EQ(plugin_violation(stage, "contact 2 normal force -0.5 N is negative"),
            "forces plugin 'bad_forces' (libfixture_x.so): contact 2 normal force -0.5 N is "
            "negative");
}

}  // namespace
}  // namespace graspkit
