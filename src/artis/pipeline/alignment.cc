#include "artis/pipeline/alignment.h"

#include <algorithm>
#include <sstream>

#include "artis/util/atomic_file.h"
#include "artis/util/check.h"

namespace artis::pipeline {

std::vector<int> ReadAlignmentFile(const std::string& path) {
  std::istringstream in(ReadFileToString(path));
  std::string line;
  std::vector<int> align;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.rfind("frame", 0) == 0) continue;
    if (line.empty() || line == "\r") continue;
    int frame = 0, ref = 0;
    char comma = 0;
    std::istringstream row(line);
    if (!(row >> frame >> comma >> ref) || comma != ',' || frame < 0 ||
        ref < -1) {
      throw IoError(path + ":" + std::to_string(lineno) +
                    ": expected 'frame,ref_frame', got '" + line + "'");
    }
    if (frame >= static_cast<int>(align.size())) align.resize(frame + 1, -1);
    align[frame] = ref;
  }
  return align;
}

std::vector<int> ComposeAlignment(const std::vector<int>& ref_to_run0,
                                  bool ref_is_run0,
                                  const std::vector<int>& obs_to_run0,
                                  bool obs_is_run0,
                                  int ref_frames,
                                  int obs_frames) {
  if ((ref_to_run0.empty() && !ref_is_run0) ||
      (obs_to_run0.empty() && !obs_is_run0)) {
    return {};
  }
  auto to_run0 = [](const std::vector<int>& a, bool is_run0, int n, int f) {
    if (a.empty() && is_run0) return f < n ? f : -1;
    return f < static_cast<int>(a.size()) ? a[f] : -1;
  };
  // Run-0 frame -> first reference frame showing it.
  int max0 = 0;
  for (int g = 0; g < ref_frames; ++g)
    max0 = std::max(max0, to_run0(ref_to_run0, ref_is_run0, ref_frames, g));
  for (int f = 0; f < obs_frames; ++f)
    max0 = std::max(max0, to_run0(obs_to_run0, obs_is_run0, obs_frames, f));
  std::vector<int> from_run0(max0 + 1, -1);
  for (int g = ref_frames - 1; g >= 0; --g) {
    const int r = to_run0(ref_to_run0, ref_is_run0, ref_frames, g);
    if (r >= 0) from_run0[r] = g;
  }
  std::vector<int> truth(obs_frames, -1);
  for (int f = 0; f < obs_frames; ++f) {
    const int r = to_run0(obs_to_run0, obs_is_run0, obs_frames, f);
    if (r >= 0) truth[f] = from_run0[r];
  }
  return truth;
}

}  // namespace artis::pipeline
