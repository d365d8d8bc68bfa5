#pragma once
// Off-screen pictures of the field (OSMesa, llvmpipe, legacy GL) written as PNG (libpng).
// Everything is drawn from a game log alone (see scene.h for what is read from which channel):
// the sim's WORLD_STATE (robots, workpieces, machine lights) and VIEW/PATH (planned paths), the
// refbox's GAME_STATE (header), ORDER_INFO (order panel), <TEAM>/MACHINE_INFO (machine states),
// ROBOT_INFO (maintenance), REPORT (event ticker), the agents' <TEAM>/PREPARE_MACHINE (prepared
// operations) and VIEW/ROBOT (goal and action per robot), plus the field layout.
//
// Output is deterministic: the same inputs give byte-identical RGBA buffers and PNG files
// (no clock, no randomness, no anti-aliasing). Not thread-safe: call from one thread at a
// time (one OSMesa context is current per thread; the FreeType faces are shared).
//
// Wiring for the bench (`rcll-bench render RUN_DIR --at T... --every S --out DIR`):
//   FieldLayout layout = ...;                              // the run's resolved layout
//   std::string log = RUN_DIR + "/game.lcmlog";
//   if (!at.empty())  n  = rcll::render::render_log(log, layout, at, out, opts);
//   if (every > 0)    n += rcll::render::render_replay(log, layout, every, out, opts);
//   // optional video: if ffmpeg is present, run rcll::render::video_command(out, 1.0 / every)
// Both throw std::runtime_error naming the file on a missing/unreadable log, a message that
// does not decode, or an output file that cannot be written.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <rcll/game_state_t.hpp>
#include <rcll/world_state_t.hpp>

#include "domain/game_setup.h"

namespace rcll::render {
namespace detail {
class Canvas;
}  // namespace detail

/// Library version string, for --version output.
const char* version();

/// Whether labels can be drawn (FreeType built in and DejaVuSans found); without it frames
/// are drawn without text.
bool text_available();

struct FrameOptions {
  int width = 1280;     // pixels
  int height = 720;     // pixels; the top header_px rows hold the header line
  bool labels = true;   // all text: names, states, goals, header, panel (needs FreeType)
  bool panel = true;    // side panel (orders, robots) and event ticker; off: the field alone
  // Frames of one sequence (a replay): a robot's goal box stays at the place it had in the frame
  // before as long as that place covers nothing, so boxes do not hop between places while robots
  // crowd. Off (snapshots): each frame's places depend on that frame alone.
  bool steady_labels = false;
};

/// Height of the header band at the top of every frame, pixels.
constexpr int kHeaderPx = 40;

/// Maps field metres to frame pixels (top row 0, x to the right), as draw_frame uses it
/// (with the panel on, the field takes the left part of the frame above the ticker).
struct FieldView {
  double scale = 0;    // pixels per metre
  double x0 = 0;       // pixel column of field x = 0 (the centre line)
  double y0 = 0;       // pixel row of field y = 0 (the back wall; y grows upwards on screen)
  double px(double x) const { return x0 + x * scale; }
  double py(double y) const { return y0 - y * scale; }
};
FieldView field_view(const FrameOptions& opts);

/// Colours used by draw_frame, RGB (tests and legends refer to them).
struct Rgb {
  uint8_t r, g, b;
};
constexpr Rgb kCyan{0, 168, 204};          // cyan team (robots, machines)
constexpr Rgb kMagenta{204, 0, 153};       // magenta team
constexpr Rgb kFloorCyan{226, 244, 248};   // floor of the cyan half (x > 0)
constexpr Rgb kFloorMagenta{248, 230, 242};  // floor of the magenta half (x < 0)
constexpr Rgb kBackground{48, 48, 52};     // around the field and the header band

/// Draws one frame: the field at world state `ws` (layout gives the machines; `gs` may be
/// null, then the header shows only the simulated time). Returns width*height*4 RGBA bytes,
/// top row first. Throws std::runtime_error if the off-screen context cannot be made or the
/// size is too small (height must exceed kHeaderPx). Each call makes its own OSMesa context
/// (about 50 ms on llvmpipe); render_log / render_replay make one for all their frames.
std::vector<uint8_t> draw_frame(const domain::FieldLayout& layout, const rcll::world_state_t& ws,
                                const rcll::game_state_t* gs, const FrameOptions& opts);

struct Scene;  // scene.h: everything a frame shows, accumulated from a log

/// Where a frame put one of its field labels, pixels (top row 0): a machine's name and state
/// (text: the machine's name) or a robot's goal box (text: what it says). Labels are placed so
/// that they cover no other label where the candidate places allow it (render/label_layout.h).
struct LabelBox {
  std::string text;
  double x0, y0, x1, y1;
};

/// Draws one frame of everything in `scene` (field, machines with state and prepared
/// operation, robots with goal, action, path and held workpiece, side panel, ticker).
std::vector<uint8_t> draw_scene(const domain::FieldLayout& layout, const Scene& scene, const FrameOptions& opts);

/// Draws many frames with one off-screen context (a frame costs milliseconds; making the
/// context costs about 50 ms). Not thread-safe.
/// Not copyable (it owns the context).
class FrameRenderer {
 public:
  explicit FrameRenderer(const FrameOptions& opts);
  ~FrameRenderer();
  /// The frame, RGBA top row first; valid until the next draw.
  const std::vector<uint8_t>& draw(const domain::FieldLayout& layout, const Scene& scene);
  const FrameOptions& options() const { return opts_; }
  /// The last frame's field labels, machines first (in layout order), then robots; empty when
  /// the frame has no text (FrameOptions::labels off, or no FreeType).
  const std::vector<LabelBox>& labels() const;

