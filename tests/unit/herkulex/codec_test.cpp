// Packet encoder and decoder, byte-exact. The expected bytes are the manual's examples
// (herkulex.md) or were worked out from its rules in the comment beside each case:
//   cs1 = (size ^ id ^ cmd ^ data...) & 0xFE, cs2 = ~cs1 & 0xFE.
#include <gtest/gtest.h>

#include "graspkit/herkulex/codec.hpp"

namespace hx = graspkit::herkulex;

namespace {

hx::Bytes bytes(std::initializer_list<int> v) {
  hx::Bytes out;
  for (int b : v) out.push_back(static_cast<std::uint8_t>(b));
  return out;
}

struct EncodeCase {
  const char* name;
  hx::Bytes got;
  hx::Bytes want;
};

}  // namespace

TEST(HerkulexEncode, ByteExact) {
  const std::uint8_t torque_on[] = {0x60};
  const std::uint8_t clear[] = {0, 0};
  const std::uint8_t ack_all[] = {1};
  const std::uint8_t new_id[] = {5};
  const hx::JogEntry one[] = {{512, hx::jog_set::kGreen, 0xFD, 0}};
  // Two servos: id 1 to 372 (0x0174) green, id 2 to 650 (0x028A) no LED.
  const hx::JogEntry two[] = {{372, hx::jog_set::kGreen, 1, 0}, {650, 0, 2, 0}};
  const hx::JogEntry ijog[] = {{512, hx::jog_set::kGreen, 3, 60}};
  const EncodeCase cases[] = {
      // The manual's two examples.
      {"stat 0xFD (manual)", hx::encode_stat(0xFD),
       bytes({0xFF, 0xFF, 0x07, 0xFD, 0x07, 0xFC, 0x02})},
      {"torque on 0xFD (manual)", hx::encode_ram_write(0xFD, 0x34, torque_on),
       bytes({0xFF, 0xFF, 0x0A, 0xFD, 0x03, 0xA0, 0x5E, 0x34, 0x01, 0x60})},
      {"encode_torque == manual", hx::encode_torque(0xFD, hx::kTorqueOn),
       bytes({0xFF, 0xFF, 0x0A, 0xFD, 0x03, 0xA0, 0x5E, 0x34, 0x01, 0x60})},
      // 09^01^04^3A^02 = 0x34 -> cs1 0x34, cs2 ~0x34 & 0xFE = 0xCA
      {"ram read id 1 @58 x2", hx::encode_ram_read(1, 58, 2),
       bytes({0xFF, 0xFF, 0x09, 0x01, 0x04, 0x34, 0xCA, 0x3A, 0x02})},
      // 09^01^02^00^02 = 0x08 -> 0x08, 0xF6
      {"eep read id 1 model", hx::encode_eep_read(1, 0, 2),
       bytes({0xFF, 0xFF, 0x09, 0x01, 0x02, 0x08, 0xF6, 0x00, 0x02})},
      // 0B^FD^03^30^02 = 0xC7 -> 0xC6, 0x38
      {"clear errors 0xFD", hx::encode_ram_write(0xFD, 48, clear),
       bytes({0xFF, 0xFF, 0x0B, 0xFD, 0x03, 0xC6, 0x38, 0x30, 0x02, 0x00, 0x00})},
      // 0A^03^03^01^01^01 = 0x0B -> 0x0A, 0xF4
      {"ack policy all id 3", hx::encode_ram_write(3, 1, ack_all),
       bytes({0xFF, 0xFF, 0x0A, 0x03, 0x03, 0x0A, 0xF4, 0x01, 0x01, 0x01})},
      // 0A^FD^01^06^01^05 = 0xF4 -> 0xF4, 0x0A
      {"eep write id 5", hx::encode_eep_write(0xFD, 6, new_id),
       bytes({0xFF, 0xFF, 0x0A, 0xFD, 0x01, 0xF4, 0x0A, 0x06, 0x01, 0x05})},
      // 09^FD^08^01^01 = 0xFC -> 0xFC, 0x02
      {"rollback keep id+baud", hx::encode_rollback(0xFD, true, true),
       bytes({0xFF, 0xFF, 0x09, 0xFD, 0x08, 0xFC, 0x02, 0x01, 0x01})},
      // 07^FD^09 = 0xF3 -> 0xF2, 0x0C
      {"reboot 0xFD", hx::encode_reboot(0xFD), bytes({0xFF, 0xFF, 0x07, 0xFD, 0x09, 0xF2, 0x0C})},
      // size 8 + 4 = 12; 0C^FE^06^3C^00^02^04^FD = 0x33 -> 0x32, 0xCC
      {"s_jog one servo", hx::encode_s_jog(60, one),
       bytes({0xFF, 0xFF, 0x0C, 0xFE, 0x06, 0x32, 0xCC, 0x3C, 0x00, 0x02, 0x04, 0xFD})},
      // size 8 + 8 = 16 = 0x10; checksum 0x2E, 0xD0 (worked in python from the rule)
      {"s_jog two servos", hx::encode_s_jog(60, two),
       bytes({0xFF, 0xFF, 0x10, 0xFE, 0x06, 0x2E, 0xD0, 0x3C, 0x74, 0x01, 0x04, 0x01, 0x8A, 0x02,
              0x00, 0x02})},
      // I_JOG: lsb, msb, set, id, playtime; 0C^FE^05^00^02^04^03^3C = 0xCE -> 0xCE, 0x30
      {"i_jog one servo", hx::encode_i_jog(ijog),
       bytes({0xFF, 0xFF, 0x0C, 0xFE, 0x05, 0xCE, 0x30, 0x00, 0x02, 0x04, 0x03, 0x3C})},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(hx::to_hex(c.got), hx::to_hex(c.want)) << c.name;
  }
}

