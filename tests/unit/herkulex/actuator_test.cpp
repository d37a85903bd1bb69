// The `herkulex` actuator against the emulator: the lifecycle, all 9 joints reaching the paper
// grasp, limits refused and clamped, each injected fault's documented outcome (docs/servo.md),
// always ending with torque off in the emulator's registers.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <fstream>
#include <sstream>

#include "../../support/temp_dir.hpp"
#include "actuator_fixture.hpp"
#include "graspkit/herkulex/codec.hpp"

namespace graspkit::test {
namespace {

using ::testing::HasSubstr;
namespace hx = herkulex;

class HerkulexActuatorTest : public ::testing::Test {
 protected:
  void SetUp() override { emulator_.start(); }
  std::shared_ptr<Actuator> make(std::map<std::string, ParamValue> with = {}) {
    with.emplace("port", emulator_.port_path());
    return make_herkulex(with);
  }
  // Configured, active, and moving to the paper grasp over `duration_s`.
  std::shared_ptr<Actuator> moving(double duration_s, std::map<std::string, ParamValue> with = {}) {
    auto a = make(std::move(with));
    a->configure(reference_setup());
    a->activate();
    a->command({paper_grasp_q(), duration_s});
    return a;
  }
  hx::Emulator emulator_{hx::EmulatorOptions{}};
};

TEST_F(HerkulexActuatorTest, ReachesThePaperGraspAndEndsTorqueOff) {
  TempDir out;
  auto a = make();
  a->configure(reference_setup(out.path()));
  EXPECT_TRUE(all_torque_off(emulator_));
  a->activate();
  for (int id = 1; id <= 9; ++id) EXPECT_TRUE(emulator_.torque_on(id)) << id;
  const auto q = paper_grasp_q();
  a->command({q, 0.2});
  JointState st = a->read();
  EXPECT_TRUE(st.busy);
  st = run_until_idle(*a);
  EXPECT_FALSE(st.busy);
  EXPECT_TRUE(st.faults.empty());
  const double half_count = 0.5 / 176.2947;
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(emulator_.position(i + 1), reference_count(i, q[i])) << "joint " << i;
    EXPECT_NEAR(st.q_rad[i], q[i], half_count + 1e-9) << "joint " << i;
  }
  const ExecutionReport r = a->report();
  EXPECT_EQ(r.status, StageStatus::kOk) << r.reason;
  const ReportValue* e = field(r, "tracking_error_rad.f3_abduction");
  ASSERT_TRUE(e);
  EXPECT_LE(std::abs(std::get<double>(*e)), half_count + 1e-9);
  const ReportValue* csv = field(r, "csv");
  ASSERT_TRUE(csv);
  std::ifstream in(std::get<std::string>(*csv));
  std::string header;
  std::getline(in, header);
  EXPECT_THAT(header, HasSubstr("t_s,f1_abduction_cmd_rad,f1_abduction_read_rad"));
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_GE(rows, 3);  // the command and at least two reads
  a->deactivate();
  EXPECT_TRUE(all_torque_off(emulator_));
  EXPECT_GE(emulator_.stats().broadcast_torque_off, 1u);
}

TEST_F(HerkulexActuatorTest, MissingServoNamed) {
  hx::Emulator eight{hx::EmulatorOptions{.servo_count = 8}};
  eight.start();
  auto a = make_herkulex({{"port", eight.port_path()}, {"retries", std::int64_t{0}}});
  try {
    a->configure(reference_setup());
    FAIL() << "configure must fail";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("no answer from servo 9 (f3_flexion2)"));
    EXPECT_THAT(e.what(), HasSubstr("graspkit servo scan"));
  }
  EXPECT_EQ(a->state(), Actuator::State::kUnconfigured);
}

