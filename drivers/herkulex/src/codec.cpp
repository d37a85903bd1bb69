#include "graspkit/herkulex/codec.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace graspkit::herkulex {
namespace {

void set_why(std::string* why, std::string text) {
  if (why) *why = std::move(text);
}

Bytes with_addr(std::uint8_t addr, std::span<const std::uint8_t> bytes) {
  Bytes data;
  data.reserve(bytes.size() + 2);
  data.push_back(addr);
  data.push_back(static_cast<std::uint8_t>(bytes.size()));
  data.insert(data.end(), bytes.begin(), bytes.end());
  return data;
}

bool is_read(Cmd c) { return c == Cmd::kRamRead || c == Cmd::kEepRead; }

}  // namespace

std::pair<std::uint8_t, std::uint8_t> checksums(std::uint8_t size, std::uint8_t id,
                                                std::uint8_t cmd,
                                                std::span<const std::uint8_t> data) {
  std::uint8_t x = size ^ id ^ cmd;
  for (std::uint8_t b : data) x ^= b;
  const std::uint8_t cs1 = x & 0xFE;
  const std::uint8_t cs2 = static_cast<std::uint8_t>(~cs1) & 0xFE;
  return {cs1, cs2};
}

Bytes encode(std::uint8_t id, std::uint8_t cmd, std::span<const std::uint8_t> data) {
  if (id > kBroadcastId) {
    throw std::invalid_argument("HerkuleX id " + std::to_string(id) + " is not 0..253 or 254");
  }
  const std::size_t size = kMinPacketSize + data.size();
  if (size > kMaxPacketSize) {
    throw std::invalid_argument("HerkuleX packet of " + std::to_string(size) +
                                " bytes is longer than " + std::to_string(kMaxPacketSize));
  }
  const auto [cs1, cs2] = checksums(static_cast<std::uint8_t>(size), id, cmd, data);
  // Sized once and filled in place: growing a 7-byte vector by insert() trips a false
  // -Warray-bounds in GCC 12 at -O3 (the release preset).
  Bytes out(size);
  const std::uint8_t head[kMinPacketSize] = {
      kHeader, kHeader, static_cast<std::uint8_t>(size), id, cmd, cs1, cs2};
  std::copy(std::begin(head), std::end(head), out.begin());
  std::copy(data.begin(), data.end(), out.begin() + kMinPacketSize);
  return out;
}

Bytes encode_stat(std::uint8_t id) { return encode(id, std::uint8_t(Cmd::kStat), {}); }

Bytes encode_ram_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len) {
  const std::uint8_t d[] = {addr, len};
  return encode(id, std::uint8_t(Cmd::kRamRead), d);
}

Bytes encode_eep_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len) {
  const std::uint8_t d[] = {addr, len};
  return encode(id, std::uint8_t(Cmd::kEepRead), d);
}

Bytes encode_ram_write(std::uint8_t id, std::uint8_t addr, std::span<const std::uint8_t> bytes) {
  return encode(id, std::uint8_t(Cmd::kRamWrite), with_addr(addr, bytes));
}

Bytes encode_eep_write(std::uint8_t id, std::uint8_t addr, std::span<const std::uint8_t> bytes) {
  return encode(id, std::uint8_t(Cmd::kEepWrite), with_addr(addr, bytes));
}

Bytes encode_rollback(std::uint8_t id, bool skip_id, bool skip_baud) {
  const std::uint8_t d[] = {std::uint8_t(skip_id ? 1 : 0), std::uint8_t(skip_baud ? 1 : 0)};
  return encode(id, std::uint8_t(Cmd::kRollback), d);
}

Bytes encode_reboot(std::uint8_t id) { return encode(id, std::uint8_t(Cmd::kReboot), {}); }

Bytes encode_torque(std::uint8_t id, TorqueControl mode) {
  const std::uint8_t d[] = {std::uint8_t(mode)};
  return encode_ram_write(id, ram::kTorqueControl, d);
}

namespace {
void check_jog(const JogEntry& e) {
  if (e.value > 0x7FFF) {
    throw std::invalid_argument("JOG value " + std::to_string(e.value) + " for id " +
                                std::to_string(e.id) + " does not fit 15 bits");
  }
  if (e.id > kMaxServoId) {
    throw std::invalid_argument("JOG entry id " + std::to_string(e.id) + " is not 0..253");
  }
}
}  // namespace

Bytes encode_s_jog(std::uint8_t playtime, std::span<const JogEntry> entries, std::uint8_t id) {
  Bytes data{playtime};
  for (const JogEntry& e : entries) {
    check_jog(e);
    data.insert(data.end(),
                {std::uint8_t(e.value & 0xFF), std::uint8_t(e.value >> 8), e.set, e.id});
  }
  return encode(id, std::uint8_t(Cmd::kSJog), data);
}

Bytes encode_i_jog(std::span<const JogEntry> entries, std::uint8_t id) {
  Bytes data;
  for (const JogEntry& e : entries) {
    check_jog(e);
    data.insert(data.end(), {std::uint8_t(e.value & 0xFF), std::uint8_t(e.value >> 8), e.set, e.id,
                             e.playtime});
  }
  return encode(id, std::uint8_t(Cmd::kIJog), data);
}

