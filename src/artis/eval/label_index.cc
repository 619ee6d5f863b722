#include "artis/eval/label_index.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "artis/util/check.h"

namespace artis::eval::internal {
namespace {

std::string RunName(const io::RunLabels& labels, const char* role) {
  return std::string(role) + " labels" +
         (labels.path.empty() ? "" : " '" + labels.path + "'");
}

std::vector<int> FrameSegments(const std::vector<IndexedSegment>& segments,
                               const std::string& name) {
  int end = 0;
  for (const auto& s : segments) end = std::max(end, s.end + 1);
  std::vector<int> frame_segment(end, -1);
  for (size_t i = 0; i < segments.size(); ++i) {
    for (int f = segments[i].start; f <= segments[i].end; ++f) {
      ARTIS_THROW_CHECK(frame_segment[f] < 0,
                        name << ": segments " << frame_segment[f] << " and "
                             << i << " overlap at frame " << f);
      frame_segment[f] = static_cast<int>(i);
    }
  }
  return frame_segment;
}

void CheckSegments(const io::RunLabels& labels, const std::string& name) {
  for (size_t i = 0; i < labels.segments.size(); ++i) {
    const auto& s = labels.segments[i];
    ARTIS_THROW_CHECK(s.start >= 0,
                      name << ": segment " << i << " ('" << s.action
                           << "') has start = " << s.start << " < 0");
    ARTIS_THROW_CHECK(s.end >= s.start,
                      name << ": segment " << i << " ('" << s.action
                           << "') has end = " << s.end
                           << " < start = " << s.start);
  }
}

}  // namespace

PairLabels IndexPairLabels(const io::RunLabels& ref, const io::RunLabels& obs) {
  const std::string ref_name = RunName(ref, "reference");
  const std::string obs_name = RunName(obs, "observation");
  CheckSegments(ref, ref_name);
  CheckSegments(obs, obs_name);

  bool by_id = true;
  for (const auto* labels : {&ref, &obs}) {
    for (const auto& s : labels->segments) by_id = by_id && s.action_id >= 0;
  }

  PairLabels out;
  std::map<std::string, int> name_to_id;
  auto class_of = [&](const io::Segment& s) {
    if (by_id) {
      if (static_cast<int>(out.class_names.size()) <= s.action_id) {
        out.class_names.resize(s.action_id + 1);
      }
      if (out.class_names[s.action_id].empty())
        out.class_names[s.action_id] = s.action;
      return s.action_id;
    }
    auto [it, inserted] =
        name_to_id.emplace(s.action, static_cast<int>(out.class_names.size()));
    if (inserted) out.class_names.push_back(s.action);
    return it->second;
  };
  for (const auto& s : ref.segments)
    out.ref.push_back({class_of(s), s.start, s.end});
  for (const auto& s : obs.segments)
    out.obs.push_back({class_of(s), s.start, s.end});
  out.ref_frame_segment = FrameSegments(out.ref, ref_name);
  out.obs_frame_segment = FrameSegments(out.obs, obs_name);
  return out;
}

std::vector<std::pair<int, int>> MatchedPoints(const Matches& matches,
                                               int* num_no_match,
                                               int* num_duplicates) {
  std::vector<std::pair<int, int>> points;
  points.reserve(matches.size());
  *num_no_match = 0;
  for (size_t i = 0; i < matches.size(); ++i) {
    const Match& m = matches[i];
    ARTIS_THROW_CHECK(
        m.obs_frame >= 0,
        "matches[" << i << "].obs_frame = " << m.obs_frame << " must be >= 0");
    ARTIS_THROW_CHECK(m.ref_frame >= kNoMatch,
                      "matches[" << i << "].ref_frame = " << m.ref_frame
                                 << " must be >= 0 or kNoMatch (" << kNoMatch
                                 << ")");
    if (m.ref_frame == kNoMatch) {
      ++*num_no_match;
    } else {
      points.emplace_back(m.obs_frame, m.ref_frame);
    }
  }
  std::sort(points.begin(), points.end());
  const auto unique_end = std::unique(points.begin(), points.end());
  *num_duplicates = static_cast<int>(points.end() - unique_end);
  points.erase(unique_end, points.end());
  return points;
}

}  // namespace artis::eval::internal
