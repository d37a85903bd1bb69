// The bus against the emulator over a real pseudo-terminal: answers, ACK policy, broadcast,
// status bits for bad packets, motion, and each fault's effect on a transaction.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "graspkit/herkulex/bus.hpp"
#include "graspkit/herkulex/emulator.hpp"
#include "graspkit/herkulex/serial_port.hpp"

namespace hx = graspkit::herkulex;

namespace {

// Generous: the emulator thread competes with other tests (and ASan) for 2 cores.
constexpr double kTimeoutS = 0.2;

class BusOnEmulator : public ::testing::Test {
 protected:
  void SetUp() override {
    emulator_.start();
    bus_ =
        std::make_unique<hx::Bus>(std::make_unique<hx::SerialPort>(emulator_.port_path(), 115200),
                                  hx::BusOptions{kTimeoutS, 2});
  }
  // Waits (bounded) until `pred` holds: the emulator thread applies packets asynchronously.
  template <class Pred>
  bool eventually(Pred pred, double seconds = 2.0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (pred()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return pred();
  }
  void torque_on(std::uint8_t id) { bus_->send(hx::encode_torque(id, hx::kTorqueOn)); }

  hx::Emulator emulator_{hx::EmulatorOptions{}};
  std::unique_ptr<hx::Bus> bus_;
};

}  // namespace

TEST_F(BusOnEmulator, EveryServoAnswersStatAndModel) {
  for (int id = 1; id <= 9; ++id) {
    const auto st = bus_->stat(std::uint8_t(id));
    ASSERT_TRUE(st) << id;
    EXPECT_EQ(st->error, 0) << id;
    const auto model = bus_->eep_read(std::uint8_t(id), hx::eep::kModelNo1, 2);
    ASSERT_TRUE(model) << id;
    EXPECT_EQ(model->bytes[0], 0x02);  // DRS-0201
    EXPECT_EQ(model->bytes[1], 0x01);
  }
  EXPECT_FALSE(bus_->stat(20));
  EXPECT_EQ(bus_->stats().timeouts, 3u);  // 1 + 2 retries
  EXPECT_EQ(bus_->stats().failed_requests, 1u);
}

TEST_F(BusOnEmulator, AckPolicyAndBroadcast) {
  const std::uint8_t led[] = {0x01};
  const auto write = hx::encode_ram_write(2, hx::ram::kLed, led);
  // Factory policy 1: writes are not answered.
  EXPECT_FALSE(bus_->transact(write, 2, hx::Cmd::kRamWrite, false));
  const std::uint8_t all[] = {hx::kAckAll};
  bus_->send(hx::encode_ram_write(2, hx::ram::kAckPolicy, all));
  ASSERT_TRUE(eventually([&] { return emulator_.ram(2, hx::ram::kAckPolicy) == hx::kAckAll; }));
  EXPECT_TRUE(bus_->transact(write, 2, hx::Cmd::kRamWrite, false));
  // A broadcast write gets no answer even from a servo with policy 2, and reaches every servo.
  const auto bcast = hx::encode_torque(hx::kBroadcastId, hx::kTorqueOn);
  EXPECT_FALSE(bus_->transact(bcast, 2, hx::Cmd::kRamWrite, false));
  for (int id = 1; id <= 9; ++id) EXPECT_TRUE(emulator_.torque_on(id)) << id;
}

TEST_F(BusOnEmulator, ChecksumErrorAndGarbageSetStatusBits) {
  auto bad = hx::encode_stat(3);
  bad[5] ^= 0x02;
  bus_->send(bad);
  ASSERT_TRUE(eventually([&] { return emulator_.ram(3, hx::ram::kStatusError) != 0; }));
  EXPECT_EQ(emulator_.ram(3, hx::ram::kStatusError), hx::error_bit::kInvalidPacket);
  EXPECT_TRUE(emulator_.ram(3, hx::ram::kStatusDetail) & hx::detail_bit::kChecksumError);
  EXPECT_EQ(emulator_.ram(4, hx::ram::kStatusDetail) & hx::detail_bit::kChecksumError, 0);
  const std::uint8_t junk[] = {0x12, 0x34};
  bus_->send(junk);
  ASSERT_TRUE(eventually(
      [&] { return (emulator_.ram(7, hx::ram::kStatusDetail) & hx::detail_bit::kGarbage) != 0; }));
  const auto st = bus_->stat(7);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->error, hx::error_bit::kInvalidPacket);
  EXPECT_TRUE(st->detail & hx::detail_bit::kGarbage);
}

