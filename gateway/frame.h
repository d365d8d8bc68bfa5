#pragma once
// protobuf_comm framing of the 2019 refbox (refbox-protocol-2019.md section a) and the team-peer
// encryption (section d). Pure functions over bytes: no sockets, no clock.
//
//   frame_header_t   8 bytes, big-endian: version 2, cipher, 0, 0, uint32 payload_size
//   message_header_t 4 bytes (inside the ciphertext when encrypted): uint16 comp_id, uint16 msg_type
//   protobuf bytes
// Encrypted: header | IV (16 bytes for CBC, 0 for ECB) | E(message_header | protobuf), and
// payload_size = len(IV) + len(ciphertext).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rcll::gateway {

constexpr std::size_t kFrameHeaderBytes = 8;
constexpr std::size_t kMessageHeaderBytes = 4;
/// Largest UDP datagram a 2019 peer sends or receives (ProtobufBroadcastPeer max_packet_length).
constexpr std::size_t kMaxDatagramBytes = 1024;
/// Largest TCP payload the gateway accepts (the upstream server trusts any size; we bound it).
constexpr std::size_t kMaxStreamPayloadBytes = 64 * 1024;
constexpr uint8_t kFrameVersion2 = 2;

enum class Cipher : uint8_t { None = 0, Aes128Ecb = 1, Aes128Cbc = 2, Aes256Ecb = 3, Aes256Cbc = 4 };
/// "aes-128-cbc" -> Aes128Cbc (lower-case OpenSSL long names only, as the refbox); false if unknown.
bool cipher_from_name(const std::string& name, Cipher& out);
const char* cipher_name(Cipher c);

/// The team key: EVP_BytesToKey(cipher, SHA-256, no salt, key string, 8 rounds), key part only.
/// "randomkey", AES-128 -> 16cf20322cb9067a2b072bfe210e6fb9.
std::vector<uint8_t> derive_key(const std::string& key_string, Cipher cipher);

/// Bytes of a whole frame carrying `protobuf_bytes` bytes of protobuf with this cipher.
std::size_t frame_bytes(std::size_t protobuf_bytes, Cipher cipher);

/// Encodes one frame. `key` is derive_key()'s result (ignored for Cipher::None); `iv_counter`
/// gives the IV (first 16 bytes of SHA-256 of the counter) and is incremented.
std::vector<uint8_t> encode_frame(uint16_t comp_id, uint16_t msg_type, const std::string& protobuf_bytes,
                                  Cipher cipher = Cipher::None, const std::vector<uint8_t>& key = {},
                                  uint64_t* iv_counter = nullptr);

/// Why a frame was refused (counted per kind in the gateway's report).
enum class FrameError {
  None,
  Truncated,      // fewer bytes than the headers or than payload_size says
  WrongSize,      // datagram length != 8 + payload_size, or payload too small for the message header
  Oversize,       // datagram > 1024 bytes, or TCP payload > kMaxStreamPayloadBytes
  BadVersion,     // header_version != 2 (UDP; the TCP server does not check, as upstream)
  WrongCipher,    // cipher byte does not match the peer's mode (plain on an encrypted peer or vice versa)
  DecryptFailed,  // bad padding: wrong key or corrupt ciphertext
};
const char* to_string(FrameError e);

struct Frame {
  uint8_t cipher = 0;
  uint16_t comp_id = 0;
  uint16_t msg_type = 0;
  std::string protobuf;   // the message bytes
};

/// Decodes one UDP datagram. `expect` is the peer's mode: Cipher::None accepts only plain frames;
/// any other value accepts only encrypted frames (any of ciphers 1..4, decrypted with `key_string`
/// derived for the cipher the frame names, as the upstream receiver does).
FrameError decode_datagram(const uint8_t* data, std::size_t len, Cipher expect, const std::string& key_string,
                           Frame& out);

/// Incremental reader of a TCP byte stream of V2 frames with cipher 0.
class StreamReader {
 public:
  /// Appends received bytes.
  void feed(const uint8_t* data, std::size_t len);
  /// Next complete frame: true and `out` filled; false if more bytes are needed or on an error
  /// (error() != None: the stream cannot be resynchronised and should be closed).
  bool next(Frame& out);
  FrameError error() const { return error_; }
  std::size_t buffered() const { return buf_.size() - pos_; }

 private:
  std::vector<uint8_t> buf_;
  std::size_t pos_ = 0;
  FrameError error_ = FrameError::None;
};

}  // namespace rcll::gateway
