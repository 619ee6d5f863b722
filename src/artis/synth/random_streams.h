#pragma once

// Private: the synthetic generator's random streams. Every stream is an
// mt19937 seeded from the user seed and a purpose tag, and its numbers are
// turned into values by hand, so that a dataset is the same on every
// standard library.

#include <cstdint>
#include <random>

namespace artis::synth::internal {

// An mt19937 seeded from the user seed and a purpose tag (no global state).
inline std::mt19937 MakeRng(uint32_t seed,
                            uint32_t a,
                            uint32_t b = 0,
                            uint32_t c = 0) {
  std::seed_seq seq{seed, a, b, c, 0x5a17u};
  return std::mt19937(seq);
}

inline double Uniform(std::mt19937* rng, double lo, double hi) {
  // Not std::uniform_real_distribution: its output is implementation-defined;
  // this keeps datasets identical across standard libraries.
  const double u = static_cast<double>((*rng)()) / 4294967296.0;
  return lo + (hi - lo) * u;
}

inline int UniformInt(std::mt19937* rng, int lo, int hi) {  // inclusive
  if (hi <= lo) return lo;
  return lo + static_cast<int>((*rng)() % static_cast<uint32_t>(hi - lo + 1));
}

enum Stream : uint32_t {
  kDurations = 1,
  kRun = 2,
  kPerson = 3,
  kTexture = 4,
  kFrame = 5
};

}  // namespace artis::synth::internal
