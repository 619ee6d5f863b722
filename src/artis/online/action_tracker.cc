#include "artis/online/action_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "artis/util/check.h"

namespace artis::online {

io::RunLabels ResolveReferenceActions(
    const io::RunLabels& ref_labels,
    const std::vector<std::string>& action_list,
    int ref_frames,
    std::vector<std::string>* actions) {
  *actions = action_list;
  io::RunLabels labels = ref_labels;
  ARTIS_THROW_CHECK(!labels.segments.empty(),
                    "OnlineRecognizer: the reference labels have no segment");
  for (auto& seg : labels.segments) {
    auto it = std::find(actions->begin(), actions->end(), seg.action);
    if (it == actions->end()) {
      ARTIS_THROW_CHECK(action_list.empty(),
                        "OnlineRecognizer: reference label action \""
                            << seg.action << "\" is not in the action list");
      actions->push_back(seg.action);
      it = actions->end() - 1;
    }
    seg.action_id = static_cast<int>(it - actions->begin());
    ARTIS_THROW_CHECK(seg.start >= 0 && seg.end >= seg.start,
                      "OnlineRecognizer: bad reference segment "
                          << seg.action << " [" << seg.start << ", " << seg.end
                          << "]");
    ARTIS_THROW_CHECK(seg.end < ref_frames,
                      "OnlineRecognizer: reference segment "
                          << seg.action << " ends at frame " << seg.end
                          << " but the reference has " << ref_frames
                          << " frames");
  }
  return labels;
}

ActionTracker::ActionTracker(const io::RunLabels& labels,
                             const std::vector<std::string>& actions,
                             int ref_frames,
                             const OnlineRecognizerOptions& options)
    : options_(options), labels_(labels), actions_(actions) {
  ThrowIfInvalid(options_, "OnlineRecognizerOptions");
  ARTIS_THROW_CHECK(
      ref_frames > 0,
      "ActionTracker: the reference has " << ref_frames << " frames");
  segment_of_frame_.assign(ref_frames, -1);
  labelled_total_ = 0;
  for (size_t k = 0; k < labels_.segments.size(); ++k) {
    const auto& seg = labels_.segments[k];
    ARTIS_THROW_CHECK(
        seg.action_id >= 0 && seg.action_id < static_cast<int>(actions_.size()),
        "ActionTracker: segment " << k << " (" << seg.action
                                  << ") has action_id " << seg.action_id);
    ARTIS_THROW_CHECK(
        seg.start >= 0 && seg.end >= seg.start && seg.end < ref_frames,
        "ActionTracker: bad reference segment "
            << seg.action << " [" << seg.start << ", " << seg.end << "] of "
            << ref_frames << " frames");
    for (int f = seg.start; f <= seg.end; ++f) {
      ARTIS_THROW_CHECK(
          segment_of_frame_[f] < 0,
          "OnlineRecognizer: reference segments overlap at frame " << f);
      segment_of_frame_[f] = static_cast<int>(k);
    }
    labelled_total_ += seg.length();
  }
  visited_.assign(labels_.segments.size(), 0);
  dwell_.assign(labels_.segments.size(), 0);
  speed_obs_.assign(options_.speed_window, 0);
  speed_ref_.assign(options_.speed_window, 0);
  speed_time_.assign(options_.speed_window, 0.0);
  Reset();
}

void ActionTracker::Reset() {
  raw_segment_ = candidate_ = current_ = -1;
  candidate_count_ = 0;
  std::fill(visited_.begin(), visited_.end(), 0);
  std::fill(dwell_.begin(), dwell_.end(), 0);
  revisit_ = false;
  visited_frames_ = 0;
  speed_count_ = 0;
  speed_ = 1.0;
}

size_t ActionTracker::state_size() const {
  return visited_.size() + speed_obs_.size() + speed_ref_.size() +
         speed_time_.size() + dwell_.size();
}

int ActionTracker::NextSegmentAction() const {
  if (current_ < 0) {
    return labels_.segments.empty() ? -1 : labels_.segments[0].action_id;
  }
  const int cur_action = labels_.segments[current_].action_id;
  if (options_.next_action_rule == NextActionRule::kFirstPending && !revisit_) {
    for (size_t k = 0; k < labels_.segments.size(); ++k) {
      if (!visited_[k] && labels_.segments[k].action_id != cur_action)
        return labels_.segments[k].action_id;
    }
  }
  const size_t next = static_cast<size_t>(current_) + 1;
  return next < labels_.segments.size() ? labels_.segments[next].action_id : -1;
}

void ActionTracker::Update(const Match& match, float confidence, Estimate* e) {
  Update(match,
         confidence,
         options_.fps > 0.0 ? match.obs_frame / options_.fps
                            : static_cast<double>(match.obs_frame),
         e);
}

void ActionTracker::Update(const Match& match,
                           float confidence,
                           double time,
                           Estimate* e) {
  ARTIS_THROW_CHECK(
      match.ref_frame >= kNoMatch &&
          match.ref_frame < static_cast<int>(segment_of_frame_.size()),
      "ActionTracker: ref_frame "
          << match.ref_frame << " of obs frame " << match.obs_frame
          << " outside the " << segment_of_frame_.size() << "-frame reference");
  e->frame = match.obs_frame;
  e->ref_frame = match.ref_frame;
  e->score = match.ref_frame == kNoMatch
                 ? std::numeric_limits<float>::quiet_NaN()
                 : match.score;
  e->confidence = confidence;
  e->announced =
      match.ref_frame != kNoMatch && confidence >= options_.min_confidence;
  if (e->announced) {
    const int seg = segment_of_frame_[match.ref_frame];
    if (seg >= 0) raw_segment_ = seg;
    if (raw_segment_ >= 0 && raw_segment_ != current_) {
      if (raw_segment_ == candidate_) {
        ++candidate_count_;
      } else {
        candidate_ = raw_segment_;
        candidate_count_ = 1;
      }
      if (candidate_count_ >= options_.hysteresis_frames) {
        current_ = candidate_;
        revisit_ = visited_[current_] != 0;
        candidate_ = -1;
        candidate_count_ = 0;
        speed_count_ = 0;  // a new segment: the speed restarts
      }
    } else {
      candidate_ = -1;
      candidate_count_ = 0;
    }
    // Speed: slope of the matched frame over the recent frames in the
    // current segment.
    if (current_ >= 0 && segment_of_frame_[match.ref_frame] == current_) {
      const int W = options_.speed_window;
      const int slot = speed_count_ % W;
      speed_obs_[slot] = match.obs_frame;
      speed_ref_[slot] = match.ref_frame;
      speed_time_[slot] = time;
      ++speed_count_;
      const int n = std::min(speed_count_, W);
      if (n >= 2) {
        const int oldest = (speed_count_ - n) % W;
        // Observation frames elapsed, from the time stamps (in nominal
        // frames of 1 / fps), so dropped frames do not count.
        const double dobs = (speed_time_[slot] - speed_time_[oldest]) *
                            (options_.fps > 0.0 ? options_.fps : 1.0);
        const double dref = speed_ref_[slot] - speed_ref_[oldest];
        if (dobs > 0.0) {
          speed_ =
              std::clamp(dref / dobs, options_.min_speed, options_.max_speed);
        }
      }
    }
  }
  // A segment is visited once it has been current for visit_fraction of its
  // reference length (a short spurious match does not make it done).
  if (current_ >= 0 && !visited_[current_]) {
    ++dwell_[current_];
    const int len = labels_.segments[current_].length();
    if (dwell_[current_] >= options_.visit_fraction * len) {
      visited_[current_] = 1;
      visited_frames_ += len;
    }
  }
  e->segment = current_;
  e->speed = speed_;
  e->action_probabilities.assign(actions_.size(), 0.0);
  if (current_ >= 0) {
    e->action_probabilities[labels_.segments[current_].action_id] = 1.0;
  }
  if (current_ >= 0) {
    const auto& seg = labels_.segments[current_];
    e->action_id = seg.action_id;
    e->action = actions_[seg.action_id];
    // Where in the current segment: the matched frame when it lies in it,
    // else the segment's start.
    int pos = seg.start;
    if (match.ref_frame != kNoMatch && match.ref_frame >= seg.start &&
        match.ref_frame <= seg.end) {
      pos = match.ref_frame;
    }
    const int done = visited_frames_ - (visited_[current_] ? seg.length() : 0) +
                     (pos - seg.start + 1);
    e->progress =
        labelled_total_ > 0
            ? std::clamp(static_cast<double>(done) / labelled_total_, 0.0, 1.0)
            : 0.0;
    e->frames_to_next = (seg.end - pos + 1) / speed_;
    e->seconds_to_next = options_.fps > 0.0
                             ? e->frames_to_next / options_.fps
                             : std::numeric_limits<double>::quiet_NaN();
  } else {
    e->action_id = -1;
    e->action.clear();
  }
  e->next_action_id = NextSegmentAction();
  if (e->next_action_id >= 0) {
    e->next_action = actions_[e->next_action_id];
  } else {
    e->next_action.clear();
  }
}

std::vector<Estimate> TrackMatches(const Matches& matches,
                                   int obs_frames,
                                   const io::RunLabels& ref_labels,
                                   const std::vector<std::string>& action_list,
                                   int ref_frames,
                                   const OnlineRecognizerOptions& options,
                                   float confidence) {
  ARTIS_THROW_CHECK(obs_frames >= 0,
                    "TrackMatches: obs_frames = " << obs_frames);
  std::vector<std::string> actions;
  const io::RunLabels labels =
      ResolveReferenceActions(ref_labels, action_list, ref_frames, &actions);
  ActionTracker tracker(labels, actions, ref_frames, options);
  // The first match with a reference frame per observation frame.
  std::vector<const Match*> first(obs_frames, nullptr);
  for (const Match& m : matches) {
    if (m.obs_frame < 0 || m.obs_frame >= obs_frames) continue;
    if (m.ref_frame == kNoMatch || first[m.obs_frame] != nullptr) continue;
    first[m.obs_frame] = &m;
  }
  std::vector<Estimate> estimates(obs_frames);
  for (int f = 0; f < obs_frames; ++f) {
    Match m;
    if (first[f] != nullptr) m = *first[f];
    m.obs_frame = f;
    tracker.Update(m, first[f] != nullptr ? confidence : 0.0f, &estimates[f]);
  }
  return estimates;
}

}  // namespace artis::online