TEST(HerkulexEncode, SJogForNineServosIs44Bytes) {
  std::vector<hx::JogEntry> e;
  for (int id = 1; id <= 9; ++id) e.push_back({512, 0, std::uint8_t(id), 0});
  const auto p = hx::encode_s_jog(10, e);
  EXPECT_EQ(p.size(), 8u + 4u * 9u);  // herkulex.md: 8 + 4n
  EXPECT_EQ(p[2], 44);
}

TEST(HerkulexEncode, RefusesWhatTheProtocolCannotCarry) {
  EXPECT_THROW(hx::encode(0xFF, 0x07, {}), std::invalid_argument);
  const std::vector<std::uint8_t> long_data(217, 0);  // 7 + 217 = 224 > 223
  EXPECT_THROW(hx::encode(1, 0x03, long_data), std::invalid_argument);
  const std::vector<std::uint8_t> max_data(216, 0);
  EXPECT_EQ(hx::encode(1, 0x03, max_data).size(), 223u);
  const hx::JogEntry too_big[] = {{0x8000, 0, 1, 0}};
  EXPECT_THROW(hx::encode_s_jog(1, too_big), std::invalid_argument);
  const hx::JogEntry bad_id[] = {{100, 0, 0xFE, 0}};
  EXPECT_THROW(hx::encode_s_jog(1, bad_id), std::invalid_argument);
}

TEST(HerkulexDecode, StatAck) {
  // 09^FD^47^00^00 = 0xB3 -> 0xB2, 0x4C
  const auto raw = bytes({0xFF, 0xFF, 0x09, 0xFD, 0x47, 0xB2, 0x4C, 0x00, 0x00});
  std::string why;
  const auto p = hx::decode_packet(raw, &why);
  ASSERT_TRUE(p) << why;
  const auto ack = hx::decode_ack(*p, 0xFD, hx::Cmd::kStat, &why);
  ASSERT_TRUE(ack) << why;
  EXPECT_EQ(ack->status_error, 0);
  EXPECT_EQ(ack->status_detail, 0);
}

TEST(HerkulexDecode, RamReadAckWithStatus) {
  // Position 0x1200 (stray bit 0x1000 + 512), status_error 0, status_detail 0x42 (in position,
  // motor on); 0D^01^44^3A^02^00^12^00^42 = 0x20 -> 0x20, 0xDE
  const auto raw =
      bytes({0xFF, 0xFF, 0x0D, 0x01, 0x44, 0x20, 0xDE, 0x3A, 0x02, 0x00, 0x12, 0x00, 0x42});
  std::string why;
  const auto p = hx::decode_packet(raw, &why);
  ASSERT_TRUE(p) << why;
  const auto ack = hx::decode_ack(*p, 1, hx::Cmd::kRamRead, &why, 58, 2);
  ASSERT_TRUE(ack) << why;
  ASSERT_EQ(ack->bytes.size(), 2u);
  EXPECT_EQ((ack->bytes[0] | (ack->bytes[1] << 8)) & 0x3FF, 512);
  EXPECT_EQ(ack->status_detail, 0x42);
}

