#include "bench/netns.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/supervisor.h"
#include "bus/exit_codes.h"
#include "bus/participant.h"

namespace rcll::bench {
namespace {

bool run_ip(const std::vector<std::string>& args, std::string& err) {
  pid_t pid = fork();
  if (pid < 0) {
    err = "fork failed";
    return false;
  }
  if (pid == 0) {
    std::vector<char*> argv;
    std::string prog = "ip";
    argv.push_back(prog.data());
    std::vector<std::string> a = args;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    int devnull = open("/dev/null", O_WRONLY);
    if (devnull >= 0) dup2(devnull, 1);
    execvp("ip", argv.data());
    _exit(127);
  }
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
    if (errno != EINTR) {
      err = "waitpid failed";
      return false;
    }
  }
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    err = "'ip";
    for (const auto& s : args) err += " " + s;
    err += "' failed (" + describe_status(st) + "; is iproute2 installed?)";
    return false;
  }
  return true;
}

bool write_file(const std::string& p, const std::string& text) {
  int fd = open(p.c_str(), O_WRONLY);
  if (fd < 0) return false;
  bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fd);
  return ok;
}

}  // namespace

void enter_private_netns() {
  uid_t uid = geteuid();
  gid_t gid = getegid();
  if (uid == 0) {
    if (unshare(CLONE_NEWNET) != 0)
      throw bus::BusError(kExitNamespace, std::string("unshare(CLONE_NEWNET) failed: ") + std::strerror(errno));
  } else {
    if (unshare(CLONE_NEWUSER | CLONE_NEWNET) != 0)
      throw bus::BusError(kExitNamespace, std::string("unshare(CLONE_NEWUSER|CLONE_NEWNET) failed: ") +
                                              std::strerror(errno) + " (are unprivileged user namespaces enabled?)");
    write_file("/proc/self/setgroups", "deny");
    write_file("/proc/self/uid_map", "0 " + std::to_string(uid) + " 1");
    write_file("/proc/self/gid_map", "0 " + std::to_string(gid) + " 1");
  }
  std::string err;
  if (!run_ip({"link", "set", "lo", "up"}, err) || !run_ip({"route", "add", "224.0.0.0/4", "dev", "lo"}, err))
    throw bus::BusError(kExitNamespace, "network namespace setup: " + err);
  setenv("RCLL_BENCH_NETNS", "1", 1);
}

// ---------------------------------------------------------------------------------------
}  // namespace rcll::bench
