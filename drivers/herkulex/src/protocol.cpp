#include "graspkit/herkulex/protocol.hpp"

#include <algorithm>
#include <iterator>

namespace graspkit::herkulex {

const char* to_string(Cmd cmd) {
  switch (cmd) {
    case Cmd::kEepWrite:
      return "EEP_WRITE";
    case Cmd::kEepRead:
      return "EEP_READ";
    case Cmd::kRamWrite:
      return "RAM_WRITE";
    case Cmd::kRamRead:
      return "RAM_READ";
    case Cmd::kIJog:
      return "I_JOG";
    case Cmd::kSJog:
      return "S_JOG";
    case Cmd::kStat:
      return "STAT";
    case Cmd::kRollback:
      return "ROLLBACK";
    case Cmd::kReboot:
      return "REBOOT";
  }
  return "?";
}

namespace {

std::string bits_text(std::uint8_t bits, const char* const (&names)[7]) {
  std::string out;
  for (int b = 0; b < 7; ++b) {
    if ((bits & (1u << b)) == 0) continue;
    if (!out.empty()) out += ", ";
    out += names[b];
  }
  if (bits & 0x80) out += out.empty() ? "reserved bit 0x80" : ", reserved bit 0x80";
  return out;
}

}  // namespace

std::string error_bits_text(std::uint8_t status_error) {
  static const char* const kNames[7] = {"input voltage",         "position limit", "temperature",
                                        "invalid packet",        "overload",       "driver fault",
                                        "EEP register distorted"};
  return bits_text(status_error, kNames);
}

std::string detail_bits_text(std::uint8_t status_detail) {
  static const char* const kNames[7] = {"moving",
                                        "in position",
                                        "checksum error",
                                        "unknown command",
                                        "register range exceeded",
                                        "garbage detected",
                                        "motor on"};
  return bits_text(status_detail, kNames);
}

bool is_supported_baud(int baud) {
  return std::find(std::begin(kBaudRates), std::end(kBaudRates), baud) != std::end(kBaudRates);
}

std::string supported_bauds_text() {
  std::string out;
  for (int b : kBaudRates) out += (out.empty() ? "" : ", ") + std::to_string(b);
  return out;
}

std::uint8_t baud_code(int baud) {
  switch (baud) {
    case 666666:
      return 0x02;
    case 500000:
      return 0x03;
    case 400000:
      return 0x04;
    case 250000:
      return 0x07;
    case 200000:
      return 0x09;
    case 115200:
      return 0x10;
    case 57600:
      return 0x22;
    default:
      return 0;
  }
}

}  // namespace graspkit::herkulex
