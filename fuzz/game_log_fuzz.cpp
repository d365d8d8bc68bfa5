// Fuzzes the bounded game-log reader and the decoding of every message type the bench and the
// renderer read from a log (WORLD_STATE, GAME_STATE, REPORT, MUTEX).
#include <cstdint>
#include <string>

#include "bus/log_reader.h"
#include "fuzz/fuzz_util.h"
#include "rcll/game_state_t.hpp"
#include "rcll/mutex_t.hpp"
#include "rcll/report_event_t.hpp"
#include "rcll/world_state_t.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string p = rcll::fuzz::input_file(data, size, ".lcmlog");
  try {
    rcll::bus::LogReader r(p);
    rcll::bus::LogEvent ev;
    rcll::world_state_t ws;
    rcll::game_state_t gs;
    rcll::report_event_t re;
    rcll::mutex_t mx;
    while (r.next(ev)) {
      // every payload through every decoder: corrupt data must be refused, never crash
      (void)rcll::bus::decode_message(ws, ev.data);
      (void)rcll::bus::decode_message(gs, ev.data);
      (void)rcll::bus::decode_message(re, ev.data);
      (void)rcll::bus::decode_message(mx, ev.data);
    }
    (void)rcll::bus::summarize_log(p);
  } catch (const rcll::bus::LogReadError&) {
  }
  return 0;
}
