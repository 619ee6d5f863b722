#include "artis/eval/baselines.h"

#include <limits>
#include <random>

#include "artis/util/check.h"

namespace artis::eval {
namespace {

void CheckSizes(const char* what, int ref_frames, int obs_frames) {
  ARTIS_THROW_CHECK(ref_frames >= 1 && obs_frames >= 0,
                    what << ": ref_frames = " << ref_frames
                         << " (must be >= 1), obs_frames = " << obs_frames
                         << " (must be >= 0)");
}

}  // namespace

Matches LinearTimeWarpMatches(int ref_frames, int obs_frames) {
  CheckSizes("LinearTimeWarpMatches", ref_frames, obs_frames);
  Matches matches(obs_frames);
  const int64_t span = static_cast<int64_t>(ref_frames) - 1;
  const int64_t den = static_cast<int64_t>(obs_frames) - 1;
  for (int j = 0; j < obs_frames; ++j) {
    matches[j].obs_frame = j;
    // round(j * span / den), halves up, in integers.
    matches[j].ref_frame =
        den <= 0 ? 0 : static_cast<int>((2 * j * span + den) / (2 * den));
  }
  return matches;
}

Matches RandomMatches(int ref_frames, int obs_frames, uint64_t seed) {
  CheckSizes("RandomMatches", ref_frames, obs_frames);
  std::mt19937_64 rng(seed);
  Matches matches(obs_frames);
  for (int j = 0; j < obs_frames; ++j) {
    matches[j].obs_frame = j;
    matches[j].ref_frame =
        static_cast<int>(rng() % static_cast<uint64_t>(ref_frames));
  }
  return matches;
}

std::vector<uint64_t> RandomBaselineOptions::Seeds() const {
  std::vector<uint64_t> s;
  for (int k = 0; k < seeds; ++k) s.push_back(first_seed + k);
  return s;
}

bool RandomBaselineOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(seeds, 1);
  return true;
}

}  // namespace artis::eval