std::optional<std::vector<JogEntry>> decode_s_jog(const Packet& p, std::string* why) {
  if (p.cmd != std::uint8_t(Cmd::kSJog) || p.data.empty() || (p.data.size() - 1) % 4 != 0) {
    set_why(why, "S_JOG data of " + std::to_string(p.data.size()) + " bytes is not 1 + 4n");
    return std::nullopt;
  }
  std::vector<JogEntry> out;
  for (std::size_t i = 1; i + 4 <= p.data.size(); i += 4) {
    out.push_back(
        {std::uint16_t(p.data[i] | (p.data[i + 1] << 8)), p.data[i + 2], p.data[i + 3], p.data[0]});
  }
  return out;
}

std::optional<std::vector<JogEntry>> decode_i_jog(const Packet& p, std::string* why) {
  if (p.cmd != std::uint8_t(Cmd::kIJog) || p.data.empty() || p.data.size() % 5 != 0) {
    set_why(why, "I_JOG data of " + std::to_string(p.data.size()) + " bytes is not 5n");
    return std::nullopt;
  }
  std::vector<JogEntry> out;
  for (std::size_t i = 0; i + 5 <= p.data.size(); i += 5) {
    out.push_back({std::uint16_t(p.data[i] | (p.data[i + 1] << 8)), p.data[i + 2], p.data[i + 3],
                   p.data[i + 4]});
  }
  return out;
}

std::optional<Packet> decode_packet(std::span<const std::uint8_t> bytes, std::string* why) {
  if (bytes.size() < kMinPacketSize) {
    set_why(why, "truncated packet: " + std::to_string(bytes.size()) + " bytes, at least 7 needed");
    return std::nullopt;
  }
  if (bytes[0] != kHeader || bytes[1] != kHeader) {
    set_why(why,
            "bad header " + hex_byte(bytes[0]) + " " + hex_byte(bytes[1]) + ", expected 0xFF 0xFF");
    return std::nullopt;
  }
  const std::size_t size = bytes[2];
  if (size < kMinPacketSize || size > kMaxPacketSize) {
    set_why(why, "size byte " + std::to_string(size) + " is outside 7..223");
    return std::nullopt;
  }
  if (size != bytes.size()) {
    set_why(why, "size byte says " + std::to_string(size) + " bytes, the packet has " +
                     std::to_string(bytes.size()));
    return std::nullopt;
  }
  const auto data = bytes.subspan(kMinPacketSize);
  const auto [cs1, cs2] = checksums(bytes[2], bytes[3], bytes[4], data);
  if (bytes[5] != cs1 || bytes[6] != cs2) {
    set_why(why, "checksum " + hex_byte(bytes[5]) + " " + hex_byte(bytes[6]) + ", expected " +
                     hex_byte(cs1) + " " + hex_byte(cs2) + " (id " + std::to_string(bytes[3]) +
                     ")");
    return std::nullopt;
  }
  return Packet{bytes[3], bytes[4], Bytes(data.begin(), data.end())};
}

std::optional<Ack> decode_ack(const Packet& p, std::uint8_t id, Cmd request, std::string* why,
                              std::uint8_t addr, std::uint8_t len) {
  const std::uint8_t want_cmd = std::uint8_t(request) | kAckBit;
  if (p.cmd != want_cmd) {
    set_why(why, "cmd " + hex_byte(p.cmd) + " is not the ACK " + hex_byte(want_cmd) + " to " +
                     to_string(request));
    return std::nullopt;
  }
  if (p.id != id) {
    set_why(why, "ACK from id " + std::to_string(p.id) + ", expected id " + std::to_string(id));
    return std::nullopt;
  }
  Ack ack{p.id, request, 0, {}, 0, 0};
  if (is_read(request)) {
    if (p.data.size() != std::size_t(len) + 4 || p.data.size() < 4) {
      set_why(why, std::string(to_string(request)) + " ACK from id " + std::to_string(p.id) +
                       " carries " + std::to_string(p.data.size()) + " data bytes, expected " +
                       std::to_string(len + 4));
      return std::nullopt;
    }
    if (p.data[0] != addr || p.data[1] != len) {
      set_why(why, std::string(to_string(request)) + " ACK from id " + std::to_string(p.id) +
                       " is for address " + std::to_string(p.data[0]) + " length " +
                       std::to_string(p.data[1]) + ", asked " + std::to_string(addr) + " length " +
                       std::to_string(len));
      return std::nullopt;
    }
    ack.addr = addr;
    ack.bytes.assign(p.data.begin() + 2, p.data.begin() + 2 + len);
  } else if (p.data.size() != 2) {
    set_why(why, std::string(to_string(request)) + " ACK from id " + std::to_string(p.id) +
                     " carries " + std::to_string(p.data.size()) + " data bytes, expected 2");
    return std::nullopt;
  }
  ack.status_error = p.data[p.data.size() - 2];
  ack.status_detail = p.data[p.data.size() - 1];
  return ack;
}

std::string hex_byte(unsigned v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", v & 0xFFu);
  return buf;
}

std::string to_hex(std::span<const std::uint8_t> bytes) {
  std::string out;
  out.reserve(bytes.size() * 3);
  char buf[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02X", bytes[i]);
    if (i) out += ' ';
    out += buf;
  }
  return out;
}

}  // namespace graspkit::herkulex
