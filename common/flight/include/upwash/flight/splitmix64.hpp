// SplitMix64: a well-mixed 64-bit value from a counter, the one mixing function behind every
// counter-based random stream here (measurement noise, Monte Carlo and robustness starts and seeds),
// so that a stream depends on its key only, never on how long a process lived.
#pragma once

#include <cstdint>

namespace upwash::flight {

/// SplitMix64's output for `x` (Steele, Lea and Flood's constants).
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace upwash::flight
