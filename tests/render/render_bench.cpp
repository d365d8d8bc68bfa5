// Render benchmark (not a ctest test): prints figures for the targets of issue 12.
//   render_bench [FRAMES]             1280x720 frame with every element (tests/render/fixture.h):
//                                      median ms of draw, of write_png, of both (target: <= 15 ms)
// The replay target (1020 frames + video <= 30 s) is measured by scripts/render-bench.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <ctime>
#include <filesystem>

#include "render/render.h"
#include "render/scene.h"
#include "tests/common/bench_args.h"
#include "tests/render/fixture.h"

using namespace rcll;
using Clock = std::chrono::steady_clock;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
double cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }
}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);  // as rcll-bench render does
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  const int n = static_cast<int>(rcll_test::bench_arg(argc, argv, 1, 60, 1, 100000, true, "frames"));
  const auto layout = render::fixture::full_layout();
  render::Scene sc = render::fixture::full_scene();
  render::FrameOptions o;  // 1280 x 720, panel and labels on
  const std::string dir = (std::filesystem::temp_directory_path() / "rcll_render_bench").string();
  std::filesystem::create_directories(dir);
  // One canvas for all frames, as a replay uses it: render_log with n identical times would
  // not do, so time draw_scene's parts through the public replay path's pieces.
  std::vector<double> t_draw, t_png, t_both, c_draw, c_png;
  // Warm-up: the first frame compiles llvmpipe shaders and fills the glyph cache.
  render::FrameRenderer fr(o);
  auto px = fr.draw(layout, sc);
  render::write_png(dir + "/frame.png", px, o.width, o.height);
  for (int i = 0; i < n; ++i) {
    sc.ws.time_us += 1000000;  // a different header each frame
    const double ca = cpu_ms();
    auto a = Clock::now();
    px = fr.draw(layout, sc);
    auto b = Clock::now();
    const double cb = cpu_ms();
    render::write_png(dir + "/frame.png", px, o.width, o.height);
    auto c = Clock::now();
    c_draw.push_back(cb - ca);
    c_png.push_back(cpu_ms() - cb);
    t_draw.push_back(ms(a, b));
    t_png.push_back(ms(b, c));
    t_both.push_back(ms(a, c));
  }
  std::printf("frame %dx%d, every element, %d frames (one FrameRenderer, as a replay):\n", o.width,
              o.height, n);
  std::printf("  draw      median %6.2f ms wall, %6.2f ms CPU (all threads)\n", median(t_draw), median(c_draw));
  std::printf("  write_png median %6.2f ms wall, %6.2f ms CPU (%zu bytes)\n", median(t_png), median(c_png),
              size_t(std::filesystem::file_size(dir + "/frame.png")));
  std::printf("  total     median %6.2f ms  (target <= 15 ms)\n", median(t_both));
  return 0;
}
