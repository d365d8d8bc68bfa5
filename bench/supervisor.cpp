#include "bench/supervisor.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "bus/exit_codes.h"
#include "bus/participant.h"
#include "domain/scenario.h"

namespace rcll::bench {
namespace fs = std::filesystem;

std::string program_of(int id) {
  if (id == domain::kNodeSim) return "rcll-sim";
  if (id == domain::kNodeRefbox) return "rcll-refbox";
  if (id == domain::kNodeGateway) return "rcll-gateway";
  return "rcll-agent";
}

std::string signal_name(int sig) {
  const char* d = strsignal(sig);
  return std::string(sigabbrev_np(sig) ? std::string("SIG") + sigabbrev_np(sig) : "signal " + std::to_string(sig)) +
         (d ? std::string(" (") + d + ")" : "");
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by " + signal_name(WTERMSIG(status));
  return "status " + std::to_string(status);
}

Supervisor::Supervisor(std::string bin_dir, std::string out_dir, std::string scenario_file)
    : bin_dir_(std::move(bin_dir)), out_dir_(std::move(out_dir)), scenario_(std::move(scenario_file)) {}
Supervisor::~Supervisor() { kill_all(); }

void Supervisor::set_extra(int node, std::vector<std::string> args, std::vector<int> keep_fds) {
  extra_[node] = {std::move(args), std::move(keep_fds)};
}

void Supervisor::start(int node) {
  Child& c = children_[node];
  c.node = node;
  std::string prog = (fs::path(bin_dir_) / program_of(node)).string();
  if (access(prog.c_str(), X_OK) != 0)
    throw bus::BusError(kExitInternal, "component executable not found: " + prog + " (build the project first)");
  std::string log = (fs::path(out_dir_) / (domain::node_name(node) + ".log")).string();
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) throw bus::BusError(kExitInternal, "fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);
    int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    std::vector<std::string> args = {prog,    "--scenario",       scenario_, "--node", std::to_string(node),
                                     "--bus", bus::kDefaultBusUrl};
    auto ex = extra_.find(node);
    if (ex != extra_.end()) {
      args.insert(args.end(), ex->second.first.begin(), ex->second.first.end());
      for (int fd : ex->second.second) fcntl(fd, F_SETFD, 0);  // inherited across exec
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(prog.c_str(), argv.data());
    std::fprintf(stderr, "exec %s failed: %s\n", prog.c_str(), std::strerror(errno));
    _exit(127);
  }
  c.pid = pid;
  c.running = true;
  c.expected_exit = false;
  ++c.starts;
}

void Supervisor::kill_node(int node) {
  auto it = children_.find(node);
  if (it == children_.end() || !it->second.running) return;
  it->second.expected_exit = true;
  ::kill(it->second.pid, SIGKILL);
  reap(it->second, true);
}

std::string Supervisor::gone(int node) {
  auto it = children_.find(node);
  if (it == children_.end() || !it->second.running) return "";
  reap(it->second, false);
  return it->second.running ? "" : program_of(node) + " " + describe_status(it->second.status);
}

void Supervisor::wait_all(double grace_s) {
  auto t0 = std::chrono::steady_clock::now();
  while (true) {
    bool any = false;
    for (auto& [n, c] : children_) {
      if (c.running) reap(c, false);
      any |= c.running;
    }
    if (!any) return;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > grace_s) break;
    usleep(5000);
  }
  kill_all();
}

void Supervisor::kill_all() {
  for (auto& [n, c] : children_) {
    if (!c.running) continue;
    ::kill(c.pid, SIGKILL);
    reap(c, true);
    c.reason = "killed by rcll-bench at the end";
  }
}

std::vector<ProcessRecord> Supervisor::records() const {
  std::vector<ProcessRecord> out;
  for (const auto& [n, c] : children_) {
    ProcessRecord r;
    long own = peak_rss_from_log(n);
    r.name = domain::node_name(n);
    r.exit_status = describe_status(c.status) + (c.expected_exit ? " (scheduled outage)" : "");
    if (!c.reason.empty()) r.exit_status += " (" + c.reason + ")";
    r.exit_code = WIFEXITED(c.status) ? WEXITSTATUS(c.status) : -WTERMSIG(c.status);
    r.max_rss_kb = own > 0 ? own : c.max_rss_kb;
    r.starts = c.starts;
    out.push_back(r);
  }
  return out;
}

// The last "peak_rss_kb=N" the component wrote to its log (0 if none, e.g. killed).
long Supervisor::peak_rss_from_log(int node) const {
  std::ifstream in(fs::path(out_dir_) / (domain::node_name(node) + ".log"));
  std::string line;
  long kb = 0;
  while (std::getline(in, line)) {
    auto p = line.find("peak_rss_kb=");
    if (p != std::string::npos) kb = std::atol(line.c_str() + p + 12);
  }
  return kb;
}

void Supervisor::reap(Child& c, bool block) {
  int st = 0;
  struct rusage ru {};
  pid_t r;
  do {
    r = wait4(c.pid, &st, block ? 0 : WNOHANG, &ru);
  } while (r < 0 && errno == EINTR);
  if (r == c.pid) {
    c.running = false;
    c.status = st;
    c.max_rss_kb = std::max(c.max_rss_kb, ru.ru_maxrss);
  }
}

}  // namespace rcll::bench
