#pragma once
// One Bus owns the transport to a chain of servos and does request/answer transactions with
// bounded time: each attempt waits timeout_s for the matching ACK; reads and STAT (idempotent)
// are retried up to `retries` times, writes are sent once (a repeated write may execute twice;
// callers verify writes by reading back). Everything unusual is counted and logged in stats():
// timeouts, retries, discarded bytes with the parser's reason, ACKs that answer nothing asked.
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "graspkit/herkulex/codec.hpp"
#include "graspkit/herkulex/stream_parser.hpp"
#include "graspkit/herkulex/transport.hpp"

namespace graspkit::herkulex {

struct BusOptions {
  double timeout_s = 0.025;  // per attempt
  int retries = 2;           // extra attempts for reads and STAT
};

struct BusStats {
  std::size_t packets_sent = 0;
  std::size_t bytes_sent = 0;
  std::size_t acks = 0;
  std::size_t retries = 0;
  std::size_t timeouts = 0;         // attempts without an answer
  std::size_t failed_requests = 0;  // requests that gave up after every attempt
  std::size_t discarded_bytes = 0;  // garbage, bad checksums, truncated packets
  std::size_t unexpected_packets = 0;
  std::deque<std::string> events;  // the most recent kMaxEvents, oldest first
  static constexpr std::size_t kMaxEvents = 64;
};

struct Status {
  std::uint8_t error = 0;
  std::uint8_t detail = 0;
};

class Bus {
 public:
  Bus(std::unique_ptr<Transport> transport, BusOptions options = {});

  // Sends without waiting for anything (writes, JOGs, broadcasts).
  void send(std::span<const std::uint8_t> packet);

  // Sends `packet` and waits for the ACK from `id` to `request` (reads: `len` bytes at
  // `addr`). Retries up to options().retries when `retry`. nullopt after the last attempt.
  std::optional<Ack> transact(std::span<const std::uint8_t> packet, std::uint8_t id, Cmd request,
                              bool retry, std::uint8_t addr = 0, std::uint8_t len = 0);

  std::optional<Status> stat(std::uint8_t id, bool retry = true);
  // The register bytes and the status that came with them.
  std::optional<Ack> ram_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len);
  std::optional<Ack> eep_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len);

  const BusStats& stats() const { return stats_; }
  const BusOptions& options() const { return options_; }
  Transport& transport() { return *transport_; }
  bool dry_run() const { return dry_run_; }
  // Seconds the bytes would take on the wire at `baud` (10 bits a byte: start, 8 data, stop).
  static double wire_time_s(std::size_t bytes, int baud) { return 10.0 * double(bytes) / baud; }

 private:
  void note(std::string event);
  void take_events(std::uint8_t id, Cmd request, std::uint8_t addr, std::uint8_t len,
                   std::optional<Ack>& found);

  std::unique_ptr<Transport> transport_;
  BusOptions options_;
  StreamParser parser_;
  BusStats stats_;
  bool dry_run_ = false;
};

}  // namespace graspkit::herkulex
