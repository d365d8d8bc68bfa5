#include "gateway/frame.h"

#include <openssl/evp.h>
#include <openssl/sha.h>

#include <cstring>
#include <iterator>
#include <memory>
#include <optional>
#include <stdexcept>

#include "domain/enum_names.h"

namespace rcll::gateway {
namespace {

const EVP_CIPHER* evp_of(Cipher c) {
  switch (c) {
    case Cipher::Aes128Ecb: return EVP_aes_128_ecb();
    case Cipher::Aes128Cbc: return EVP_aes_128_cbc();
    case Cipher::Aes256Ecb: return EVP_aes_256_ecb();
    case Cipher::Aes256Cbc: return EVP_aes_256_cbc();
    default: return nullptr;
  }
}

// OpenSSL 3 looks a cipher or digest up by name on every use of the legacy getters; the gateway
// encrypts thousands of datagrams per lockstep game, so each is fetched once (and kept).
const EVP_CIPHER* fetched(Cipher c) {
  static const EVP_CIPHER* const all[] = {
      nullptr, EVP_CIPHER_fetch(nullptr, "AES-128-ECB", nullptr), EVP_CIPHER_fetch(nullptr, "AES-128-CBC", nullptr),
      EVP_CIPHER_fetch(nullptr, "AES-256-ECB", nullptr), EVP_CIPHER_fetch(nullptr, "AES-256-CBC", nullptr)};
  const auto i = static_cast<std::size_t>(c);
  return i < 5 && all[i] ? all[i] : evp_of(c);
}

const EVP_MD* sha256() {
  static const EVP_MD* const md = EVP_MD_fetch(nullptr, "SHA256", nullptr);
  return md ? md : EVP_sha256();
}

std::size_t iv_bytes(Cipher c) { return c == Cipher::Aes128Cbc || c == Cipher::Aes256Cbc ? 16 : 0; }

void put16(std::vector<uint8_t>& b, uint16_t v) {
  b.push_back(static_cast<uint8_t>(v >> 8));
  b.push_back(static_cast<uint8_t>(v));
}
void put32(std::vector<uint8_t>& b, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<uint8_t>(v >> s));
}
uint32_t get32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
uint16_t get16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }

struct CtxFree {
  void operator()(EVP_CIPHER_CTX* c) const { EVP_CIPHER_CTX_free(c); }
};

// One-shot AES with OpenSSL's default PKCS#7 padding; false on a padding error. The context is
// one per thread, reset by each init.
bool crypt(bool encrypt, Cipher c, const std::vector<uint8_t>& key, const uint8_t* iv, const uint8_t* in,
           std::size_t len, std::vector<uint8_t>& out) {
  thread_local std::unique_ptr<EVP_CIPHER_CTX, CtxFree> ctx(EVP_CIPHER_CTX_new());
  if (!ctx) return false;
  if (EVP_CipherInit_ex(ctx.get(), fetched(c), nullptr, key.data(), iv, encrypt ? 1 : 0) != 1) return false;
  out.resize(len + 32);
  int n1 = 0, n2 = 0;
  if (EVP_CipherUpdate(ctx.get(), out.data(), &n1, in, static_cast<int>(len)) != 1) return false;
  if (EVP_CipherFinal_ex(ctx.get(), out.data() + n1, &n2) != 1) return false;
  out.resize(static_cast<std::size_t>(n1 + n2));
  return true;
}

}  // namespace

namespace {
// Names indexed by the enums' values (frame.h).
constexpr const char* kCipherNames[] = {"none", "aes-128-ecb", "aes-128-cbc", "aes-256-ecb", "aes-256-cbc"};
static_assert(std::size(kCipherNames) == static_cast<std::size_t>(Cipher::Aes256Cbc) + 1, "a name per cipher");
constexpr const char* kFrameErrorNames[] = {"ok", "truncated frame", "wrong size", "oversize", "bad frame version",
                                            "wrong cipher", "decryption failed (wrong key?)"};
static_assert(std::size(kFrameErrorNames) == static_cast<std::size_t>(FrameError::DecryptFailed) + 1,
              "a name per frame error");
}  // namespace

bool cipher_from_name(const std::string& n, Cipher& out) {
  const std::optional<Cipher> c = domain::value_at<Cipher>(kCipherNames, n);
  if (!c || *c == Cipher::None) return false;  // "none" is no cipher one can choose
  out = *c;
  return true;
}

const char* cipher_name(Cipher c) { return domain::name_at(kCipherNames, c); }

std::vector<uint8_t> derive_key(const std::string& key_string, Cipher cipher) {
  const EVP_CIPHER* ev = evp_of(cipher);
  if (!ev) return {};
  std::vector<uint8_t> key(static_cast<std::size_t>(EVP_CIPHER_key_length(ev)));
  unsigned char iv[EVP_MAX_IV_LENGTH];
  EVP_BytesToKey(ev, EVP_sha256(), nullptr, reinterpret_cast<const unsigned char*>(key_string.data()),
                 static_cast<int>(key_string.size()), 8, key.data(), iv);
  return key;
}

