#pragma once

// Private helpers shared by the evaluations: validated labels of a pair of
// runs, with classes mapped to common ids and per-frame lookups.
#include <string>
#include <utility>
#include <vector>

#include "artis/io/labels.h"
#include "artis/util/types.h"

namespace artis::eval::internal {

struct IndexedSegment {
  int cls = -1;  ///< Common class id.
  int start = 0;
  int end = 0;  ///< Inclusive.
  int length() const { return end - start + 1; }
};

/// The labels of the reference and observation runs with common class ids.
struct PairLabels {
  /// Class names by id (may be empty strings).
  std::vector<std::string> class_names;
  std::vector<IndexedSegment> ref;
  std::vector<IndexedSegment> obs;
  /// Per-frame segment index (-1 = unlabelled), frames 0..end of last segment.
  std::vector<int> ref_frame_segment;
  std::vector<int> obs_frame_segment;

  int RefSegment(int frame) const {
    return frame >= 0 && frame < static_cast<int>(ref_frame_segment.size())
               ? ref_frame_segment[frame]
               : -1;
  }
  int ObsSegment(int frame) const {
    return frame >= 0 && frame < static_cast<int>(obs_frame_segment.size())
               ? obs_frame_segment[frame]
               : -1;
  }
  int RefClass(int frame) const {
    const int s = RefSegment(frame);
    return s < 0 ? -1 : ref[s].cls;
  }
  int ObsClass(int frame) const {
    const int s = ObsSegment(frame);
    return s < 0 ? -1 : obs[s].cls;
  }
  int NumClasses() const { return static_cast<int>(class_names.size()); }
};

/// Validates both runs' labels (start >= 0, end >= start, no overlap within a
/// run; throws std::invalid_argument naming the run) and maps classes to ids:
/// Segment::action_id when every segment of both runs has one (>= 0),
/// otherwise the order of first appearance of the names (reference first).
PairLabels IndexPairLabels(const io::RunLabels& ref, const io::RunLabels& obs);

/// The distinct (obs_frame, ref_frame) points of `matches`, sorted; counts
/// the matches without a reference frame and the duplicates. Throws
/// std::invalid_argument on obs_frame < 0 or ref_frame < kNoMatch.
std::vector<std::pair<int, int>> MatchedPoints(const Matches& matches,
                                               int* num_no_match,
                                               int* num_duplicates);

}  // namespace artis::eval::internal
