#pragma once
// The gateway's configuration: the scenario's strict `gateway:` section (defaults: the 2019
// refbox configuration, refbox-protocol-2019.md section b) plus the teams of the scenario.
//
//   gateway:
//     bind: namespace            # or host-loopback: sockets on the host's loopback (rcll-bench opens them)
//     address: 127.0.0.1         # bind and send address: 127.x.y.z or localhost only
//     server_port: 4444          # TCP, controllers and the shell
//     public_peer:  {send_port: 4444, recv_port: 4445}
//     cyan_peer:    {send_port: 4441, recv_port: 4446, crypto: true}
//     magenta_peer: {send_port: 4442, recv_port: 4447, crypto: true}
//     cipher: aes-128-cbc
//     crypto_keys: {Carologistics: randomkey}
//     referee: internal          # or external: wait in PRE_GAME for a controller (SetTeamName, phases, states)
//     realtime: true             # pace the game with the wall clock (false: lockstep, for tests)
//     post_game_s: 5             # the run stays in POST_GAME this long (GameState POST_GAME goes out), 0..600
//     limits: {max_connections: 8, max_datagrams_per_s: 200, max_frames_per_s: 200}
#include <map>
#include <string>

#include "domain/scenario.h"
#include "gateway/frame.h"

namespace rcll::gateway {

struct PeerSpec {
  int send_port = 0;   // where the gateway sends (the outside tools bind it)
  int recv_port = 0;   // what the gateway binds
  bool crypto = true;  // team peers: encrypted once a team with a key plays the colour
};

struct Limits {
  int max_connections = 8;        // TCP clients at once; more are accepted and closed at once
  int max_datagrams_per_s = 200;  // per UDP peer, wall seconds; more are dropped (counted)
  int max_frames_per_s = 200;     // per TCP connection, wall seconds; more are dropped (counted)
};

struct Config {
  bool host_loopback = false;     // bind: host-loopback
  std::string address = "127.0.0.1";
  int server_port = 4444;
  PeerSpec public_peer{4444, 4445, false};
  PeerSpec cyan_peer{4441, 4446, true};
  PeerSpec magenta_peer{4442, 4447, true};
  Cipher cipher = Cipher::Aes128Cbc;
  std::map<std::string, std::string> crypto_keys;  // team name -> key string
  bool referee_external = false;
  bool realtime = true;
  double post_game_s = domain::kGatewayPostGameS;  // read here strictly; the refbox takes it through domain::Scenario::post_game_s()
  Limits limits;
  // from the scenario
  std::string team_cyan, team_magenta;
  bool cyan_external = false, magenta_external = false;
  int tick_ms = 200;

  /// Key of a team, "" if it has none.
  std::string key_of(const std::string& team) const;
};

/// Reads and checks the scenario's `gateway:` section (throws domain::InputError naming the
/// file, line, key path and what was expected). Call only if scenario.has_gateway().
Config read_config(const domain::Scenario& scenario);

/// Refuses ports that are already in use on this host's loopback (bind probe of the TCP port and
/// each UDP recv port), naming the key: for bind: host-loopback and in-process runs.
void check_ports_free(const domain::Scenario& scenario, const Config& c);

}  // namespace rcll::gateway
