#pragma once
// Turns torque off when the process is killed by SIGINT, SIGTERM, SIGHUP or SIGQUIT while a
// guard is armed. Arming stores pre-encoded torque-off packets and the port's file descriptor
// in a fixed, process-wide slot table; the handler does nothing but write(2) those bytes
// (async-signal-safe: no allocation, no locks, no stdio), put back the previous disposition of
// the signal and raise it again, so the process still ends the way it would have (or the
// host's own handler runs next). Each packet was sent with one write(2) elsewhere too, so the
// handler's bytes never land inside another packet.
//
// Not covered: SIGKILL and power loss (nothing can run); a servo then keeps its last goal.
#include <cstddef>

#include "graspkit/herkulex/protocol.hpp"

namespace graspkit::herkulex {

class TorqueOffGuard {
 public:
  TorqueOffGuard() = default;
  ~TorqueOffGuard() { disarm(); }
  TorqueOffGuard(const TorqueOffGuard&) = delete;
  TorqueOffGuard& operator=(const TorqueOffGuard&) = delete;

  // Throws std::runtime_error if all slots are taken or the packets do not fit (kMaxBytes).
  void arm(int fd, const Bytes& packets);
  void disarm() noexcept;
  bool armed() const noexcept { return slot_ >= 0; }
  // The signal the handler last turned torque off for since the last arm(), 0 for none: torque
  // that went off for it is the guard's doing, not a servo fault.
  static int fired_signal() noexcept;

  static constexpr std::size_t kSlots = 8;
  static constexpr std::size_t kMaxBytes = 2048;

 private:
  int slot_ = -1;
};

// Torque free for the broadcast id, then for each id (a servo that missed the broadcast gets a
// second chance).
Bytes torque_off_packets(const std::vector<std::uint8_t>& ids);

}  // namespace graspkit::herkulex
