#pragma once
// The byte pipe a Bus talks through: a serial port, or a dry run that prints what it would send.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

namespace graspkit::herkulex {

class Transport {
 public:
  virtual ~Transport();
  // Writes every byte or throws std::runtime_error naming the device.
  virtual void write_all(std::span<const std::uint8_t> bytes) = 0;
  // Reads what is available, waiting at most timeout_s for the first byte; 0 on timeout.
  virtual std::size_t read_some(std::span<std::uint8_t> out, double timeout_s) = 0;
  // The file descriptor a signal handler may write(2) to, or -1.
  virtual int native_handle() const { return -1; }
  // Discards unread input (stale answers) without waiting; returns how many bytes.
  virtual std::size_t drain_input() { return 0; }
  virtual std::string description() const = 0;
};

// Prints every packet as one hex line (prefix + bytes) and never receives anything.
class DryRunTransport final : public Transport {
 public:
  explicit DryRunTransport(std::FILE* out, std::string prefix = "tx ")
      : out_(out), prefix_(std::move(prefix)) {}
  void write_all(std::span<const std::uint8_t> bytes) override;
  std::size_t read_some(std::span<std::uint8_t>, double) override { return 0; }
  std::string description() const override { return "dry run"; }

 private:
  std::FILE* out_;
  std::string prefix_;
};

}  // namespace graspkit::herkulex
