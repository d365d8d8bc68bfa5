#include "bench/render_cmd.h"

#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "bench/cli.h"
#include "bench/cli_checks.h"
#include "bench/report.h"
#include "bus/log_reader.h"
#include "bus/exit_codes.h"
#include "domain/error.h"
#include "domain/layout_rules.h"
#include "domain/scenario.h"
#include "render/log_reader.h"
#include "render/render.h"
#include "render/scene.h"

namespace rcll::bench {
namespace fs = std::filesystem;

namespace {

// ffmpeg on PATH, "" if none.
std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  size_t i = 0;
  while (i <= p.size()) {
    size_t j = p.find(':', i);
    if (j == std::string::npos) j = p.size();
    std::string dir = p.substr(i, j - i);
    if (dir.empty()) dir = ".";
    const std::string f = dir + "/ffmpeg";
    if (::access(f.c_str(), X_OK) == 0 && fs::is_regular_file(f)) return f;
    i = j + 1;
  }
  return "";
}

// An ffmpeg child that reads raw RGBA frames on its stdin and writes the video.
class Encoder {
 public:
  Encoder(const std::string& ffmpeg, const std::string& out, int w, int h, double fps) : out_(out) {
    int fd[2];
    if (::pipe(fd) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    char size[32], rate[32];
    std::snprintf(size, sizeof size, "%dx%d", w, h);
    std::snprintf(rate, sizeof rate, "%g", fps);
    std::vector<std::string> args = {ffmpeg, "-hide_banner", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt",
                                      "rgba", "-s", size, "-framerate", rate, "-i", "pipe:0", "-c:v", "libx264",
                                      "-preset", "veryfast", "-pix_fmt", "yuv420p", "-vf",
                                      "pad=ceil(iw/2)*2:ceil(ih/2)*2", out};
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid_ == 0) {
      ::dup2(fd[0], 0);
      ::close(fd[0]);
      ::close(fd[1]);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(ffmpeg.c_str(), argv.data());
      std::fprintf(stderr, "rcll-bench: cannot run %s: %s\n", ffmpeg.c_str(), std::strerror(errno));
      ::_exit(127);
    }
    ::close(fd[0]);
    fd_ = fd[1];
    old_pipe_ = ::signal(SIGPIPE, SIG_IGN);
  }
  ~Encoder() {
    if (fd_ >= 0 || pid_ > 0) finish();
  }
  void frame(const std::vector<uint8_t>& rgba) {
    if (fd_ < 0) return;
    size_t off = 0;
    while (off < rgba.size()) {
      ssize_t n = ::write(fd_, rgba.data() + off, rgba.size() - off);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {  // ffmpeg gave up; its exit status says why
        ::close(fd_);
        fd_ = -1;
        return;
      }
      off += size_t(n);
    }
    ++frames_;
  }
  // Closes the pipe and waits; true if ffmpeg succeeded.
  bool finish() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    int st = 0;
    if (pid_ > 0) ::waitpid(pid_, &st, 0);
    pid_ = -1;
    ::signal(SIGPIPE, old_pipe_);
    return WIFEXITED(st) && WEXITSTATUS(st) == 0;
  }
  int frames() const { return frames_; }

 private:
  std::string out_;
  int fd_ = -1;
  pid_t pid_ = -1;
  int frames_ = 0;
  void (*old_pipe_)(int) = SIG_DFL;
};

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderArgs& a) {
  auto* r = app.add_subcommand(
      "render",
      "draw PNG frames of a game from its log (run directory or bare game.lcmlog): snapshots (--at), a replay "
      "(--every), a video (--video, needs ffmpeg)");
  r->add_option("input", a.input, "run directory, or a game.lcmlog file")->required();
  r->add_option("--at", a.at, "simulated seconds to draw (several allowed): frame_TTTT.T.png")
      ->check(nonnegative_number());
  r->add_option("--every", a.every, "a replay: one frame every S simulated seconds: replay_NNNNN.png")
      ->check(positive_number());
  r->add_option("--from", a.from, "replay window start, simulated seconds (default 0)")->check(nonnegative_number());
  r->add_option("--to", a.to, "replay window end, simulated seconds (default: the end of the log)")
      ->check(nonnegative_number());
  r->add_option("--video", a.video, "encode the replay as this video file (H.264 MP4 through ffmpeg; --every defaults to 1)");
  r->add_option("--fps", a.fps, "video frames per second (default 10)")->check(number_within(0.1, 240));
  r->add_option("--out", a.out, "output folder (default RUN_DIR/frames, or frames/ next to a bare log)");
  r->add_option("--width", a.width, "pixels (default 1280)")->check(whole_within(320, 7680));
  r->add_option("--height", a.height, "pixels (default 720)")->check(whole_within(200, 4320));
  r->add_flag("--no-panel", a.no_panel, "the field alone: no order/robot panel, no event ticker");
  r->add_flag("--force", a.force, "draw even when game.lcmlog does not match the report's log_sha256");
  return r;
}

