#pragma once
// Packet codec: pure functions on bytes, no I/O.
//
//   FF FF | size | id | cmd | cs1 | cs2 | data...
//   cs1 = (size ^ id ^ cmd ^ data...) & 0xFE, cs2 = ~cs1 & 0xFE, size = whole packet (7..223).
//
// Encoders throw std::invalid_argument for a packet the protocol cannot carry (id > 0xFE, too
// long, playtime > 255, jog value > 0x7FFF). Decoders never throw: they say why they refuse.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "graspkit/herkulex/protocol.hpp"

namespace graspkit::herkulex {

struct Packet {
  std::uint8_t id = 0;
  std::uint8_t cmd = 0;  // raw: a request (0x01..0x09) or an ACK (0x41..0x49), or anything
  Bytes data;
};

// cs1 and cs2 of a packet of this size, id, cmd and data.
std::pair<std::uint8_t, std::uint8_t> checksums(std::uint8_t size, std::uint8_t id,
                                                std::uint8_t cmd,
                                                std::span<const std::uint8_t> data);

Bytes encode(std::uint8_t id, std::uint8_t cmd, std::span<const std::uint8_t> data);
inline Bytes encode(const Packet& p) { return encode(p.id, p.cmd, p.data); }

Bytes encode_stat(std::uint8_t id);
Bytes encode_ram_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len);
Bytes encode_eep_read(std::uint8_t id, std::uint8_t addr, std::uint8_t len);
Bytes encode_ram_write(std::uint8_t id, std::uint8_t addr, std::span<const std::uint8_t> bytes);
Bytes encode_eep_write(std::uint8_t id, std::uint8_t addr, std::span<const std::uint8_t> bytes);
Bytes encode_rollback(std::uint8_t id, bool skip_id, bool skip_baud);
Bytes encode_reboot(std::uint8_t id);
Bytes encode_torque(std::uint8_t id, TorqueControl mode);  // RAM_WRITE 52

struct JogEntry {
  std::uint16_t value = 0;  // goal count (position mode), bits 0..14
  std::uint8_t set = 0;     // jog_set bits
  std::uint8_t id = 0;
  std::uint8_t playtime = 0;  // I_JOG only, ticks of 11.2 ms
};
// One S_JOG: every entry moves over the same playtime. Sent to the broadcast id by default.
Bytes encode_s_jog(std::uint8_t playtime, std::span<const JogEntry> entries,
                   std::uint8_t id = kBroadcastId);
// One I_JOG: each entry has its own playtime.
Bytes encode_i_jog(std::span<const JogEntry> entries, std::uint8_t id = kBroadcastId);

// Decoded JOG payloads (the emulator reads them; tests check round trips).
std::optional<std::vector<JogEntry>> decode_s_jog(const Packet& p, std::string* why = nullptr);
std::optional<std::vector<JogEntry>> decode_i_jog(const Packet& p, std::string* why = nullptr);

// Checks header, size, checksums of one complete packet (exactly `bytes`). On failure returns
// nullopt and puts the reason into *why ("checksum 0x12 0x34, expected 0xA0 0x5E", ...).
std::optional<Packet> decode_packet(std::span<const std::uint8_t> bytes,
                                    std::string* why = nullptr);

struct Ack {
  std::uint8_t id = 0;
  Cmd request = Cmd::kStat;  // the request this answers
  std::uint8_t addr = 0;     // read ACKs only
  Bytes bytes;               // read ACKs: the register bytes
  std::uint8_t status_error = 0;
  std::uint8_t status_detail = 0;
};

// Interprets a packet as the ACK to `request` sent to `id` (for reads: of `len` bytes at
// `addr`). Refuses a wrong id, a wrong cmd, a wrong length or address, a wrong payload size.
std::optional<Ack> decode_ack(const Packet& p, std::uint8_t id, Cmd request, std::string* why,
                              std::uint8_t addr = 0, std::uint8_t len = 0);

// "FF FF 07 FD 07 FC 02"
std::string to_hex(std::span<const std::uint8_t> bytes);

// One byte as it appears in messages: "0x3F" (only the low 8 bits of v).
std::string hex_byte(unsigned v);

}  // namespace graspkit::herkulex
