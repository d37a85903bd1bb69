#pragma once
// HerkuleX protocol constants (DRS-0101/0201/0401/0601; ../shared/design/herkulex.md).
// Addresses are RAM addresses unless named kEep*; EEP addresses 0..47 mirror RAM at +6.
#include <cstdint>
#include <string>
#include <vector>

namespace graspkit::herkulex {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kHeader = 0xFF;
inline constexpr std::size_t kMinPacketSize = 7;    // header, size, id, cmd, cs1, cs2
inline constexpr std::size_t kMaxPacketSize = 223;  // longer packets may be dropped by servos
inline constexpr std::uint8_t kMaxServoId = 253;
inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kFactoryId = 0xFD;
inline constexpr std::uint8_t kAckBit = 0x40;  // an ACK's cmd is the request's cmd + 0x40

enum class Cmd : std::uint8_t {
  kEepWrite = 0x01,
  kEepRead = 0x02,
  kRamWrite = 0x03,
  kRamRead = 0x04,
  kIJog = 0x05,
  kSJog = 0x06,
  kStat = 0x07,
  kRollback = 0x08,
  kReboot = 0x09,
};
const char* to_string(Cmd cmd);

namespace ram {
inline constexpr std::uint8_t kId = 0;
inline constexpr std::uint8_t kAckPolicy = 1;
inline constexpr std::uint8_t kAlarmLedPolicy = 2;
inline constexpr std::uint8_t kTorquePolicy = 3;
inline constexpr std::uint8_t kStatusError = 48;
inline constexpr std::uint8_t kStatusDetail = 49;
inline constexpr std::uint8_t kTorqueControl = 52;
inline constexpr std::uint8_t kLed = 53;
inline constexpr std::uint8_t kVoltage = 54;
inline constexpr std::uint8_t kTemperature = 55;
inline constexpr std::uint8_t kControlMode = 56;
inline constexpr std::uint8_t kTick = 57;
inline constexpr std::uint8_t kCalibratedPosition = 58;
inline constexpr std::uint8_t kAbsolutePosition = 60;
inline constexpr std::uint8_t kDifferentialPosition = 62;
inline constexpr std::uint8_t kPwm = 64;
inline constexpr std::uint8_t kAbsoluteGoalPosition = 68;
inline constexpr std::uint8_t kDesiredTrajectoryPosition = 70;
inline constexpr std::size_t kSize = 74;
}  // namespace ram

namespace eep {
inline constexpr std::uint8_t kModelNo1 = 0;
inline constexpr std::uint8_t kModelNo2 = 1;
inline constexpr std::uint8_t kBaudRate = 4;
inline constexpr std::uint8_t kRamMirrorOffset = 6;  // EEP a mirrors RAM a - 6 for a in 6..53
inline constexpr std::uint8_t kId = 6;
inline constexpr std::uint8_t kAckPolicy = 7;
inline constexpr std::size_t kSize = 54;
}  // namespace eep

enum AckPolicy : std::uint8_t { kAckNone = 0, kAckReads = 1, kAckAll = 2 };

enum TorqueControl : std::uint8_t { kTorqueFree = 0x00, kTorqueBrake = 0x40, kTorqueOn = 0x60 };

// status_error (RAM 48)
namespace error_bit {
inline constexpr std::uint8_t kInputVoltage = 0x01;
inline constexpr std::uint8_t kPositionLimit = 0x02;
inline constexpr std::uint8_t kTemperature = 0x04;
inline constexpr std::uint8_t kInvalidPacket = 0x08;
inline constexpr std::uint8_t kOverload = 0x10;
inline constexpr std::uint8_t kDriverFault = 0x20;
inline constexpr std::uint8_t kEepDistorted = 0x40;
}  // namespace error_bit

// status_detail (RAM 49)
namespace detail_bit {
inline constexpr std::uint8_t kMoving = 0x01;
inline constexpr std::uint8_t kInPosition = 0x02;
inline constexpr std::uint8_t kChecksumError = 0x04;
inline constexpr std::uint8_t kUnknownCommand = 0x08;
inline constexpr std::uint8_t kRangeExceeded = 0x10;
inline constexpr std::uint8_t kGarbage = 0x20;
inline constexpr std::uint8_t kMotorOn = 0x40;
}  // namespace detail_bit

// The set byte of a JOG entry. LED bits sit 2 places higher than in the LED register.
namespace jog_set {
inline constexpr std::uint8_t kStop = 0x01;
inline constexpr std::uint8_t kTurnMode = 0x02;
inline constexpr std::uint8_t kGreen = 0x04;
inline constexpr std::uint8_t kBlue = 0x08;
inline constexpr std::uint8_t kRed = 0x10;
inline constexpr std::uint8_t kInvalid = 0x20;
}  // namespace jog_set

inline constexpr double kTickS = 0.0112;  // playtime and RAM 57 tick unit
inline constexpr int kMaxPlaytimeTicks = 255;

// "input voltage, overload" etc.; empty for 0.
std::string error_bits_text(std::uint8_t status_error);
std::string detail_bits_text(std::uint8_t status_detail);

// Baud rates the servos support (EEP 4 codes), ascending.
inline constexpr int kBaudRates[] = {57600, 115200, 200000, 250000, 400000, 500000, 666666};
bool is_supported_baud(int baud);
std::string supported_bauds_text();  // "57600, 115200, ..."
// EEP 4 code for a baud rate; 0 when unsupported.
std::uint8_t baud_code(int baud);

}  // namespace graspkit::herkulex
