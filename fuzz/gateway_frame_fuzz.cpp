// Fuzzes what rcll-gateway takes from outside: UDP datagrams (plain, or encrypted under the
// team key), the TCP byte stream in arbitrary chunks, and, behind a valid encryption, arbitrary
// message headers and protobuf bytes; every frame that decodes is made into its 2019 message,
// parsed and translated as gateway/inbound.cpp does, and every translated name must be
// loggable (valid UTF-8). The first input byte picks the mode.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "gateway/frame.h"
#include "gateway/protocol.h"
#include "gateway/translate.h"

namespace {
using namespace rcll::gateway;

// What the gateway puts on the bus and into its log must be valid UTF-8: dump() throws otherwise.
void loggable(const std::string& s) { (void)nlohmann::json(s).dump(); }

void take(const Frame& f) {
  auto msg = Registry::instance().make(f.comp_id, f.msg_type);
  if (!msg || !msg->ParsePartialFromString(f.protobuf) || !msg->IsInitialized()) return;
  std::string err;
  if (const auto* b = dynamic_cast<const llsf_msgs::BeaconSignal*>(msg.get())) {
    rcll::beacon_t out;
    from_pb(*b, 0, 1.0, out, err);
    loggable(out.team_name);
    loggable(out.peer_name);
  } else if (const auto* p = dynamic_cast<const llsf_msgs::PrepareMachine*>(msg.get())) {
    rcll::prepare_machine_t out;
    from_pb(*p, out, err);
    loggable(out.machine);
  } else if (const auto* r = dynamic_cast<const llsf_msgs::ResetMachine*>(msg.get())) {
    rcll::reset_machine_t out;
    from_pb(*r, out, err);
  } else if (const auto* m = dynamic_cast<const llsf_msgs::MachineReport*>(msg.get())) {
    rcll::machine_report_t out;
    from_pb(*m, out, err);
    for (const auto& n : out.machine) loggable(n);
  } else {
    rcll::referee_command_t out;
    controller_command(*msg, out, err);
    loggable(out.name);
  }
  (void)channel_refusal(msg->GetDescriptor()->full_name(), Channel::Public);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t mode = data[0] % 4;
  ++data, --size;
  static const std::vector<uint8_t> key = derive_key("randomkey", Cipher::Aes128Cbc);
  Frame f;
  if (mode == 0 || mode == 1) {  // a datagram on a plain / an encrypted peer
    if (decode_datagram(data, size, mode == 0 ? Cipher::None : Cipher::Aes128Cbc, "randomkey", f) == FrameError::None)
      take(f);
  } else if (mode == 2) {  // the TCP stream, fed in chunks whose sizes the input's bytes give
    StreamReader r;
    std::size_t i = 0;
    while (i < size && r.error() == FrameError::None) {
      const std::size_t n = std::min<std::size_t>(size - i, 1 + data[i] % 64);
      r.feed(data + i, n);
      i += n;
      while (r.next(f)) take(f);
    }
  } else if (size >= 4) {  // valid ciphertext around arbitrary plaintext: comp, type, protobuf
    const uint16_t comp = static_cast<uint16_t>(data[0] << 8 | data[1]);
    const uint16_t type = static_cast<uint16_t>(data[2] << 8 | data[3]);
    uint64_t iv = size;
    const std::string pb(reinterpret_cast<const char*>(data + 4), size - 4);
    const std::vector<uint8_t> d = encode_frame(comp, type, pb, Cipher::Aes128Cbc, key, &iv);
    if (decode_datagram(d.data(), d.size(), Cipher::Aes128Cbc, "randomkey", f) == FrameError::None) take(f);
  }
  return 0;
}