TEST_F(BusOnEmulator, MotionOverThePlaytimeAndStrayBits) {
  const hx::JogEntry e[] = {{600, 0, 1, 0}};
  bus_->send(hx::encode_s_jog(20, e));  // torque off: ignored
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(emulator_.goal(1), 512);
  torque_on(1);
  ASSERT_TRUE(eventually([&] { return emulator_.torque_on(1); }));
  bus_->send(hx::encode_s_jog(20, e));  // 20 ticks = 224 ms
  ASSERT_TRUE(eventually([&] { return emulator_.goal(1) == 600; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto ack = bus_->ram_read(1, hx::ram::kCalibratedPosition, 2);
  ASSERT_TRUE(ack);
  const int raw = ack->bytes[0] | (ack->bytes[1] << 8);
  // Real DRS-0201s answer e.g. raw 0x621F for count 543: bits 13 and 14, not only 0x1000.
  EXPECT_EQ(raw & 0xFC00, 0x6000) << "DRS-0201 read-backs carry the stray bits 0x6000";
  const int mid = raw & 0x3FF;
  EXPECT_GT(mid, 512);
  EXPECT_LT(mid, 600);
  EXPECT_TRUE(ack->status_detail & hx::detail_bit::kMoving);
  // The count reads 600 from 599.5 on, while still moving: wait for the in-position bit.
  std::optional<hx::Status> st;
  ASSERT_TRUE(eventually([&] {
    st = bus_->stat(1);
    return st && (st->detail & hx::detail_bit::kInPosition);
  }));
  EXPECT_FALSE(st->detail & hx::detail_bit::kMoving);
  EXPECT_TRUE(st->detail & hx::detail_bit::kMotorOn);
  EXPECT_EQ(emulator_.position(1), 600);
}

TEST_F(BusOnEmulator, FaultsSeenByTransactions) {
  emulator_.inject(1, {hx::FaultKind::kCorruptChecksum, 1});
  EXPECT_TRUE(bus_->stat(1));  // the retry gets a good answer
  EXPECT_EQ(bus_->stats().retries, 1u);
  EXPECT_GE(bus_->stats().discarded_bytes, 9u);

  emulator_.inject(2, {hx::FaultKind::kDelayedBytes, 0, 0.008});
  EXPECT_TRUE(bus_->stat(2));  // 8 ms apart, well within the timeout
  EXPECT_EQ(bus_->stats().retries, 1u);

  emulator_.inject(3, {hx::FaultKind::kDelayedBytes, 0, 2 * kTimeoutS});
  const std::size_t timeouts = bus_->stats().timeouts;  // 1 so far: the corrupted answer
  EXPECT_FALSE(bus_->stat(3, false));                   // the second half comes after the timeout
  EXPECT_EQ(bus_->stats().timeouts, timeouts + 1);

  emulator_.inject(4, {hx::FaultKind::kNoAnswer});
  EXPECT_FALSE(bus_->stat(4));
  torque_on(4);  // it still obeys
  EXPECT_TRUE(eventually([&] { return emulator_.torque_on(4); }));

  torque_on(5);
  ASSERT_TRUE(eventually([&] { return emulator_.torque_on(5); }));
  emulator_.inject(5, {hx::FaultKind::kOverload});
  auto st = bus_->stat(5);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->error, hx::error_bit::kOverload);
  EXPECT_FALSE(emulator_.torque_on(5));
  torque_on(5);  // latched: refused until the error is cleared
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(emulator_.torque_on(5));
  const std::uint8_t zero2[] = {0, 0};
  bus_->send(hx::encode_ram_write(5, hx::ram::kStatusError, zero2));
  torque_on(5);
  EXPECT_TRUE(eventually([&] { return emulator_.torque_on(5); }));

  emulator_.inject(6, {hx::FaultKind::kVoltageDrop, 0, 0, 5.0});
  auto v = bus_->ram_read(6, hx::ram::kVoltage, 1);
  ASSERT_TRUE(v);
  EXPECT_NEAR(0.074 * v->bytes[0], 5.0, 0.074);
  EXPECT_TRUE(v->status_error & hx::error_bit::kInputVoltage);
}

TEST_F(BusOnEmulator, RebootAppliesEepAndRollbackRestoresFactory) {
  const std::uint8_t new_id[] = {42};
  bus_->send(hx::encode_eep_write(9, hx::eep::kId, new_id));
  bus_->send(hx::encode_reboot(9));
  ASSERT_TRUE(eventually([&] { return static_cast<bool>(bus_->stat(42, false)); }));
  EXPECT_FALSE(bus_->stat(9, false));
  bus_->send(hx::encode_rollback(42, false, true));
  bus_->send(hx::encode_reboot(42));
  EXPECT_TRUE(eventually([&] { return static_cast<bool>(bus_->stat(hx::kFactoryId, false)); }));
}

TEST_F(BusOnEmulator, SerialPortBaudRates) {
  try {
    hx::SerialPort bad(emulator_.port_path(), 9600);
    FAIL() << "9600 is not a HerkuleX rate";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("baud 9600 is not a HerkuleX rate (57600, 115200"),
              std::string::npos)
        << e.what();
  }
  // 250000 has no B constant: set through termios2; a pty accepts it.
  hx::SerialPort custom(emulator_.port_path(), 250000);
  EXPECT_EQ(custom.baud(), 250000);
  EXPECT_FALSE(custom.notes().empty());  // a pty has no low-latency control
  try {
    hx::SerialPort missing("/nonexistent/ttyUSB9", 115200);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ttyUSB9: cannot open"), std::string::npos);
  }
}
