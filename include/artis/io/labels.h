#pragma once

#include <string>
#include <vector>

namespace artis::io {

/// One labelled segment of a run: frames [start, end], both inclusive.
struct Segment {
  std::string action;
  int start = 0;
  int end = 0;
  /// Index of `action` in the task's action list.
  int action_id = -1;
  int length() const { return end - start + 1; }
};

/// The labels of one run (`<run>.csv`, header `action,start,end`).
/// Segments are sorted by start and do not overlap; an action may occur in
/// several segments (other macro orders). Frames in no segment are unlabelled.
struct RunLabels {
  /// File the labels were read from (for messages).
  std::string path;
  std::vector<Segment> segments;

  /// Per-frame action id for frames 0..num_frames-1; -1 = unlabelled.
  std::vector<int> FrameActions(int num_frames) const;
  /// One past the last labelled frame (0 when empty).
  int EndFrame() const;
};

/// Reads the action list of a task (`actions.txt`: one action name a line,
/// in reference order; blank lines and lines starting with '#' are skipped).
/// Throws IoError on a missing file, an empty list or a duplicate name.
std::vector<std::string> ReadActionList(const std::string& path);

/// Reads and validates a label CSV. With a non-empty `actions` list, an
/// action not in it is an error. With `num_frames` >= 0, a segment past the
/// last frame is an error. Errors throw IoError naming the file, line and
/// field: missing or duplicate header, wrong column count, non-integers,
/// negative frames, end < start, overlapping segments, unknown action.
RunLabels ReadRunLabels(const std::string& path,
                        const std::vector<std::string>& actions = {},
                        int num_frames = -1);

/// Writes labels as CSV (header `action,start,end`), atomically.
void WriteRunLabels(const std::string& path, const RunLabels& labels);

/// Per-frame action ids → segments (runs of equal non-negative ids).
RunLabels SegmentsFromFrameActions(const std::vector<int>& frame_actions,
                                   const std::vector<std::string>& actions);

}  // namespace artis::io