TEST_F(HerkulexActuatorTest, OutOfLimitsRefusedTorqueOff) {
  auto a = make();
  a->configure(reference_setup());
  a->activate();
  auto q = paper_grasp_q();
  q[0] = 0.9;  // f1_abduction upper limit 0.785398
  try {
    a->command({q, 0.2});
    FAIL() << "command must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(
        e.what(),
        HasSubstr(
            "joint f1_abduction (servo 1): target 0.9 rad is above its upper limit 0.785398"));
  }
  // The base class deactivated on the exception: torque is off and nothing moved.
  EXPECT_EQ(a->state(), Actuator::State::kInactive);
  EXPECT_TRUE(all_torque_off(emulator_));
  EXPECT_EQ(emulator_.goal(1), 512);
  EXPECT_EQ(emulator_.stats().s_jogs, 0u);
}

TEST_F(HerkulexActuatorTest, OutOfLimitsClamped) {
  auto q = paper_grasp_q();
  q[0] = 0.9;
  q[8] = -1.0;  // f3_flexion2 lower limit -0.349066, servo direction -1
  auto a = make({{"limit_policy", std::string("clamp")}});
  a->configure(reference_setup());
  a->activate();
  a->command({q, 0.1});
  EXPECT_TRUE(eventually([&] { return emulator_.goal(1) == 650 && emulator_.goal(9) == 573; }))
      << emulator_.goal(1) << " " << emulator_.goal(9);
  run_until_idle(*a);
  const ExecutionReport r = a->report();
  const ReportValue* notes = field(r, "notes");
  ASSERT_TRUE(notes);
  EXPECT_THAT(std::get<std::string>(*notes), HasSubstr("f1_abduction"));
  EXPECT_THAT(std::get<std::string>(*notes), HasSubstr("clamped"));
  a->deactivate();
  EXPECT_TRUE(all_torque_off(emulator_));
}

struct FaultCase {
  const char* name;
  int id;
  hx::Fault fault;
  const char* fault_text;  // empty: no fault expected
};

void PrintTo(const FaultCase& c, std::ostream* os) { *os << c.name; }

class HerkulexFaultTest : public HerkulexActuatorTest,
                          public ::testing::WithParamInterface<FaultCase> {};

// Injected mid-motion; docs/servo.md lists these outcomes.
TEST_P(HerkulexFaultTest, DocumentedOutcome) {
  const FaultCase& c = GetParam();
  auto a = moving(0.3);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  emulator_.inject(c.id, c.fault);
  JointState st = run_until_idle(*a);
  const ExecutionReport r = a->report();
  if (*c.fault_text == '\0') {
    EXPECT_TRUE(st.faults.empty()) << st.faults.front();
    EXPECT_EQ(r.status, StageStatus::kOk) << r.reason;
    a->deactivate();
  } else {
    ASSERT_FALSE(st.faults.empty());
    EXPECT_THAT(st.faults.front(), HasSubstr(c.fault_text));
    EXPECT_FALSE(st.busy);
    EXPECT_EQ(r.status, StageStatus::kFailed);
    EXPECT_THAT(r.reason, HasSubstr(c.fault_text));
    // Torque went off at the fault, before any deactivate(); further commands are refused.
    EXPECT_TRUE(eventually([&] { return all_torque_off(emulator_); }));
    EXPECT_THROW(a->command({paper_grasp_q(), 0.1}), std::runtime_error);
  }
  EXPECT_TRUE(eventually([&] { return all_torque_off(emulator_); }));
}

