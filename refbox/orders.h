#pragma once
// The 2019 order generator and ring assignment (rcll-rules-2019.md sections 4 and 5):
// the order table as data, randomised from a seeded stream.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "domain/game_setup.h"
#include "domain/random.h"

namespace rcll::refbox {

/// One row of the 2019 order table. Ranges are inclusive production seconds.
struct OrderTemplate {
  int id;
  int complexity;
  int quantity;
  int start_lo, start_hi;        // window start
  int lead_lo, lead_hi;          // activation lead before the start
  int duration_lo, duration_hi;  // window length
  bool overtime;                 // allow-overtime: the window may end after production
};
/// The nine rows (ids 1..9).
const std::vector<OrderTemplate>& order_table_2019();

/// Ring colours per RS and their costs, the same for both teams.
struct RingSetup {
  std::map<std::string, std::vector<domain::RingColor>> rs_rings;  // "C-RS1" / "M-RS1" ... -> (dispenser 0, 1)
  std::map<domain::RingColor, int> cost;                           // additional bases 0..2
  std::vector<domain::RingColor> r;                                // r1..r4 (for order rings)
};

/// Shuffles r1..r4, RS1 = (r1, r2), RS2 = (r3, r4); r1, r3 cost {2, 1}, r2, r4 cost 0.
RingSetup make_rings(domain::Rng& rng);
/// Orders from the table: windows, activation, gate, colours, rings, competitive.
/// `production_s` replaces 1020 as the production end.
std::vector<domain::Order> make_orders(domain::Rng& rng, const RingSetup& rings, int production_s = 1020);

/// The game's rings and orders: those of a refbox report when the setup has them, else
/// generated from streams "refbox/rings" and "refbox/orders" of seed.
struct GameOrders {
  RingSetup rings;
  std::vector<domain::Order> orders;
};
GameOrders game_orders(uint64_t seed, const domain::GameSetup& setup, int production_s = 1020);

}  // namespace rcll::refbox
