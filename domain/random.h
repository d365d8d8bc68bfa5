#pragma once
// Seeded randomness. Every random decision draws from a named stream derived from the
// scenario seed (architecture.md section 5): Rng(seed, "sim/grasp/cyan/2"). Adding a stream
// does not shift the others. The generator (xoshiro256**) and the distributions are ours, so
// results are identical on every platform and standard library.
#include <cstdint>
#include <string>
#include <vector>

namespace rcll::domain {

uint64_t splitmix64(uint64_t& state);
/// Stateless hash of a seed and up to four integers, for decisions keyed by identity
/// (e.g. network faults by (sender, receiver, seq)). Returns a uniform 64-bit value.
uint64_t hash_mix(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0, uint64_t d = 0);
/// Uniform double in [0, 1) from a 64-bit value.
inline double unit_from_bits(uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }
/// Seed of the stream `name` of a scenario seed (FNV-1a of the name mixed with the seed).
uint64_t stream_seed(uint64_t seed, const std::string& name);

class Rng {
 public:
  Rng(uint64_t seed, const std::string& stream);
  explicit Rng(uint64_t raw_seed);
  uint64_t next();
  /// Uniform integer in [lo, hi], inclusive (the refbox's `random a b`).
  int64_t uniform_int(int64_t lo, int64_t hi);
  /// Uniform double in [0, 1).
  double uniform();
  /// True with probability p.
  bool chance(double p) { return uniform() < p; }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<std::size_t>(uniform_int(0, static_cast<int64_t>(i) - 1))]);
  }

 private:
  uint64_t s_[4];
};

}  // namespace rcll::domain
