#pragma once
// The host's checks of what a stage plugin returns against its interface's contract
// (docs/writing-plugins.md, "What the host checks"). The pipeline runs them right after each
// stage returns a result with status ok; a violation turns the plan into a failed plan whose
// reason names the plugin and the condition, with the numbers, instead of `feasible yes` with
// NaN joint targets or a failure later that names nobody.
//
// Every check returns "" when the result keeps the contract, else the first violation as one
// sentence ("contact 2 normal force -0.5 N is negative"); plugin_violation() prefixes it with
// the stage, the plugin's class and its library.
#include <string>

#include "graspkit/interfaces.hpp"
#include "graspkit/pipeline/pipeline.hpp"

namespace graspkit {

// | |n_hat| - 1 | of a contact normal.
inline constexpr double kUnitNormalTolerance = 1e-6;
// Forces (N): bounds 0 <= n_i <= f_max, friction cones, and force_O_n against n, t and the frame.
// Measured on every cell of configs/compare_paper.yaml and compare_spatial.yaml and every plan
// config (1314 plans, all shipped ForceDistributors), the worst was 3.6e-15 N past f_max, 3.1e-15
// N outside a cone and 6.3e-16 N between force_O_n and its parts: 1e-6 N leaves eight orders.
inline constexpr double kForceTolerance_n = 1e-6;
// |G x + w_ext| / (|G|_F |x| + |w_ext|) (mechanics::spatial_equilibrium_residual, gravity
// included for spatial problems). The shipped planners project onto exact equilibrium or keep it
// in every iterate: the worst of the same 1314 plans was 2.7e-16, so 1e-9 leaves six orders of
// margin and still refuses any force set a planner did not balance.
inline constexpr double kEquilibriumTolerance = 1e-9;
inline constexpr double kFrameTolerance = 1e-6;
// IK: joint limits (rad), and |FK(q) - target| (m) beyond the stage's own reach_tolerance;
// also how far the claimed residual_m may differ from |FK(q) - target|.
inline constexpr double kJointLimitTolerance_rad = 1e-9;
inline constexpr double kFingertipTolerance_m = 1e-6;

// "forces plugin 'bad_forces' (libfixture_x.so): " + condition.
std::string plugin_violation(const StageInfo& stage, const std::string& condition);

// Every candidate: contacts, as many as the hand has fingers (`hand_fingers`; without a hand,
// 0, as many as the first candidate has), finite points, unit normals, labels empty or one per
// contact; on the object: spatial problems through check_spatial_contacts (the mesh or the
// prism), planar ones against the cross-section prism
// (check_prism_contacts) when it has a polygon.
std::string check_contact_selection(const GraspProblem& problem, const ContactSelection& selection,
                                    std::size_t hand_fingers);

// One entry per contact in normal_n, tangential_n, force_O_n (and, for spatial problems,
// tangential_2d_n, tangent_frame_O, torsion_nm); finite values; 0 <= n_i <= f_max; the friction
// cone (planar |t_i| <= mu n_i, spatial mechanics::cone_violation_n: the elliptic soft-finger
// cone with torsion soft); equilibrium within kEquilibriumTolerance; force_O_n = n_i n_hat_i +
// t_i t_hat_i (spatial: t1 t1_hat + t2 t2_hat, with the frame of mechanics::tangent_frame).
// `contacts` has passed check_contact_selection.
std::string check_force_plan(const GraspProblem& problem, const ContactSet& contacts,
                             const ForcePlan& plan);

// The primary scalar named, present and finite; per-contact arrays and curve rows one per
// contact, curve rows as long as x. When the class declares outputs (`declared` non-empty,
// IndexEvaluator 1.2): the primary is the declared one, and every scalar and per-contact value
// reported is declared. A violation fails the plan like every other check: a value without a
// declaration would be printed with a unit and a direction nobody stated.
std::string check_index_report(const ContactSet& contacts, const IndexReport& report,
                               const std::vector<OutputInfo>& declared = {});

// Sizes (q_rad one per joint of the hand, reachable and residual_m one per finger), every finger
// reachable, q within the joint limits, |FK(q) - target| within reach_tolerance_m +
// kFingertipTolerance_m and within kFingertipTolerance_m of the claimed residual_m.
std::string check_ik_result(const IkRequest& request, const IkResult& result,
                            double reach_tolerance_m);

// The IK stage's reach_tolerance parameter when it declares one (kinematics::kReachToleranceParam),
// else 0.
double stage_reach_tolerance(const StageInfo& stage);

// Every report field named (non-empty, no name twice) and every number finite.
std::string check_execution_report(const ExecutionReport& report);

}  // namespace graspkit
