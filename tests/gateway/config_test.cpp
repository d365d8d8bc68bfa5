// The strict `gateway:` section: defaults of the 2019 configuration, and the bad input that is
// refused before a game starts (non-loopback bind, missing key, port in use).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "domain/error.h"
#include "gateway/config.h"
#include "gateway/sockets.h"

namespace rcll::gateway {
namespace {

domain::Scenario scenario(const std::string& gateway, const std::string& teams = "  cyan: {name: Carologistics, robots: 3}\n") {
  std::string y = "name: t\nteams:\n" + teams + "field: {layout: field-layouts/default.yaml}\ngateway:\n" + gateway;
  return domain::load_scenario_string(y, "t.yaml", std::string(RCLL_SOURCE_DIR) + "/scenarios");
}

std::string error_of(const domain::Scenario& s, bool ports = false) {
  try {
    Config c = read_config(s);
    if (ports) check_ports_free(s, c);
  } catch (const domain::InputError& e) {
    return e.what();
  }
  return "";
}

// Tests the defaults: the 2019 refbox ports, aes-128-cbc, internal referee, inside the namespace.
TEST(GatewayConfig, Defaults) {
  domain::Scenario s = scenario("  crypto_keys: {Carologistics: randomkey}\n");
  EXPECT_TRUE(s.has_gateway());
  EXPECT_FALSE(s.external_referee());
  EXPECT_TRUE(scenario("  referee: external\n").external_referee());
  Config c = read_config(s);
  EXPECT_EQ(c.server_port, 4444);
  EXPECT_EQ(c.public_peer.send_port, 4444);
  EXPECT_EQ(c.public_peer.recv_port, 4445);
  EXPECT_EQ(c.cyan_peer.send_port, 4441);
  EXPECT_EQ(c.cyan_peer.recv_port, 4446);
  EXPECT_EQ(c.magenta_peer.send_port, 4442);
  EXPECT_EQ(c.magenta_peer.recv_port, 4447);
  EXPECT_EQ(c.cipher, Cipher::Aes128Cbc);
  EXPECT_FALSE(c.host_loopback);
  EXPECT_FALSE(c.referee_external);
  EXPECT_EQ(c.key_of("Carologistics"), "randomkey");
}

// Tests post_game_s: 5 s by default with a gateway (the refbox stays in POST_GAME so outside
// software sees it), 0 without one (the default games end at POST_GAME), and bad values refused.
TEST(GatewayConfig, PostGameLinger) {
  EXPECT_DOUBLE_EQ(read_config(scenario("  referee: external\n")).post_game_s, 5.0);
  EXPECT_DOUBLE_EQ(scenario("  referee: external\n").post_game_s(), 5.0);
  EXPECT_DOUBLE_EQ(scenario("  post_game_s: 0\n").post_game_s(), 0.0);
  EXPECT_DOUBLE_EQ(read_config(scenario("  post_game_s: 12.5\n")).post_game_s, 12.5);
  domain::Scenario none = domain::load_scenario_string("name: t\nfield: {layout: field-layouts/default.yaml}\n", "t.yaml",
                                                       std::string(RCLL_SOURCE_DIR) + "/scenarios");
  EXPECT_DOUBLE_EQ(none.post_game_s(), 0.0);
  for (const char* v : {"-1", "601", "soon"}) {
    std::string e = error_of(scenario(std::string("  post_game_s: ") + v + "\n"));
    EXPECT_NE(e.find("gateway.post_game_s"), std::string::npos) << v << ": " << e;
    EXPECT_NE(e.find("t.yaml:"), std::string::npos) << e;
  }
}

// Tests the --fds hand-over: four descriptors, or five with the [::1] listener; anything else
// (trailing text, a missing or a closed descriptor, stdin/stdout/stderr) is refused.
TEST(GatewaySockets, FdsArgument) {
  int fds[5];
  for (int& f : fds) f = ::socket(AF_INET, SOCK_DGRAM, 0);
  Sockets s;
  s.tcp = fds[0], s.pub = fds[1], s.cyan = fds[2], s.magenta = fds[3];
  Sockets back;
  ASSERT_TRUE(from_arg(to_arg(s), back));
  EXPECT_EQ(back.tcp6, -1);
  EXPECT_EQ(back.listeners(), std::vector<int>{fds[0]});
  s.tcp6 = fds[4];
  ASSERT_TRUE(from_arg(to_arg(s), back));
  EXPECT_EQ(back.tcp6, fds[4]);
  EXPECT_EQ(back.listeners(), (std::vector<int>{fds[0], fds[4]}));
  EXPECT_EQ(back.all().size(), 5u);
  const std::string four = to_arg(Sockets{fds[0], fds[1], fds[2], fds[3]});
  for (const std::string& bad : {four + "x", four + ",", four + ",2", std::string("1,2,3,4"), four + ",9999",
                                 std::string("3,4,5"), std::string("")})
    EXPECT_FALSE(from_arg(bad, back)) << bad;
  for (int f : fds) ::close(f);
}

// Tests that anything but a loopback address is refused, naming the key and what was expected.
TEST(GatewayConfig, NonLoopbackRefused) {
  for (const char* a : {"0.0.0.0", "192.168.1.5", "10.0.0.1", "example.org"}) {
    std::string e = error_of(scenario(std::string("  address: ") + a + "\n"));
    EXPECT_NE(e.find("gateway.address"), std::string::npos) << e;
    EXPECT_NE(e.find("loopback"), std::string::npos) << e;
    EXPECT_NE(e.find("t.yaml:"), std::string::npos) << e;
  }
  EXPECT_EQ(error_of(scenario("  address: 127.0.0.2\n")), "");
  std::string e = error_of(scenario("  bind: everywhere\n"));
  EXPECT_NE(e.find("gateway.bind"), std::string::npos) << e;
}

// Tests that an external team on an encrypted peer without a key is refused, naming the key path.
TEST(GatewayConfig, MissingKeyForEncryptedTeam) {
  std::string teams = "  cyan: {name: Carologistics, external: true}\n";
  std::string e = error_of(scenario("  referee: external\n", teams));
  EXPECT_NE(e.find("gateway.crypto_keys"), std::string::npos) << e;
  EXPECT_NE(e.find("Carologistics"), std::string::npos) << e;
  EXPECT_EQ(error_of(scenario("  crypto_keys: {Carologistics: k}\n", teams)), "");
  EXPECT_EQ(error_of(scenario("  cyan_peer: {crypto: false}\n", teams)), "");
}

// Tests that a port already in use on the loopback is refused with the key and the port.
TEST(GatewayConfig, PortInUseRefused) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  inet_pton(AF_INET, "127.0.0.1", &sa.sin_addr);
  sa.sin_port = 0;
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0);
  ASSERT_EQ(listen(fd, 1), 0);
  socklen_t len = sizeof sa;
  getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
  int port = ntohs(sa.sin_port);
  std::string e = error_of(scenario("  server_port: " + std::to_string(port) + "\n"), true);
  close(fd);
  EXPECT_NE(e.find("gateway.server_port"), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(port)), std::string::npos) << e;
  EXPECT_NE(e.find("expected a free port"), std::string::npos) << e;
  std::string dup = error_of(scenario("  public_peer: {recv_port: 4446}\n"));
  EXPECT_NE(dup.find("recv_port"), std::string::npos) << dup;
}

}  // namespace
}  // namespace rcll::gateway
