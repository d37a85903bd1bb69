// The host loop (core/execution/src/execution.cpp) against a fake actuator that logs every lifecycle call:
// the order of calls, the timeout, a stop request, a plugin that throws, and an infeasible plan.
#include <gtest/gtest.h>

#include <stdexcept>

#include "graspkit/execution/execution.hpp"
#include "graspkit/host/plugin_error.hpp"

namespace graspkit {
namespace {

class FakeActuator final : public Actuator {
 public:
  int busy_reads = 3;  // read() says busy this many times; < 0: forever
  bool throw_on_command = false;
  std::vector<std::string> calls;
  JointCommand last_command;
  ActuatorSetup setup;
  double clock = 0;

 protected:
  void on_configure(const ActuatorSetup& s) override {
    calls.push_back("configure");
    setup = s;
  }
  void on_activate() override { calls.push_back("activate"); }
  void on_command(const JointCommand& c) override {
    calls.push_back("command");
    if (throw_on_command) throw std::runtime_error("bus timeout");
    last_command = c;
  }
  JointState on_read() override {
    calls.push_back("read");
    JointState s;
    s.q_rad = last_command.q_rad;
    s.stamp_s = clock;
    s.busy = busy_reads < 0 || busy_reads-- > 0;
    return s;
  }
  void on_wait(double seconds) override {
    calls.push_back("wait");
    clock += seconds;
  }
  ExecutionReport on_report() override {
    calls.push_back("report");
    return {StageStatus::kOk, "", {{"converged", true}}, {}};
  }
  void on_deactivate() noexcept override { calls.push_back("deactivate"); }
};

PlanResult feasible_plan() {
  PlanResult p;
  p.feasible = true;
  p.hand = std::make_shared<const HandModel>();
  p.hand_file = "/hands/h.yaml";
  p.ik = IkResult{};
  p.ik->q_rad = {0.1, -0.2, 0.3};
  p.fingertip_targets_O = {Eigen::Vector3d(1, 2, 3)};
  return p;
}

TEST(ExecutionHost, RunsTheLifecycleInOrder) {
  FakeActuator a;
  ExecutionOptions o;
  o.duration_s = 0.7;
  const ExecutionResult r = execute_plan(feasible_plan(), a, "fake", o, "/tmp/out", "run1");
  const std::vector<std::string> expected = {"configure", "activate", "command",   "wait", "read",
                                             "wait",      "read",     "wait",      "read", "wait",
                                             "read",      "report",   "deactivate"};
  EXPECT_EQ(a.calls, expected);
  EXPECT_EQ(a.state(), Actuator::State::kInactive);
  EXPECT_TRUE(r.executed);
  EXPECT_EQ(r.status, StageStatus::kOk) << r.reason;
  EXPECT_EQ(r.samples.size(), 4u);
  EXPECT_DOUBLE_EQ(a.last_command.duration_s, 0.7);
  EXPECT_EQ(a.last_command.q_rad, (std::vector<double>{0.1, -0.2, 0.3}));
  EXPECT_EQ(a.setup.hand_file, "/hands/h.yaml");
  EXPECT_EQ(a.setup.output_dir, "/tmp/out");
  EXPECT_EQ(a.setup.run_name, "run1");
  EXPECT_EQ(r.max_final_joint_error_rad, 0.0);
  ASSERT_EQ(r.report.fields.size(), 1u);
}

TEST(ExecutionHost, TimesOutAndDeactivates) {
  FakeActuator a;
  a.busy_reads = -1;
  ExecutionOptions o;
  o.period_s = 0.01;
  o.timeout_s = 0.05;
  const ExecutionResult r = execute_plan(feasible_plan(), a, "fake", o, {}, "t");
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.status, StageStatus::kFailed);
  EXPECT_NE(r.reason.find("timeout"), std::string::npos) << r.reason;
  EXPECT_EQ(r.samples.size(), 5u);  // 5 polls of 0.01 s reach the 0.05 s timeout
  EXPECT_EQ(a.calls.back(), "deactivate");
  EXPECT_EQ(a.state(), Actuator::State::kInactive);
}

TEST(ExecutionHost, InfeasiblePlanIsNotExecuted) {
  FakeActuator a;
  PlanResult p = feasible_plan();
  p.feasible = false;
  p.reason = "forces: friction cone empty";
  const ExecutionResult r = execute_plan(p, a, "fake", {}, {}, "t");
  EXPECT_FALSE(r.executed);
  EXPECT_EQ(r.status, StageStatus::kInfeasible);
  EXPECT_NE(r.reason.find("not executed"), std::string::npos);
  EXPECT_NE(r.reason.find("friction cone empty"), std::string::npos);
  EXPECT_TRUE(a.calls.empty());
  p = feasible_plan();
  p.ik.reset();
  EXPECT_NE(execute_plan(p, a, "fake", {}, {}, "t").reason.find("stages.ik"), std::string::npos);
  EXPECT_TRUE(a.calls.empty());
}

TEST(ExecutionHost, StopRequestDeactivates) {
  FakeActuator a;
  a.busy_reads = -1;
  std::atomic<bool> stop{true};
  const ExecutionResult r = execute_plan(feasible_plan(), a, "fake", {}, {}, "t", &stop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.executed);
  EXPECT_EQ(r.status, StageStatus::kFailed);
  const std::vector<std::string> expected = {"configure", "activate", "report", "deactivate"};
  EXPECT_EQ(a.calls, expected);
  EXPECT_EQ(a.state(), Actuator::State::kInactive);
}

TEST(ExecutionHost, ThrowingPluginIsNamedAndLeftInactive) {
  FakeActuator a;
  a.throw_on_command = true;
  try {
    (void)execute_plan(feasible_plan(), a, "fake", {}, {}, "t");
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("plugin 'fake'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bus timeout"), std::string::npos) << e.what();
  }
  EXPECT_EQ(a.state(), Actuator::State::kInactive);
  EXPECT_EQ(a.calls.back(), "deactivate");
}

}  // namespace
}  // namespace graspkit
