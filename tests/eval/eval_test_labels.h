#pragma once

// Hand-written labels for the evaluation tests.
#include <string>
#include <tuple>
#include <vector>

#include "artis/io/labels.h"
#include "artis/util/types.h"

namespace artis::eval::test {

/// Labels from (action id, start, end) triples; names "A", "B", ... by id.
inline io::RunLabels Labels(
    const std::vector<std::tuple<int, int, int>>& segments) {
  io::RunLabels labels;
  for (const auto& [id, start, end] : segments) {
    io::Segment s;
    s.action = std::string(1, static_cast<char>('A' + id));
    s.action_id = id;
    s.start = start;
    s.end = end;
    labels.segments.push_back(s);
  }
  return labels;
}

/// Matches obs_frame -> ref_frame for obs in [obs_begin, obs_end).
inline void AddLine(int obs_begin,
                    int obs_end,
                    int ref_offset,
                    Matches* matches) {
  for (int o = obs_begin; o < obs_end; ++o) {
    Match m;
    m.obs_frame = o;
    m.ref_frame = o + ref_offset;
    matches->push_back(m);
  }
}

inline Match MakeMatch(int obs, int ref) {
  Match m;
  m.obs_frame = obs;
  m.ref_frame = ref;
  return m;
}

}  // namespace artis::eval::test