INSTANTIATE_TEST_SUITE_P(
    Faults, HerkulexFaultTest,
    ::testing::Values(
        FaultCase{"overload", 5, {hx::FaultKind::kOverload}, "servo 5 (f2_flexion1): overload"},
        FaultCase{"voltage_drop",
                  2,
                  {hx::FaultKind::kVoltageDrop, 0, 0, 5.0},
                  "servo 2 (f1_flexion1): input voltage"},
        FaultCase{"no_answer", 3, {hx::FaultKind::kNoAnswer}, "servo 3 (f1_flexion2): no answer"},
        FaultCase{"corrupt_checksum_always",
                  7,
                  {hx::FaultKind::kCorruptChecksum, 0},
                  "servo 7 (f3_abduction): no answer"},
        // Recovered by the bus: a retry, or bytes that come together within the timeout.
        FaultCase{"corrupt_checksum_once", 7, {hx::FaultKind::kCorruptChecksum, 1}, ""},
        FaultCase{"delayed_bytes", 4, {hx::FaultKind::kDelayedBytes, 0, 0.005}, ""}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(HerkulexActuatorTest, RecoveredFaultsAreReported) {
  auto a = moving(0.1);
  emulator_.inject(7, {hx::FaultKind::kCorruptChecksum, 1});
  run_until_idle(*a);
  const ExecutionReport r = a->report();
  const ReportValue* retries = field(r, "bus_retries");
  ASSERT_TRUE(retries);
  EXPECT_GE(std::get<double>(*retries), 1.0);
}

TEST_F(HerkulexActuatorTest, ErrorThatStaysSetRefusesConfigure) {
  emulator_.inject(6, {hx::FaultKind::kVoltageDrop, 0, 0, 5.0});
  auto a = make();
  try {
    a->configure(reference_setup());
    FAIL() << "configure must fail";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("servo 6 (f2_flexion2): input voltage"));
  }
  EXPECT_TRUE(all_torque_off(emulator_));
}

TEST_F(HerkulexActuatorTest, LineNoiseIsLoggedAndCleared) {
  auto a = moving(0.1);
  // A corrupted packet for servo 2 on the line: invalid packet + checksum error, not a stop.
  const int fd = ::open(emulator_.port_path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  auto bad = hx::encode_stat(2);
  bad[5] ^= 0x02;
  ASSERT_EQ(::write(fd, bad.data(), bad.size()), ssize_t(bad.size()));
  ::close(fd);
  ASSERT_TRUE(eventually([&] { return emulator_.ram(2, hx::ram::kStatusError) != 0; }));
  JointState st = run_until_idle(*a);
  EXPECT_TRUE(st.faults.empty());
  EXPECT_TRUE(eventually([&] { return emulator_.ram(2, hx::ram::kStatusError) == 0; }));
  const ExecutionReport report = a->report();  // field() points into it
  const ReportValue* seen = field(report, "status_bits_seen");
  ASSERT_TRUE(seen);
  EXPECT_THAT(std::get<std::string>(*seen), HasSubstr("servo 2 (f1_flexion1): invalid packet"));
  EXPECT_THAT(std::get<std::string>(*seen), HasSubstr("checksum error"));
}

TEST_F(HerkulexActuatorTest, DryRunPrintsPacketsAndOpensNothing) {
  auto a = make_herkulex({{"port", std::string("/dev/does-not-exist")}, {"dry_run", true}});
  ::testing::internal::CaptureStdout();
  a->configure(reference_setup());
  a->activate();
  a->command({paper_grasp_q(), 0.2});
  a->deactivate();
  const std::string out = ::testing::internal::GetCapturedStdout();
  // One S_JOG for 9 servos: 8 + 36 = 44 = 0x2C bytes, broadcast, playtime ceil(0.2 / 11.2 ms) = 18.
  EXPECT_THAT(out, HasSubstr("herkulex dry run: FF FF 2C FE 06"));
  std::istringstream lines(out);
  int s_jogs = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("FF FF 2C FE 06") != std::string::npos) {
      ++s_jogs;
      EXPECT_EQ(line.substr(line.find("FF FF 2C FE 06") + 21, 2), "12") << line;  // 18 ticks
    }
  }
  EXPECT_EQ(s_jogs, 1);
  // Torque off by broadcast: RAM_WRITE 52 0x00 to 0xFE.
  EXPECT_THAT(out, HasSubstr("FF FF 0A FE 03"));
}

TEST_F(HerkulexActuatorTest, RefusesWhenAJointStartsOutsideItsLimits) {
  emulator_.set_position(1, 700);  // f1_abduction: 188 counts = 1.066 rad > 0.785398
  auto a = make();
  a->configure(reference_setup());
  try {
    a->activate();
    FAIL() << "activate must fail";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("f1_abduction is at 1.0664 rad (count 700)"));
  }
  EXPECT_TRUE(all_torque_off(emulator_));
}

}  // namespace
}  // namespace graspkit::test
