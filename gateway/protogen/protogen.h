#pragma once
// The refbox's wire schemas (package llsf_msgs) written as .proto files from one table,
// gateway/msgs/llsf_msgs.yaml: for each file its imports, top-level enums and messages; for each
// message its MSG_TYPE (the CompType enum every wire message carries, COMP_ID 2000), nested
// enums and fields, each field one line of proto2 ("required Time game_time = 1").
//
//   Time:
//     messages:
//       Time:
//         fields: [required int64 sec = 1, required int64 nsec = 2]
//   GameState:
//     import: [Time]
//     messages:
//       GameState:
//         type: 20
//         enums: {State: [INIT = 0, WAIT_START = 1, RUNNING = 2, PAUSED = 3]}
//         fields: [required Time game_time = 1, required State state = 3]
//
// protoc checks the types and numbers; this reads the table strictly (unknown keys, a field
// line of another shape, an import of a file the table does not have) and says where.
#include <string>
#include <vector>

namespace rcll::gateway::protogen {

struct ProtoFile {
  std::string name;  // "GameState" (written as GameState.proto)
  std::string text;
};

/// The .proto files of a table, in its order. Throws domain::InputError
/// ("llsf_msgs.yaml:12:9: key 'GameState.messages.GameState.fields': item 2: expected ...").
std::vector<ProtoFile> generate(const std::string& yaml_text, const std::string& source_name);

}  // namespace rcll::gateway::protogen
