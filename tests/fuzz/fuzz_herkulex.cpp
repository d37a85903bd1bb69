// The HerkuleX stream parser and ACK decoder: bytes from a hostile serial line, fed in chunks
// (the first byte sets the chunk size), every packet found decoded as the answer to each kind
// of request.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "graspkit/herkulex/codec.hpp"
#include "graspkit/herkulex/stream_parser.hpp"

namespace hx = graspkit::herkulex;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 32;
  hx::StreamParser parser;
  auto drain = [&] {
    while (auto e = parser.next()) {
      if (e->kind != hx::ParseEvent::Kind::kPacket) continue;
      const hx::Packet& p = e->packet;
      std::string why;
      for (hx::Cmd cmd : {hx::Cmd::kStat, hx::Cmd::kRamRead, hx::Cmd::kEepRead, hx::Cmd::kRamWrite,
                          hx::Cmd::kSJog}) {
        (void)hx::decode_ack(p, p.id, cmd, &why, p.data.empty() ? 0 : p.data[0],
                             p.data.size() > 1 ? p.data[1] : 0);
      }
      (void)hx::decode_s_jog(p, &why);
      (void)hx::decode_i_jog(p, &why);
      // encode() refuses ids no servo or broadcast has (255) by contract; the parser may pass
      // such a packet on (decode_ack then refuses it).
      if (p.id <= hx::kBroadcastId) (void)hx::decode_packet(hx::encode(p), &why);
    }
  };
  for (std::size_t at = 1; at < size; at += chunk) {
    parser.feed(std::span<const std::uint8_t>(data + at, std::min(chunk, size - at)));
    drain();
  }
  (void)parser.expire();
  drain();
  return 0;
}