namespace {
constexpr int kGoOn = -1;  // a step of cmd_render found nothing wrong

int check_render_args(RenderArgs& a) {
  if (!a.video.empty() && a.every <= 0) a.every = 1;
  if (a.at.empty() && a.every <= 0) {
    std::fprintf(stderr, "rcll-bench: render needs --at T..., --every S or --video FILE\n");
    return kExitBadInput;
  }
  if (a.to >= 0 && a.to < a.from) {
    std::fprintf(stderr, "rcll-bench: render: --to %g is before --from %g\n", a.to, a.from);
    return kExitBadInput;
  }
  return kGoOn;
}

// Where the log is (a bare log file or a run directory's game.lcmlog), and the folder beside it.
int locate_log(const RenderArgs& a, fs::path& log, fs::path& base, bool& bare) {
  bare = fs::is_regular_file(a.input);
  if (bare) {
    log = a.input;
    base = log.parent_path().empty() ? fs::path(".") : log.parent_path();
  } else if (fs::is_directory(a.input)) {
    log = fs::path(a.input) / "game.lcmlog";
    base = a.input;
    if (!fs::exists(log)) {
      std::fprintf(stderr, "rcll-bench: %s: no game.lcmlog (is this a run directory?)\n", a.input.c_str());
      return kExitBadInput;
    }
  } else {
    std::fprintf(stderr, "rcll-bench: render: %s: no such run directory or log file\n", a.input.c_str());
    return kExitBadInput;
  }
  // A run directory's log must be the one its report was made from (report.json's log_sha256).
  if (!bare && (fs::exists(base / "report.json") || !a.force)) {
    Report rep;
    if (int rc = load_run_report(base.string(), a.force, rep); rc != kExitOk) return rc;
  }
  return kGoOn;
}

// What the log can show, before anything else is read: name a truncation or corruption and the
// range that can be drawn, and refuse times beyond it.
int check_log_range(const RenderArgs& a, const fs::path& log) {
  try {
    const bus::LogSummary sum = bus::summarize_log(log.string());
    if (sum.last_world_us < 0) {
      std::fprintf(stderr, "rcll-bench: %s: nothing to draw: %s\n", log.string().c_str(),
                   sum.problem.empty() ? "the log holds no WORLD_STATE" : sum.problem.c_str());
      return kExitBadInput;
    }
    const double first = sum.first_world_us / 1e6, last = sum.last_world_us / 1e6;
    if (!sum.problem.empty())
      std::fprintf(stderr, "rcll-bench: %s: %s; the game can be drawn from %.1f s to %.1f s\n", log.string().c_str(),
                   sum.problem.c_str(), first, last);
    auto beyond = [&](const char* option, double t) {  // a time the log does not reach
      if (!(t > last + 1e-9)) return false;
      std::fprintf(stderr, "rcll-bench: %s %g: beyond the end of what the log shows (%.1f s .. %.1f s)%s\n", option, t,
                   first, last, sum.problem.empty() ? "" : " (the log is damaged, see above)");
      return true;
    };
    for (double t : a.at)
      if (beyond("--at", t)) return kExitFailure;
    if (a.every > 0 && beyond("--from", a.from)) return kExitFailure;
  } catch (const std::exception& e) {
    return bad_input(e);
  }
  return kGoOn;
}

// The field layout: the run's scenario, else the machine zones the log names.
domain::FieldLayout layout_for(bool bare, const fs::path& base, const fs::path& log) {
  domain::FieldLayout layout;
  const fs::path scen = base / "scenario.yaml";
  if (!bare && fs::exists(scen)) {
    domain::Scenario s;
    try {
      s = domain::load_scenario(scen.string());
    } catch (const domain::InputError& e) {  // e.g. an older bench's run that a stricter reader refuses
      throw domain::InputError(std::string(e.what()) + " (the game log alone can be drawn: rcll-bench render " +
                               log.string() + ")");
    }
    layout = s.setup.layout;
    if (s.layout_generate) layout = domain::generate_layout(s.seed);
  } else {
    layout = render::layout_from_log(log.string());
    if (layout.machines.empty())
      std::fprintf(stderr, "rcll-bench: render: %s names no machine zones (MACHINE_INFO); drawing without machines\n",
                   log.string().c_str());
  }
  return layout;
}

// The replay (--every/--video): frames, progress, and the video through ffmpeg when there is one.
// Adds the frames written to n; counts them in replay_frames as they come.
int render_replay_frames(const RenderArgs& a, const fs::path& log, const domain::FieldLayout& layout,
                         const std::string& out, const render::FrameOptions& fo, const std::string& ffmpeg, int& n,
                         int& replay_frames) {
  render::ReplayWindow w;
  w.every_s = a.every;
  w.from_s = a.from;
  if (a.to >= 0) w.to_s = a.to;
  std::unique_ptr<Encoder> enc;
  if (!ffmpeg.empty()) {
    const fs::path vp = fs::path(a.video).parent_path();
    if (!vp.empty()) fs::create_directories(vp);
    enc = std::make_unique<Encoder>(ffmpeg, a.video, a.width, a.height, a.fps);
  }
  int& count = replay_frames;
  const bool tty = ::isatty(2);
  w.on_frame = [&](const std::vector<uint8_t>& px) {
    if (enc) enc->frame(px);
    if (++count % 100 == 0)
      std::fprintf(stderr, tty ? "\r%d frames (t = %.0f s)" : "%d frames (t = %.0f s)\n", count,
                   a.from + (count - 1) * a.every);
  };
  std::fprintf(stderr, "rendering a frame every %g s%s ...\n", a.every, enc ? " and encoding the video" : "");
  int written = 0;
  try {
    written = render::render_replay(log.string(), layout, w, out, fo);
  } catch (...) {
    if (tty && count >= 100) std::fputc('\n', stderr);
    if (enc) enc->finish();
    throw;
  }
  if (tty && count >= 100) std::fputc('\n', stderr);
  n += written;
  if (enc) {
    const int frames = enc->frames();
    if (!enc->finish() || frames != written) {
      std::fprintf(stderr, "rcll-bench: render: ffmpeg failed encoding %s (%d of %d frames sent); frames are in %s\n",
                   a.video.c_str(), frames, written, out.c_str());
      return kExitFailure;
    }
    std::printf("video: %s (%d frames at %g fps)\n", a.video.c_str(), frames, a.fps);
  }
  return kGoOn;
}
}  // namespace

