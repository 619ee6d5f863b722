#pragma once

// True alignment of a pair of runs. A synthetic run <run>.align.csv
// ("frame,ref_frame") maps its frames onto run 0 (-1 = undefined). For a pair
// (ref i, obs j) the truth of obs frame f is the first frame of run i that
// its alignment maps to the same run-0 frame as f (run 0 maps onto itself);
// -1 where there is none.

#include <string>
#include <vector>

namespace artis::pipeline {

/// Reads a true-alignment file ("frame,ref_frame" rows); throws IoError.
std::vector<int> ReadAlignmentFile(const std::string& path);

/// The truth of a pair from per-run alignments onto run 0 (see above); an
/// empty alignment stands for run 0 itself only when `*_is_run0`; otherwise
/// the result is empty (unknown).
std::vector<int> ComposeAlignment(const std::vector<int>& ref_to_run0,
                                  bool ref_is_run0,
                                  const std::vector<int>& obs_to_run0,
                                  bool obs_is_run0,
                                  int ref_frames,
                                  int obs_frames);

}  // namespace artis::pipeline
