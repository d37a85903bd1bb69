#pragma once
// A serial port opened through termios: raw mode, 8N1, no flow control, non-blocking with
// poll(2) timeouts. Baud rates the servos support (protocol.hpp) are set with the standard
// constants where termios has one and with termios2/BOTHER otherwise (200000, 250000, 400000,
// 666666). On USB-serial adapters that support it the port asks for low latency
// (ASYNC_LOW_LATENCY: FTDI's 16 ms latency timer drops to 1 ms); a pseudo-terminal ignores that,
// which notes() says.
#include <string>
#include <vector>

#include "graspkit/herkulex/transport.hpp"

namespace graspkit::herkulex {

class SerialPort final : public Transport {
 public:
  // Throws std::runtime_error naming the device and the reason (errno text, unsupported baud).
  SerialPort(std::string device, int baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write_all(std::span<const std::uint8_t> bytes) override;
  std::size_t read_some(std::span<std::uint8_t> out, double timeout_s) override;
  int native_handle() const override { return fd_; }
  std::string description() const override;
  std::size_t drain_input() override;
  const std::vector<std::string>& notes() const { return notes_; }
  int baud() const { return baud_; }

 private:
  std::string device_;
  int baud_;
  int fd_ = -1;
  std::vector<std::string> notes_;
};

// termios2 path for rates without a B constant; in its own file because <asm/termbits.h>
// clashes with <termios.h>. Returns 0 or an errno value.
int set_custom_baud(int fd, int baud);

}  // namespace graspkit::herkulex