int cmd_render(const RenderArgs& in) {
  RenderArgs a = in;
  // Frames allocate and free megabytes (llvmpipe, zlib): keep that memory in the heap instead
  // of mapping and faulting it in again for every frame (a third of a frame's CPU time).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  if (int rc = check_render_args(a); rc != kGoOn) return rc;
  fs::path log, base;
  bool bare = false;
  if (int rc = locate_log(a, log, base, bare); rc != kGoOn) return rc;
  if (int rc = check_log_range(a, log); rc != kGoOn) return rc;
  const std::string out = a.out.empty() ? (base / "frames").string() : a.out;
  std::string ffmpeg;
  if (!a.video.empty()) {
    ffmpeg = find_ffmpeg();
    if (ffmpeg.empty())
      std::fprintf(stderr,
                   "rcll-bench: render: --video needs ffmpeg, which is not on PATH (e.g. apt-get install ffmpeg); "
                   "writing the PNG frames only\n");
  }
  int n = 0, replay_frames = 0;
  try {
    const domain::FieldLayout layout = layout_for(bare, base, log);
    render::FrameOptions fo;
    fo.width = a.width;
    fo.height = a.height;
    fo.panel = !a.no_panel;
    if (!a.at.empty()) n += render::render_log(log.string(), layout, a.at, out, fo);
    if (a.every > 0)
      if (int rc = render_replay_frames(a, log, layout, out, fo, ffmpeg, n, replay_frames); rc != kGoOn) return rc;
    std::printf("%d frames in %s\n", n, out.c_str());
    if (!a.video.empty() && ffmpeg.empty()) {
      std::fprintf(stderr, "rcll-bench: render: no video written (ffmpeg missing); to encode later: %s\n",
                   render::video_command(out, a.fps).c_str());
      return kExitFailure;
    }
    if (n == 0) std::fprintf(stderr, "rcll-bench: render: no frame drawn (nothing in the log at those times)\n");
    return n > 0 ? kExitOk : kExitFailure;
  } catch (const render::LogError& e) {
    std::fprintf(stderr, "rcll-bench: render: %s\n", e.what());
    if (n + replay_frames > 0)
      std::fprintf(stderr, "rcll-bench: render: %d frames before the damage are in %s\n", n + replay_frames,
                   out.c_str());
    return kExitBadInput;
  } catch (const domain::InputError& e) {
    return bad_input(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-bench: render: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace rcll::bench
