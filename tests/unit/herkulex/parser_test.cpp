// The stream parser: packets split across reads, garbage, truncated packets, and a seeded
// random-bytes fuzz run (no crash, no hang, bounded memory; run under ASan in the asan preset).
#include <gtest/gtest.h>

#include <random>

#include "graspkit/herkulex/stream_parser.hpp"

namespace hx = graspkit::herkulex;

namespace {

struct Drained {
  std::vector<hx::Packet> packets;
  std::size_t discarded = 0;
  std::vector<std::string> reasons;
};

void drain(hx::StreamParser& p, Drained& d) {
  while (auto e = p.next()) {
    if (e->kind == hx::ParseEvent::Kind::kPacket) {
      d.packets.push_back(e->packet);
    } else {
      d.discarded += e->discarded;
      d.reasons.push_back(e->reason);
    }
  }
}

}  // namespace

TEST(HerkulexParser, ByteByByte) {
  const auto a = hx::encode_ram_read(3, 58, 2);
  hx::StreamParser p;
  Drained d;
  for (std::uint8_t b : a) {
    p.feed(std::span<const std::uint8_t>(&b, 1));
    drain(p, d);
  }
  ASSERT_EQ(d.packets.size(), 1u);
  EXPECT_EQ(d.packets[0].id, 3);
  EXPECT_EQ(d.discarded, 0u);
  EXPECT_EQ(p.pending(), 0u);
}

TEST(HerkulexParser, GarbageBeforeAndBetween) {
  hx::Bytes stream{0x00, 0x13, 0xFF, 0x42};  // a lone 0xFF, then not a header
  const auto a = hx::encode_stat(1);
  const auto b = hx::encode_stat(2);
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), {0xFF, 0xFF, 0x03});  // header with an impossible size
  stream.insert(stream.end(), b.begin(), b.end());
  hx::StreamParser p;
  p.feed(stream);
  Drained d;
  drain(p, d);
  ASSERT_EQ(d.packets.size(), 2u);
  EXPECT_EQ(d.packets[0].id, 1);
  EXPECT_EQ(d.packets[1].id, 2);
  EXPECT_EQ(d.discarded, 4u + 3u);
  EXPECT_NE(d.reasons[0].find("starting with 0x00"), std::string::npos) << d.reasons[0];
}

TEST(HerkulexParser, TruncatedPacketThenWholeOne) {
  // The truncated packet claims 13 bytes; the whole one that follows is inside those 13.
  auto cut = hx::encode_ram_read(1, 58, 2);
  cut.resize(5);
  cut[2] = 13;
  const auto whole = hx::encode_stat(7);
  hx::Bytes stream = cut;
  stream.insert(stream.end(), whole.begin(), whole.end());
  hx::StreamParser p;
  p.feed(stream);
  Drained d;
  drain(p, d);
  // 5 + 7 = 12 bytes < 13: the parser waits; a real servo would too, until its garbage timer.
  EXPECT_TRUE(d.packets.empty());
  auto e = p.expire();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->discarded, 5u);
  EXPECT_NE(e->reason.find("truncated"), std::string::npos);
  drain(p, d);
  ASSERT_EQ(d.packets.size(), 1u);
  EXPECT_EQ(d.packets[0].id, 7);
}

TEST(HerkulexParser, BadChecksumNamesTheId) {
  auto bad = hx::encode_stat(9);
  bad[5] ^= 0x02;
  hx::StreamParser p;
  p.feed(bad);
  auto e = p.next();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, hx::ParseEvent::Kind::kDiscarded);
  EXPECT_EQ(e->bad_checksum_id, 9);
  Drained d;
  drain(p, d);
  EXPECT_TRUE(d.packets.empty());
  EXPECT_EQ(p.pending(), 0u);
}

// Valid packets separated by random bytes without 0xFF: every packet must come out, intact, in
// order, and every garbage byte must be counted. Then 100 000 pure random bytes (0xFF-rich, so
// headers and sizes are hit often; a fixed count, so the run is the same every time: ~0.1 s,
// ~0.6 s under ASan): the parser must never crash, read out of bounds, or hold more than one
// maximal packet.
TEST(HerkulexParser, SeededFuzz) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> byte(0, 255), small(0, 12), id(0, 253);
  hx::Bytes stream;
  std::vector<hx::Bytes> sent;
  std::size_t garbage = 0;
  for (int i = 0; i < 2000; ++i) {
    const int g = small(rng);
    for (int k = 0; k < g; ++k) {
      stream.push_back(std::uint8_t(byte(rng) % 255));  // 0..254: never a header byte
      ++garbage;
    }
    hx::Bytes data(std::size_t(small(rng)));
    for (auto& b : data) b = std::uint8_t(byte(rng));
    sent.push_back(hx::encode(std::uint8_t(id(rng)), std::uint8_t(byte(rng)), data));
    stream.insert(stream.end(), sent.back().begin(), sent.back().end());
  }
  hx::StreamParser p;
  Drained d;
  std::size_t at = 0;
  while (at < stream.size()) {
    const std::size_t n = std::min<std::size_t>(1 + std::size_t(small(rng)), stream.size() - at);
    p.feed(std::span<const std::uint8_t>(stream.data() + at, n));
    at += n;
    drain(p, d);
  }
  ASSERT_EQ(d.packets.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    ASSERT_EQ(hx::to_hex(hx::encode(d.packets[i])), hx::to_hex(sent[i])) << "packet " << i;
  }
  EXPECT_EQ(d.discarded, garbage);

  hx::StreamParser q;
  std::uniform_int_distribution<int> weighted(0, 9);
  std::size_t fed = 0, out = 0;
  std::vector<std::uint8_t> chunk;
  while (fed < 100000) {
    chunk.resize(1 + std::size_t(small(rng)) * 4);
    for (auto& b : chunk) b = weighted(rng) < 3 ? 0xFF : std::uint8_t(byte(rng));
    q.feed(chunk);
    fed += chunk.size();
    while (auto e = q.next()) {
      out += e->kind == hx::ParseEvent::Kind::kPacket ? hx::encode(e->packet).size() : e->discarded;
    }
    ASSERT_LT(q.pending(), hx::kMaxPacketSize);
    if (weighted(rng) == 0) {
      if (auto e = q.expire()) out += e->discarded;
    }
  }
  EXPECT_EQ(out + q.pending(), fed);  // every byte is accounted for exactly once
}