std::size_t frame_bytes(std::size_t n, Cipher c) {
  if (c == Cipher::None) return kFrameHeaderBytes + kMessageHeaderBytes + n;
  return kFrameHeaderBytes + iv_bytes(c) + 16 * ((kMessageHeaderBytes + n) / 16 + 1);
}

std::vector<uint8_t> encode_frame(uint16_t comp, uint16_t type, const std::string& pb, Cipher c,
                                  const std::vector<uint8_t>& key, uint64_t* iv_counter) {
  std::vector<uint8_t> inner;
  inner.reserve(kMessageHeaderBytes + pb.size());
  put16(inner, comp);
  put16(inner, type);
  inner.insert(inner.end(), pb.begin(), pb.end());
  std::vector<uint8_t> out;
  out.reserve(frame_bytes(pb.size(), c));
  out.push_back(kFrameVersion2);
  out.push_back(static_cast<uint8_t>(c));
  out.push_back(0);
  out.push_back(0);
  if (c == Cipher::None) {
    put32(out, static_cast<uint32_t>(inner.size()));
    out.insert(out.end(), inner.begin(), inner.end());
    return out;
  }
  uint8_t iv[16] = {0};
  std::size_t ivn = iv_bytes(c);
  if (ivn) {
    uint64_t ctr = iv_counter ? (*iv_counter)++ : 0;
    unsigned char h[SHA256_DIGEST_LENGTH];
    EVP_Digest(&ctr, sizeof ctr, h, nullptr, sha256(), nullptr);
    std::memcpy(iv, h, 16);
  }
  std::vector<uint8_t> enc;
  if (key.empty() || !crypt(true, c, key, ivn ? iv : nullptr, inner.data(), inner.size(), enc))
    throw std::runtime_error("encryption failed (no key derived for " + std::string(cipher_name(c)) + ")");
  put32(out, static_cast<uint32_t>(ivn + enc.size()));
  out.insert(out.end(), iv, iv + ivn);
  out.insert(out.end(), enc.begin(), enc.end());
  return out;
}

const char* to_string(FrameError e) { return domain::name_at(kFrameErrorNames, e); }

FrameError decode_datagram(const uint8_t* d, std::size_t len, Cipher expect, const std::string& key_string,
                           Frame& out) {
  if (len > kMaxDatagramBytes) return FrameError::Oversize;
  if (len < kFrameHeaderBytes) return FrameError::Truncated;
  if (d[0] != kFrameVersion2) return FrameError::BadVersion;
  const uint8_t cipher = d[1];
  const uint32_t psize = get32(d + 4);
  if (len < kFrameHeaderBytes + psize) return FrameError::Truncated;
  if (len != kFrameHeaderBytes + psize) return FrameError::WrongSize;
  const bool want_plain = expect == Cipher::None;
  if (want_plain != (cipher == 0) || cipher > 4) return FrameError::WrongCipher;
  const uint8_t* p = d + kFrameHeaderBytes;
  std::vector<uint8_t> plain;
  if (cipher != 0) {
    Cipher c = static_cast<Cipher>(cipher);
    std::size_t ivn = iv_bytes(c);
    if (psize < ivn + 16 || (psize - ivn) % 16 != 0) return FrameError::WrongSize;
    if (!crypt(false, c, derive_key(key_string, c), ivn ? p : nullptr, p + ivn, psize - ivn, plain))
      return FrameError::DecryptFailed;
    p = plain.data();
    if (plain.size() < kMessageHeaderBytes) return FrameError::WrongSize;
  } else if (psize < kMessageHeaderBytes) {
    return FrameError::WrongSize;
  }
  const std::size_t inner = cipher != 0 ? plain.size() : psize;
  out.cipher = cipher;
  out.comp_id = get16(p);
  out.msg_type = get16(p + 2);
  out.protobuf.assign(reinterpret_cast<const char*>(p + kMessageHeaderBytes), inner - kMessageHeaderBytes);
  return FrameError::None;
}

void StreamReader::feed(const uint8_t* data, std::size_t len) {
  if (pos_ > 0 && pos_ == buf_.size()) {
    buf_.clear();
    pos_ = 0;
  }
  buf_.insert(buf_.end(), data, data + len);
}

bool StreamReader::next(Frame& out) {
  if (error_ != FrameError::None) return false;
  std::size_t avail = buf_.size() - pos_;
  if (avail < kFrameHeaderBytes) return false;
  const uint8_t* h = buf_.data() + pos_;
  const uint32_t psize = get32(h + 4);
  if (psize > kMaxStreamPayloadBytes) {
    error_ = FrameError::Oversize;
    return false;
  }
  if (psize < kMessageHeaderBytes) {
    error_ = FrameError::WrongSize;
    return false;
  }
  if (avail < kFrameHeaderBytes + psize) return false;
  const uint8_t* p = h + kFrameHeaderBytes;
  out.cipher = h[1];
  out.comp_id = get16(p);
  out.msg_type = get16(p + 2);
  out.protobuf.assign(reinterpret_cast<const char*>(p + kMessageHeaderBytes), psize - kMessageHeaderBytes);
  pos_ += kFrameHeaderBytes + psize;
  if (pos_ > 64 * 1024 && pos_ * 2 > buf_.size()) {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos_));
    pos_ = 0;
  }
  return true;
}

}  // namespace rcll::gateway
