#pragma once
// Splits a byte stream into packets. Bytes that cannot start a valid packet are discarded with
// a reason, one byte at a time from the failed start, so a packet that follows garbage or a
// truncated packet (even inside the bytes the truncated one claimed) is still found. A candidate
// is only accepted when its size byte, both checksums (7 + 7 bits) and the cs1/cs2 complement
// agree, so garbage passes for a packet rarely (about 1 in 2^14 tries for random bytes).
//
// A partial packet waits for more bytes; expire() drops it (call it when the line has been quiet
// longer than a servo's garbage-check period, or when a read times out).
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "graspkit/herkulex/codec.hpp"

namespace graspkit::herkulex {

struct ParseEvent {
  enum class Kind { kPacket, kDiscarded };
  Kind kind = Kind::kPacket;
  Packet packet;              // kPacket
  std::size_t discarded = 0;  // kDiscarded: how many bytes
  std::string reason;         // kDiscarded: why, naming the first byte
  // kDiscarded: the id byte when the bytes were a whole candidate packet whose checksum failed
  // (a servo flags a checksum error only for packets addressed to it), else -1.
  int bad_checksum_id = -1;
};

class StreamParser {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  // The next packet or discard, or nullopt when more bytes are needed.
  std::optional<ParseEvent> next();
  // Drops a held partial packet (nullopt if nothing is held).
  std::optional<ParseEvent> expire();
  std::size_t pending() const { return buffer_.size() - head_; }
  void clear() {
    buffer_.clear();
    head_ = 0;
  }

 private:
  ParseEvent discard(std::size_t n, std::string reason);
  Bytes buffer_;
  std::size_t head_ = 0;
};

}  // namespace graspkit::herkulex