TEST(HerkulexDecode, Rejections) {
  const auto good = bytes({0xFF, 0xFF, 0x09, 0xFD, 0x47, 0xB2, 0x4C, 0x00, 0x00});
  struct Case {
    const char* name;
    hx::Bytes raw;
    const char* reason_has;
  };
  auto with = [&](std::size_t i, int v) {
    auto b = good;
    b[i] = std::uint8_t(v);
    return b;
  };
  const Case cases[] = {
      {"cs1 wrong", with(5, 0xB0), "checksum"},
      {"cs2 not ~cs1", with(6, 0x4E), "checksum"},
      {"data byte flipped", with(8, 0x02), "checksum"},
      {"size byte too big", with(2, 0x0A), "size byte says 10"},
      {"size byte below 7", with(2, 0x05), "outside 7..223"},
      {"bad header", with(1, 0xFE), "bad header"},
      {"truncated", hx::Bytes(good.begin(), good.begin() + 6), "truncated"},
      {"truncated after size", hx::Bytes(good.begin(), good.begin() + 8), "size byte says 9"},
  };
  for (const auto& c : cases) {
    std::string why;
    EXPECT_FALSE(hx::decode_packet(c.raw, &why)) << c.name;
    EXPECT_NE(why.find(c.reason_has), std::string::npos) << c.name << ": " << why;
  }
}

TEST(HerkulexDecode, AckMismatches) {
  std::string why;
  const auto stat_ack =
      *hx::decode_packet(bytes({0xFF, 0xFF, 0x09, 0xFD, 0x47, 0xB2, 0x4C, 0x00, 0x00}));
  EXPECT_FALSE(hx::decode_ack(stat_ack, 3, hx::Cmd::kStat, &why));
  EXPECT_NE(why.find("expected id 3"), std::string::npos) << why;
  EXPECT_FALSE(hx::decode_ack(stat_ack, 0xFD, hx::Cmd::kRamRead, &why, 58, 2));
  EXPECT_NE(why.find("not the ACK"), std::string::npos) << why;
  // A request is not an ACK.
  const auto request = *hx::decode_packet(hx::encode_stat(0xFD));
  EXPECT_FALSE(hx::decode_ack(request, 0xFD, hx::Cmd::kStat, &why));
  // A read ACK of another length or address.
  const auto read_ack = *hx::decode_packet(
      bytes({0xFF, 0xFF, 0x0D, 0x01, 0x44, 0x20, 0xDE, 0x3A, 0x02, 0x00, 0x12, 0x00, 0x42}));
  EXPECT_FALSE(hx::decode_ack(read_ack, 1, hx::Cmd::kRamRead, &why, 58, 4));
  EXPECT_NE(why.find("expected 8"), std::string::npos) << why;
  EXPECT_FALSE(hx::decode_ack(read_ack, 1, hx::Cmd::kRamRead, &why, 60, 2));
  EXPECT_NE(why.find("asked 60"), std::string::npos) << why;
  // A STAT ACK must carry exactly the two status bytes.
  const auto long_stat = *hx::decode_packet(hx::encode(0xFD, 0x47, bytes({0, 0, 0})));
  EXPECT_FALSE(hx::decode_ack(long_stat, 0xFD, hx::Cmd::kStat, &why));
}

TEST(HerkulexDecode, JogRoundTrip) {
  const hx::JogEntry e[] = {{372, hx::jog_set::kGreen, 1, 0}, {650, hx::jog_set::kStop, 2, 0}};
  const auto p = hx::decode_packet(hx::encode_s_jog(77, e));
  ASSERT_TRUE(p);
  const auto back = hx::decode_s_jog(*p);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[0].value, 372);
  EXPECT_EQ((*back)[1].id, 2);
  EXPECT_EQ((*back)[1].set, hx::jog_set::kStop);
  EXPECT_EQ((*back)[1].playtime, 77);
}

TEST(HerkulexProtocol, StatusBitNames) {
  EXPECT_EQ(hx::error_bits_text(0x11), "input voltage, overload");
  EXPECT_EQ(hx::detail_bits_text(0x24), "checksum error, garbage detected");
  EXPECT_EQ(hx::baud_code(115200), 0x10);
  EXPECT_EQ(hx::baud_code(666666), 0x02);
  EXPECT_EQ(hx::baud_code(9600), 0);
}
