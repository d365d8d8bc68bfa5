#pragma once
// The 2019 message set as a registry keyed by (COMP_ID, MSG_TYPE), read from each message's
// nested CompType enum through the protobuf descriptor, and the channel rules: which message the
// refbox accepts on which channel (refbox-protocol-2019.md section c).
#include <google/protobuf/message.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace rcll::gateway {

/// Where a message travels: the TCP stream, the public peer or a team's peer.
enum class Channel { Stream, Public, TeamCyan, TeamMagenta };
const char* to_string(Channel c);

/// (comp_id, msg_type) of a message type with a CompType enum; false if it has none.
bool comp_type_of(const google::protobuf::Descriptor* d, uint16_t& comp, uint16_t& type);

class Registry {
 public:
  /// Every framed 2019 message type (those with a CompType).
  static const Registry& instance();
  /// A new empty message of that type, or nullptr if the pair is not registered.
  std::unique_ptr<google::protobuf::Message> make(uint16_t comp, uint16_t type) const;
  std::size_t size() const { return types_.size(); }
  /// (comp_id, msg_type) of a registered type, looked up without the descriptor's name search;
  /// false if `d` is not registered.
  bool ids_of(const google::protobuf::Descriptor* d, uint16_t& comp, uint16_t& type) const;

 private:
  Registry();
  std::map<std::pair<uint16_t, uint16_t>, const google::protobuf::Message*> types_;
  std::map<std::string, std::pair<uint16_t, uint16_t>> ids_;  // by full type name
};

/// Why a message from outside is refused although it decoded (counted, logged).
/// "" = the refbox accepts `type_name` on channel `c`.
std::string channel_refusal(const std::string& type_name, Channel c);
/// Why a message the 2019 refbox takes (on any channel) is refused by the bench, which plays the
/// field itself: barcode scans (Workpiece, WorkpieceAddRing) and a simulator's clock
/// (SimTimeSync). "" for every other type. Counted as "not taken by the bench".
std::string bench_refusal(const std::string& type_name);

}  // namespace rcll::gateway
