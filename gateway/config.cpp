#include "gateway/config.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <tuple>

#include "domain/error.h"

namespace rcll::gateway {

std::string Config::key_of(const std::string& team) const {
  auto it = crypto_keys.find(team);
  return it == crypto_keys.end() ? "" : it->second;
}

namespace {

bool is_loopback(const std::string& a) {
  in_addr v4{};
  if (a == "localhost") return true;
  if (inet_pton(AF_INET, a.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  return false;
}

int port(domain::YamlMap& m, const std::string& key, int def) {
  int p = m.get<int>(key, def);
  if (p < 1 || p > 65535) m.fail(key, "expected a port 1..65535, got " + std::to_string(p));
  return p;
}

PeerSpec peer(domain::YamlMap m, PeerSpec def, bool team) {
  PeerSpec p = def;
  p.send_port = port(m, "send_port", def.send_port);
  p.recv_port = port(m, "recv_port", def.recv_port);
  if (team) p.crypto = m.get<bool>("crypto", def.crypto);
  if (p.send_port == p.recv_port)
    m.fail("recv_port", "expected send_port != recv_port (same-host form: the refbox binds recv_port, the tools bind send_port)");
  m.finish();
  return p;
}

// 0 if the port can be bound on 127.0.0.1 now, else errno.
int probe(int type, const std::string& addr, int p) {
  int fd = socket(AF_INET, type, 0);
  if (fd < 0) return errno;
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<uint16_t>(p));
  inet_pton(AF_INET, addr == "localhost" ? "127.0.0.1" : addr.c_str(), &sa.sin_addr);
  int one = 1;
  if (type == SOCK_STREAM) setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  int rc = bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0 ? 0 : errno;
  close(fd);
  return rc;
}

}  // namespace

Config read_config(const domain::Scenario& s) {
  Config c;
  c.team_cyan = s.cyan.name;
  c.team_magenta = s.magenta.name;
  c.cyan_external = s.cyan.external;
  c.magenta_external = s.magenta.external;
  c.tick_ms = s.tick_ms;
  domain::YamlMap m = s.section(s.gateway, "gateway");
  std::string bind = m.get<std::string>("bind", "namespace");
  if (bind == "host-loopback") c.host_loopback = true;
  else if (bind != "namespace")
    m.fail("bind", "expected 'namespace' (sockets inside the game's private network namespace) or 'host-loopback', got '" + bind + "'");
  c.address = m.get<std::string>("address", c.address);
  if (!is_loopback(c.address))
    m.fail("address", "'" + c.address + "' is not a loopback address; expected 127.0.0.1 (or another 127.x.y.z): "
                      "the gateway never binds anything but loopback");
  c.server_port = port(m, "server_port", c.server_port);
  c.public_peer = peer(m.map_or_empty("public_peer"), c.public_peer, false);
  c.cyan_peer = peer(m.map_or_empty("cyan_peer"), c.cyan_peer, true);
  c.magenta_peer = peer(m.map_or_empty("magenta_peer"), c.magenta_peer, true);
  std::string cipher = m.get<std::string>("cipher", "aes-128-cbc");
  if (!cipher_from_name(cipher, c.cipher))
    m.fail("cipher", "expected aes-128-cbc (the 2019 refbox), aes-128-ecb, aes-256-ecb or aes-256-cbc, got '" + cipher + "'");
  if (m.has("crypto_keys")) {
    domain::YamlMap k = m.map("crypto_keys");
    for (const auto& team : k.keys()) {
      std::string v = k.get<std::string>(team);
      if (v.empty()) k.fail(team, "expected a non-empty key string");
      c.crypto_keys[team] = v;
    }
    k.finish();
  }
  std::string referee = m.get<std::string>("referee", "internal");
  if (referee == "external") c.referee_external = true;
  else if (referee != "internal")
    m.fail("referee", "expected 'internal' (the scenario's phases) or 'external' (a controller over TCP), got '" + referee + "'");
  c.realtime = m.get<bool>("realtime", true);
  c.post_game_s = m.get<double>("post_game_s", c.post_game_s);
  if (!(c.post_game_s >= 0 && c.post_game_s <= domain::kMaxGatewayPostGameS))
    m.fail("post_game_s", "expected seconds 0..600 (how long the run stays in POST_GAME)");
  domain::YamlMap l = m.map_or_empty("limits");
  c.limits.max_connections = l.get<int>("max_connections", c.limits.max_connections);
  c.limits.max_datagrams_per_s = l.get<int>("max_datagrams_per_s", c.limits.max_datagrams_per_s);
  c.limits.max_frames_per_s = l.get<int>("max_frames_per_s", c.limits.max_frames_per_s);
  if (c.limits.max_connections < 1 || c.limits.max_connections > 64) l.fail("max_connections", "expected 1..64");
  if (c.limits.max_datagrams_per_s < 1) l.fail("max_datagrams_per_s", "expected a positive number");
  if (c.limits.max_frames_per_s < 1) l.fail("max_frames_per_s", "expected a positive number");
  l.finish();

  // The same-host form: every port the gateway binds is distinct.
  std::set<int> udp;
  for (auto [key, p] : {std::pair<const char*, const PeerSpec*>{"public_peer", &c.public_peer},
                        {"cyan_peer", &c.cyan_peer},
                        {"magenta_peer", &c.magenta_peer}}) {
    if (!udp.insert(p->recv_port).second)
      m.fail(key, "recv_port " + std::to_string(p->recv_port) + " is used by another peer; expected a distinct port per peer");
  }
  // A team whose peer is encrypted and that is played from outside needs its key.
  for (auto [key, name, ext, ps] :
       {std::tuple<const char*, std::string, bool, const PeerSpec*>{"cyan_peer", c.team_cyan, c.cyan_external, &c.cyan_peer},
        {"magenta_peer", c.team_magenta, c.magenta_external, &c.magenta_peer}}) {
    if (name.empty() || !ps->crypto) continue;
    if (ext && c.key_of(name).empty())
      m.fail("crypto_keys", "no key for team '" + name + "' (the external " + std::string(key).substr(0, std::string(key).find('_')) +
                                " team, whose peer is encrypted); expected gateway.crypto_keys." + name +
                                ": <key string>, or gateway." + key + ".crypto: false");
  }
  m.finish();
  return c;
}

void check_ports_free(const domain::Scenario& s, const Config& c) {
  domain::YamlMap m = s.section(s.gateway, "gateway");
  auto fail_port = [&](const std::string& key, const std::string& what, int p, int err) {
    throw domain::InputError(domain::format_location(
        s.file, m.has(key.substr(0, key.find('.'))) ? m.line_of(key.substr(0, key.find('.'))) : m.line_of(""), 0,
        "gateway." + key,
        what + " port " + std::to_string(p) + " on " + c.address + " cannot be bound (" + std::strerror(err) +
            "); expected a free port (another refbox or gateway running?)"));
  };
  if (int e = probe(SOCK_STREAM, c.address, c.server_port)) fail_port("server_port", "TCP", c.server_port, e);
  for (auto [key, p] : {std::pair<const char*, const PeerSpec*>{"public_peer.recv_port", &c.public_peer},
                        {"cyan_peer.recv_port", &c.cyan_peer},
                        {"magenta_peer.recv_port", &c.magenta_peer}})
    if (int e = probe(SOCK_DGRAM, c.address, p->recv_port)) fail_port(key, "UDP", p->recv_port, e);
}

}  // namespace rcll::gateway
