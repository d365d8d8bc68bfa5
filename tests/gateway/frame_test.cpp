// protobuf_comm framing, the team-peer key derivation and encryption, the message registry and
// the channel rules (refbox-protocol-2019.md sections a, c, d).
#include <gtest/gtest.h>

#include <cstdio>

#include "GameState.pb.h"
#include "MachineInstructions.pb.h"
#include "gateway/client.h"
#include "gateway/frame.h"
#include "gateway/protocol.h"
#include "gateway/translate.h"

namespace rcll::gateway {
namespace {

std::string hex(const std::vector<uint8_t>& b) {
  std::string s;
  char x[3];
  for (uint8_t c : b) {
    std::snprintf(x, sizeof x, "%02x", c);
    s += x;
  }
  return s;
}

// Tests the digest's test vector: "randomkey" -> 16cf...6fb9 (AES-128) and its AES-256 extension.
TEST(Crypto, KeyDerivationTestVector) {
  EXPECT_EQ(hex(derive_key("randomkey", Cipher::Aes128Cbc)), "16cf20322cb9067a2b072bfe210e6fb9");
  EXPECT_EQ(hex(derive_key("randomkey", Cipher::Aes256Cbc)), "16cf20322cb9067a2b072bfe210e6fb903eef057189c24928520ec857c3e0a09");
  EXPECT_EQ(hex(derive_key("randomkey", Cipher::Aes128Ecb)), "16cf20322cb9067a2b072bfe210e6fb9");
}

// Tests that a plain frame is byte for byte the one captured from rcll-refbox-instruct
// sending SetGamePhase(PRODUCTION).
// The cipher names of the protocol (refbox-protocol-2019.md), both ways; "none" names no cipher one
// can choose, and names are exact.
TEST(Crypto, CipherNames) {
  for (Cipher c : {Cipher::Aes128Ecb, Cipher::Aes128Cbc, Cipher::Aes256Ecb, Cipher::Aes256Cbc}) {
    Cipher back = Cipher::None;
    EXPECT_TRUE(cipher_from_name(cipher_name(c), back)) << cipher_name(c);
    EXPECT_EQ(back, c);
  }
  EXPECT_STREQ(cipher_name(Cipher::Aes256Cbc), "aes-256-cbc");
  EXPECT_STREQ(cipher_name(static_cast<Cipher>(9)), "?");
  Cipher out = Cipher::Aes128Ecb;
  EXPECT_FALSE(cipher_from_name("none", out));
  EXPECT_FALSE(cipher_from_name("AES-128-CBC", out));
  EXPECT_FALSE(cipher_from_name("", out));
  EXPECT_EQ(out, Cipher::Aes128Ecb);  // untouched on a refusal
}

TEST(Frame, PlainFrameMatchesTheCapture) {
  llsf_msgs::SetGamePhase p;
  p.set_phase(llsf_msgs::GameState::PRODUCTION);
  EXPECT_EQ(hex(frame_message(p)), "020000000000000607d00016081e");
}

// Tests encrypted frames: header | IV | ciphertext, payload_size = IV + ciphertext, PKCS#7
// length; decoding with the right key gives the message back, a wrong key is refused.
TEST(Frame, EncryptedRoundTripAndWrongKey) {
  auto key = derive_key("randomkey", Cipher::Aes128Cbc);
  for (std::size_t n : {0u, 11u, 12u, 27u, 500u}) {
    std::string pb(n, 'x');
    uint64_t ctr = 42;
    auto f = encode_frame(2000, 101, pb, Cipher::Aes128Cbc, key, &ctr);
    EXPECT_EQ(ctr, 43u);
    EXPECT_EQ(f.size(), frame_bytes(n, Cipher::Aes128Cbc));
    EXPECT_EQ(f.size(), 8 + 16 + 16 * ((4 + n) / 16 + 1));
    EXPECT_EQ(f[1], 2);
    uint32_t ps = (uint32_t{f[4]} << 24) | (uint32_t{f[5]} << 16) | (uint32_t{f[6]} << 8) | f[7];
    EXPECT_EQ(ps, f.size() - 8);
    Frame out;
    ASSERT_EQ(decode_datagram(f.data(), f.size(), Cipher::Aes128Cbc, "randomkey", out), FrameError::None);
    EXPECT_EQ(out.comp_id, 2000);
    EXPECT_EQ(out.msg_type, 101);
    EXPECT_EQ(out.protobuf, pb);
    Frame bad;
    EXPECT_NE(decode_datagram(f.data(), f.size(), Cipher::Aes128Cbc, "otherkey", bad), FrameError::None);
  }
  // the receiver decrypts whatever cipher the frame names (AES-256-ECB here)
  auto f = encode_frame(2000, 1, "abc", Cipher::Aes256Ecb, derive_key("k", Cipher::Aes256Ecb));
  Frame out;
  EXPECT_EQ(decode_datagram(f.data(), f.size(), Cipher::Aes128Cbc, "k", out), FrameError::None);
  EXPECT_EQ(out.protobuf, "abc");
}

// Tests that malformed datagrams are each refused with their own reason.
TEST(Frame, DatagramErrors) {
  auto ok = encode_frame(2000, 20, "hello");
  Frame f;
  EXPECT_EQ(decode_datagram(ok.data(), 5, Cipher::None, "", f), FrameError::Truncated);
  EXPECT_EQ(decode_datagram(ok.data(), ok.size() - 1, Cipher::None, "", f), FrameError::Truncated);
  auto longer = ok;
  longer.push_back(0);
  EXPECT_EQ(decode_datagram(longer.data(), longer.size(), Cipher::None, "", f), FrameError::WrongSize);
  std::vector<uint8_t> big(1025, 0);
  EXPECT_EQ(decode_datagram(big.data(), big.size(), Cipher::None, "", f), FrameError::Oversize);
  auto v1 = ok;
  v1[0] = 1;
  EXPECT_EQ(decode_datagram(v1.data(), v1.size(), Cipher::None, "", f), FrameError::BadVersion);
  EXPECT_EQ(decode_datagram(ok.data(), ok.size(), Cipher::Aes128Cbc, "randomkey", f), FrameError::WrongCipher);
  auto enc = encode_frame(2000, 20, "hello", Cipher::Aes128Cbc, derive_key("randomkey", Cipher::Aes128Cbc));
  EXPECT_EQ(decode_datagram(enc.data(), enc.size(), Cipher::None, "", f), FrameError::WrongCipher);
  std::vector<uint8_t> tiny = {2, 0, 0, 0, 0, 0, 0, 2, 7, 208};
  EXPECT_EQ(decode_datagram(tiny.data(), tiny.size(), Cipher::None, "", f), FrameError::WrongSize);
  EXPECT_EQ(decode_datagram(ok.data(), ok.size(), Cipher::None, "", f), FrameError::None);
  EXPECT_EQ(f.protobuf, "hello");
}

// Tests the stream reader: frames split at every byte boundary come out whole; a payload size
// beyond the limit or below the message header is an unrecoverable error.
TEST(Frame, StreamReader) {
  auto a = encode_frame(2000, 20, "first");
  auto b = encode_frame(2000, 22, std::string(300, 'y'));
  std::vector<uint8_t> all = a;
  all.insert(all.end(), b.begin(), b.end());
  StreamReader r;
  std::vector<Frame> got;
  for (uint8_t c : all) {
    r.feed(&c, 1);
    Frame f;
    while (r.next(f)) got.push_back(f);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].protobuf, "first");
  EXPECT_EQ(got[1].msg_type, 22);
  EXPECT_EQ(got[1].protobuf.size(), 300u);
  StreamReader big;
  std::vector<uint8_t> h = {2, 0, 0, 0, 0x7f, 0xff, 0xff, 0xff};
  big.feed(h.data(), h.size());
  Frame f;
  EXPECT_FALSE(big.next(f));
  EXPECT_EQ(big.error(), FrameError::Oversize);
  StreamReader small;
  std::vector<uint8_t> s = {2, 0, 0, 0, 0, 0, 0, 1, 0};
  small.feed(s.data(), s.size());
  EXPECT_FALSE(small.next(f));
  EXPECT_EQ(small.error(), FrameError::WrongSize);
}

// Tests the registry (types read from each CompType) and the channel rules of the 2019 refbox.
TEST(Protocol, RegistryAndChannels) {
  const auto& reg = Registry::instance();
  EXPECT_GE(reg.size(), 33u);
  for (auto [t, name] : {std::pair<int, const char*>{1, "BeaconSignal"}, {3, "VersionInfo"}, {13, "MachineInfo"},
                         {17, "SetMachineState"}, {19, "SetMachineLights"}, {20, "GameState"}, {22, "SetGamePhase"},
                         {41, "OrderInfo"}, {46, "ConfirmDelivery"}, {61, "MachineReport"}, {81, "GameInfo"},
                         {82, "SetTeamName"}, {91, "SetRobotMaintenance"}, {101, "PrepareMachine"},
                         {104, "ResetMachine"}, {110, "RingInfo"}, {55, "Workpiece"}, {56, "WorkpieceInfo"},
                         {57, "WorkpieceAddRing"}, {327, "SimTimeSync"}}) {
    auto m = reg.make(2000, static_cast<uint16_t>(t));
    ASSERT_TRUE(m) << t;
    EXPECT_EQ(m->GetDescriptor()->name(), name);
  }
  EXPECT_FALSE(reg.make(2000, 999));
  EXPECT_FALSE(reg.make(2001, 1));
  EXPECT_EQ(channel_refusal("llsf_msgs.PrepareMachine", Channel::TeamCyan), "");
  EXPECT_NE(channel_refusal("llsf_msgs.PrepareMachine", Channel::Public), "");
  EXPECT_NE(channel_refusal("llsf_msgs.PrepareMachine", Channel::Stream), "");
  EXPECT_NE(channel_refusal("llsf_msgs.SetGamePhase", Channel::Public), "");
  EXPECT_EQ(channel_refusal("llsf_msgs.SetGamePhase", Channel::Stream), "");
  EXPECT_NE(channel_refusal("llsf_msgs.BeaconSignal", Channel::Stream), "");
  EXPECT_EQ(channel_refusal("llsf_msgs.BeaconSignal", Channel::Public), "");
  EXPECT_EQ(channel_refusal("llsf_msgs.MachineReport", Channel::Public), "");
  EXPECT_NE(channel_refusal("llsf_msgs.GameState", Channel::Stream), "");
  EXPECT_NE(bench_refusal("llsf_msgs.Workpiece"), "");
  EXPECT_NE(bench_refusal("llsf_msgs.SimTimeSync"), "");
  EXPECT_EQ(bench_refusal("llsf_msgs.PrepareMachine"), "");
}

}  // namespace
}  // namespace rcll::gateway