 private:
  FrameOptions opts_;
  std::unique_ptr<detail::Canvas> canvas_;  // render/canvas.h
};

/// Writes RGBA pixels (top row first, w*h*4 bytes) as an 8-bit RGB PNG (frames are opaque; the
/// alpha bytes are dropped), zlib level 1, PNG_FILTER_NONE. Throws std::runtime_error naming `path` on any failure.
void write_png(const std::string& path, const std::vector<uint8_t>& rgba, int w, int h);

/// File name of the snapshot at simulated time t seconds: "frame_0120.0.png" (tenths,
/// zero-padded to four integer digits so that names sort by time).
std::string frame_name(double t_s);

/// Snapshots: for each requested simulated time (seconds of simulated time since the log's
/// start, i.e. event timestamp / 1e6) writes out_dir/frame_name(t) drawn from the last
/// WORLD_STATE at or before t (and the last GAME_STATE at or before t). Times before the first
/// WORLD_STATE write nothing; duplicate times write one file. Creates out_dir if needed.
/// Returns the number of frames written.
int render_log(const std::string& log_path, const domain::FieldLayout& layout,
               const std::vector<double>& times_s, const std::string& out_dir,
               const FrameOptions& opts);

/// Replay: a frame every `every_s` simulated seconds, t = 0, every_s, 2*every_s, ... up to the
/// last WORLD_STATE of the log, written as out_dir/replay_00000.png, replay_00001.png, ...
/// (consecutive numbers, as ffmpeg's image2 demuxer wants), with steady_labels on (robots' goal
/// boxes keep their place from frame to frame while it stays clear). Returns the number of frames.
/// Throws std::runtime_error if every_s <= 0.
int render_replay(const std::string& log_path, const domain::FieldLayout& layout, double every_s,
                  const std::string& out_dir, const FrameOptions& opts);

/// A window of a game for a replay: frames at from_s, from_s + every_s, ... while <= to_s
/// (and not after the log's last WORLD_STATE).
struct ReplayWindow {
  double every_s = 1;
  double from_s = 0;
  double to_s = 1e18;
  /// Called with each frame's RGBA pixels after its PNG is written (e.g. to feed a video encoder).
  std::function<void(const std::vector<uint8_t>& rgba)> on_frame;
};
/// Replay of a window (numbering from replay_00000.png as above). Throws LogError (file, byte
/// offset) on an empty, foreign, truncated or corrupt log, after writing the frames before the
/// damage; std::runtime_error on a bad window or an unwritable output.
int render_replay(const std::string& log_path, const domain::FieldLayout& layout, const ReplayWindow& w,
                  const std::string& out_dir, const FrameOptions& opts);

/// The ffmpeg command that turns a replay directory into out_dir/replay.mp4 at `fps` frames
/// per second. Only a string: the caller decides whether ffmpeg exists and runs it.
std::string video_command(const std::string& out_dir, double fps);

}  // namespace rcll::render
