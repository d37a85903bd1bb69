#include "graspkit/herkulex/stream_parser.hpp"

#include <algorithm>
#include <cstdio>

#include "graspkit/herkulex/codec.hpp"

namespace graspkit::herkulex {

void StreamParser::feed(std::span<const std::uint8_t> bytes) {
  // Compact once the consumed prefix dominates, so memory stays bounded by what is pending.
  if (head_ > 0 && head_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

ParseEvent StreamParser::discard(std::size_t n, std::string reason) {
  head_ += n;
  ParseEvent e;
  e.kind = ParseEvent::Kind::kDiscarded;
  e.discarded = n;
  e.reason = std::move(reason);
  return e;
}

std::optional<ParseEvent> StreamParser::next() {
  const std::size_t avail = buffer_.size() - head_;
  if (avail == 0) return std::nullopt;
  const std::uint8_t* p = buffer_.data() + head_;
  if (p[0] != kHeader) {
    const auto* end = p + avail;
    const auto* ff = std::find(p, end, kHeader);
    const std::size_t n = static_cast<std::size_t>(ff - p);
    return discard(n,
                   std::to_string(n) + " byte(s) before a header, starting with " + hex_byte(p[0]));
  }
  if (avail < 2) return std::nullopt;
  if (p[1] != kHeader) return discard(1, "0xFF not followed by 0xFF (got " + hex_byte(p[1]) + ")");
  if (avail < 3) return std::nullopt;
  const std::size_t size = p[2];
  if (size < kMinPacketSize || size > kMaxPacketSize) {
    return discard(1, "header with size byte " + hex_byte(p[2]) + " outside 7..223");
  }
  if (avail < size) return std::nullopt;
  std::string why;
  auto packet = decode_packet(std::span<const std::uint8_t>(p, size), &why);
  if (!packet) {
    auto e = discard(1, "header with bad packet: " + why);
    e.bad_checksum_id = p[3];
    return e;
  }
  head_ += size;
  ParseEvent e;
  e.kind = ParseEvent::Kind::kPacket;
  e.packet = std::move(*packet);
  return e;
}

std::optional<ParseEvent> StreamParser::expire() {
  const std::size_t avail = buffer_.size() - head_;
  if (avail == 0) return std::nullopt;
  const std::uint8_t* p = buffer_.data() + head_;
  // Drop the held start only up to the first complete packet that follows it inside the held
  // bytes, so an answer that arrived behind a truncated packet survives.
  std::size_t cut = avail;
  for (std::size_t k = 1; k + kMinPacketSize <= avail; ++k) {
    if (p[k] != kHeader || p[k + 1] != kHeader) continue;
    const std::size_t size = p[k + 2];
    if (size < kMinPacketSize || k + size > avail) continue;
    if (decode_packet(std::span<const std::uint8_t>(p + k, size))) {
      cut = k;
      break;
    }
  }
  std::string reason = "truncated packet: " + std::to_string(cut) + " byte(s)";
  if (avail >= 3) reason += " of " + std::to_string(p[2]);
  reason += " starting with " + hex_byte(p[0]);
  auto e = discard(cut, std::move(reason));
  if (head_ == buffer_.size()) clear();
  return e;
}

}  // namespace graspkit::herkulex
