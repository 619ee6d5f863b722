#include "artis/online/anticipation.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "artis/util/check.h"

namespace artis::online {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

bool AnticipationOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(warmup_frames, 0);
  return true;
}

AnticipationEvaluator::AnticipationEvaluator(const io::RunLabels& labels,
                                             const AnticipationOptions& options)
    : labels_(labels), options_(options) {
  ThrowIfInvalid(options_, "AnticipationOptions");
  auto& segs = labels_.segments;
  std::sort(segs.begin(), segs.end(), [](const auto& a, const auto& b) {
    return a.start < b.start;
  });
  for (size_t k = 0; k + 1 < segs.size(); ++k) {
    ARTIS_THROW_CHECK(segs[k].end < segs[k + 1].start,
                      "AnticipationEvaluator: segments overlap at frame "
                          << segs[k + 1].start);
    if (segs[k].action == segs[k + 1].action) continue;
    TransitionResult t;
    t.frame = segs[k + 1].start;
    t.from_action = segs[k].action;
    t.to_action = segs[k + 1].action;
    transitions_.push_back(t);
  }
}

int AnticipationEvaluator::LabelledIn(int begin, int end) const {
  begin = std::max(begin, options_.warmup_frames);
  int count = 0;
  for (const auto& seg : labels_.segments) {
    const int lo = std::max(begin, seg.start);
    const int hi = std::min(end - 1, seg.end);
    if (hi >= lo) count += hi - lo + 1;
  }
  return count;
}

void AnticipationEvaluator::Add(int frame,
                                const std::string& action,
                                const std::string& next_action,
                                bool announced) {
  ARTIS_THROW_CHECK(frame > last_frame_,
                    "AnticipationEvaluator: frame " << frame << " after frame "
                                                    << last_frame_);
  // Frames skipped since the last estimate: labelled ones are wrong, and the
  // announcement streak breaks.
  if (frame > last_frame_ + 1) {
    labelled_ += LabelledIn(last_frame_ + 1, frame);
    streak_ = 0;
    streak_action_.clear();
    // Transitions whose decisive frame (t - 1) was skipped.
    while (next_transition_ < transitions_.size() &&
           transitions_[next_transition_].frame - 1 < frame) {
      ++next_transition_;
    }
  }
  last_frame_ = frame;
  // Current action.
  const auto& segs = labels_.segments;
  while (segment_ < segs.size() && segs[segment_].end < frame) ++segment_;
  if (frame >= options_.warmup_frames && segment_ < segs.size() &&
      segs[segment_].start <= frame) {
    ++labelled_;
    if (action == segs[segment_].action) ++correct_;
  }
  // Next-action streak.
  const bool counts = announced || !options_.require_announced;
  if (counts && !next_action.empty()) {
    if (next_action == streak_action_) {
      ++streak_;
    } else {
      streak_action_ = next_action;
      streak_ = 1;
    }
  } else {
    streak_ = 0;
    streak_action_.clear();
  }
  // Transitions decided at this frame (their new action starts at frame + 1).
  while (next_transition_ < transitions_.size() &&
         transitions_[next_transition_].frame - 1 <= frame) {
    TransitionResult& t = transitions_[next_transition_];
    if (t.frame - 1 == frame) {
      t.announced_next = next_action;
      t.anticipated = streak_ > 0 && streak_action_ == t.to_action;
      t.frames_early = t.anticipated ? streak_ : 0;
    }
    ++next_transition_;
  }
}

void AnticipationEvaluator::Add(const Estimate& estimate) {
  Add(estimate.frame,
      estimate.action,
      estimate.next_action,
      estimate.announced);
}

AnticipationReport AnticipationEvaluator::Finish() const {
  AnticipationReport r;
  r.transitions = transitions_;
  r.num_transitions = static_cast<int>(transitions_.size());
  double early = 0.0;
  for (const auto& t : transitions_) {
    if (t.anticipated) {
      ++r.num_anticipated;
      early += t.frames_early;
    }
  }
  r.anticipation_rate =
      r.num_transitions > 0
          ? static_cast<double>(r.num_anticipated) / r.num_transitions
          : kNaN;
  r.mean_frames_early =
      r.num_anticipated > 0 ? early / r.num_anticipated : kNaN;
  r.labelled_frames =
      labelled_ + LabelledIn(last_frame_ + 1, labels_.EndFrame());
  r.correct_frames = correct_;
  r.current_accuracy =
      r.labelled_frames > 0
          ? static_cast<double>(r.correct_frames) / r.labelled_frames
          : kNaN;
  return r;
}

std::string AnticipationReport::Report() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << "current action: " << correct_frames << " / " << labelled_frames
      << " labelled frames correct (" << current_accuracy << ")\n";
  out << "next action: " << num_anticipated << " / " << num_transitions
      << " transitions anticipated (" << anticipation_rate << "), mean "
      << mean_frames_early << " frames early\n";
  for (const auto& t : transitions) {
    out << "  frame " << t.frame << ": " << t.from_action << " -> "
        << t.to_action << ": announced \"" << t.announced_next << "\""
        << (t.anticipated ? ", anticipated " + std::to_string(t.frames_early) +
                                " frames early"
                          : ", missed")
        << "\n";
  }
  return out.str();
}

std::string AnticipationReport::ToJson() const {
  auto num = [](double v) -> nlohmann::json {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  nlohmann::json j;
  j["labelled_frames"] = labelled_frames;
  j["correct_frames"] = correct_frames;
  j["current_accuracy"] = num(current_accuracy);
  j["num_transitions"] = num_transitions;
  j["num_anticipated"] = num_anticipated;
  j["anticipation_rate"] = num(anticipation_rate);
  j["mean_frames_early"] = num(mean_frames_early);
  j["transitions"] = nlohmann::json::array();
  for (const auto& t : transitions) {
    j["transitions"].push_back({{"frame", t.frame},
                                {"from", t.from_action},
                                {"to", t.to_action},
                                {"announced_next", t.announced_next},
                                {"anticipated", t.anticipated},
                                {"frames_early", t.frames_early}});
  }
  return j.dump();
}

AnticipationReport EvaluateAnticipation(
    const io::RunLabels& labels,
    const std::vector<std::string>& current_actions,
    const std::vector<std::string>& next_actions,
    const std::vector<bool>& announced,
    const AnticipationOptions& options) {
  ARTIS_THROW_CHECK_EQ(current_actions.size(), next_actions.size());
  ARTIS_THROW_CHECK(
      announced.empty() || announced.size() == current_actions.size(),
      "EvaluateAnticipation: announced has " << announced.size()
                                             << " entries, expected "
                                             << current_actions.size());
  AnticipationEvaluator evaluator(labels, options);
  for (size_t f = 0; f < current_actions.size(); ++f) {
    evaluator.Add(static_cast<int>(f),
                  current_actions[f],
                  next_actions[f],
                  announced.empty() ? true : static_cast<bool>(announced[f]));
  }
  return evaluator.Finish();
}

}  // namespace artis::online