namespace rcll::gateway {
namespace {
// Tests clean_text, the filter on every string from outside (names in beacons, prepares, reports,
// referee commands): valid UTF-8 stays, bad bytes (a stray continuation, a lone lead, an overlong
// form, a surrogate, above U+10FFFF) and control characters become '?', and the cut at `max`
// bytes never splits a character.
TEST(CleanText, Utf8AndControls) {
  EXPECT_EQ(clean_text("R-1 Carologistics", 64), "R-1 Carologistics");
  EXPECT_EQ(clean_text("R-\xff\xfe", 64), "R-??");
  EXPECT_EQ(clean_text("a\x80" "b\xc3", 64), "a?b?");
  EXPECT_EQ(clean_text("\xc0\xaf\xe0\x80\xaf", 64), "?????");       // overlong '/'
  EXPECT_EQ(clean_text("\xed\xa0\x80", 64), "???");                  // U+D800
  EXPECT_EQ(clean_text("\xf4\x90\x80\x80", 64), "????");            // U+110000
  EXPECT_EQ(clean_text("tab\there\nnul", 64), "tab?here?nul");
  EXPECT_EQ(clean_text(std::string("a\0b", 3), 64), "a?b");
  EXPECT_EQ(clean_text("M\xc3\xbcller \xe2\x82\xac \xf0\x9f\xa4\x96", 64), "M\xc3\xbcller \xe2\x82\xac \xf0\x9f\xa4\x96");
  EXPECT_EQ(clean_text("ab\xe2\x82\xac", 4), "ab");  // the euro sign would not fit whole
  EXPECT_EQ(clean_text(std::string(100, 'x'), 32).size(), 32u);
}
}  // namespace
}  // namespace rcll::gateway
