// The domain's enum names: one table per enum serves printing and parsing, so every value
// prints as the name that parses back to it, and only the documented spellings are accepted.
#include <gtest/gtest.h>

#include "domain/enum_names.h"
#include "domain/machine_state.h"
#include "domain/types.h"

namespace rcll::domain {
namespace {

TEST(EnumNames, EveryValueRoundTrips) {
  for (auto c : {BaseColor::Red, BaseColor::Black, BaseColor::Silver, BaseColor::Clear})
    EXPECT_EQ(base_from_string(to_string(c)), c) << to_string(c);
  for (auto c : {RingColor::Blue, RingColor::Green, RingColor::Orange, RingColor::Yellow})
    EXPECT_EQ(ring_from_string(to_string(c)), c) << to_string(c);
  for (auto c : {CapColor::Black, CapColor::Grey}) EXPECT_EQ(cap_from_string(to_string(c)), c) << to_string(c);
  for (auto t : {MachineType::BS, MachineType::DS, MachineType::SS, MachineType::RS, MachineType::CS})
    EXPECT_EQ(machine_type_from_string(to_string(t)), t) << to_string(t);
  for (auto s : {MachineState::Idle, MachineState::Prepared, MachineState::Processing, MachineState::Processed,
                 MachineState::ReadyAtOutput, MachineState::WaitIdle, MachineState::Broken, MachineState::Down})
    EXPECT_EQ(machine_state_from_string(to_string(s)), s) << to_string(s);
}

TEST(EnumNames, WireNames) {
  EXPECT_STREQ(to_string(BaseColor::None), "BASE_NONE");
  EXPECT_STREQ(to_string(RingColor::Yellow), "RING_YELLOW");
  EXPECT_STREQ(to_string(CapColor::Grey), "CAP_GREY");
  EXPECT_STREQ(to_string(MachineState::ReadyAtOutput), "READY-AT-OUTPUT");
  EXPECT_STREQ(to_string(Phase::Production), "PRODUCTION");
  EXPECT_STREQ(to_string(Phase::PostGame), "POST_GAME");
  // A value outside the table prints the fallback instead of reading past the table.
  EXPECT_STREQ(to_string(static_cast<MachineType>(9)), "?");
  EXPECT_STREQ(to_string(static_cast<RingColor>(7)), "RING_NONE");
}

TEST(EnumNames, AcceptedSpellings) {
  EXPECT_EQ(base_from_string("red"), BaseColor::Red);  // without prefix, any case
  EXPECT_EQ(ring_from_string("Ring_Green"), RingColor::Green);
  EXPECT_EQ(cap_from_string("gray"), CapColor::Grey);  // both spellings of grey
  EXPECT_EQ(cap_from_string("CAP_GRAY"), CapColor::Grey);
  EXPECT_EQ(machine_type_from_string("rs"), MachineType::RS);
  // NONE is no colour one can ask for; unknown and doubled prefixes are refused.
  EXPECT_EQ(base_from_string("BASE_NONE"), std::nullopt);
  EXPECT_EQ(ring_from_string("NONE"), std::nullopt);
  EXPECT_EQ(base_from_string("BASE_BASE_RED"), std::nullopt);
  EXPECT_EQ(cap_from_string("CAP_RED"), std::nullopt);
  EXPECT_EQ(machine_type_from_string(""), std::nullopt);
  // Machine states are wire strings: exact, upper case.
  EXPECT_EQ(machine_state_from_string("idle"), std::nullopt);
  EXPECT_EQ(machine_state_from_string("READY-AT-OUTPUT"), MachineState::ReadyAtOutput);
}

TEST(EnumNames, PairTablesPrintTheFirstName) {
  enum class E { A = 3, B = 10 };
  constexpr EnumName<E> table[] = {{E::A, "a"}, {E::B, "b"}, {E::B, "bee"}};
  static_assert(name_of(table, E::A)[0] == 'a');
  EXPECT_STREQ(name_of(table, E::B), "b");
  EXPECT_EQ(value_of(table, "bee"), E::B);
  EXPECT_EQ(value_of(table, "c"), std::nullopt);
  EXPECT_STREQ(name_of(table, static_cast<E>(4), "none"), "none");
}

}  // namespace
}  // namespace rcll::domain
