#include "artis/eval/frame_evaluation.h"

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <utility>

#include "artis/eval/label_index.h"
#include "artis/util/check.h"

namespace artis::eval {
namespace {

double Ratio(int num, int den) {
  return den == 0 ? 0.0 : static_cast<double>(num) / den;
}

}  // namespace

bool FrameEvaluationOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(frame_tolerance, 0);
  return true;
}

FrameEvaluationResult EvaluateFrames(const Matches& matches,
                                     const io::RunLabels& ref_labels,
                                     const io::RunLabels& obs_labels,
                                     const std::vector<int>& true_alignment,
                                     const FrameEvaluationOptions& options) {
  ThrowIfInvalid(options, "FrameEvaluationOptions");
  const internal::PairLabels labels =
      internal::IndexPairLabels(ref_labels, obs_labels);
  for (size_t i = 0; i < true_alignment.size(); ++i) {
    ARTIS_THROW_CHECK(true_alignment[i] >= -1,
                      "true_alignment[" << i << "] = " << true_alignment[i]
                                        << " must be >= -1");
  }

  FrameEvaluationResult r;
  r.num_matches = static_cast<int>(matches.size());
  r.has_alignment = !true_alignment.empty();
  r.frame_tolerance = options.frame_tolerance;

  const std::vector<std::pair<int, int>> points =
      internal::MatchedPoints(matches, &r.num_no_match, &r.num_duplicates);

  // Classes that occur in the reference.
  std::vector<bool> in_ref(labels.NumClasses(), false);
  for (const auto& s : labels.ref) in_ref[s.cls] = true;

  std::vector<bool> recalled(labels.obs_frame_segment.size(), false);
  std::vector<int> errors;
  for (const auto& [obs, ref] : points) {
    const int co = labels.ObsClass(obs);
    const int cr = labels.RefClass(ref);
    if (co < 0 || cr < 0) {
      ++r.num_unlabelled;
    } else {
      ++r.num_evaluated;
      if (co == cr) {
        ++r.num_correct;
        recalled[obs] = true;
      }
    }
    if (obs < static_cast<int>(true_alignment.size()) &&
        true_alignment[obs] >= 0) {
      errors.push_back(std::abs(ref - true_alignment[obs]));
    }
  }
  for (size_t f = 0; f < labels.obs_frame_segment.size(); ++f) {
    const int co = labels.ObsClass(static_cast<int>(f));
    if (co < 0) continue;
    ++r.num_labelled_obs_frames;
    if (!options.count_unmatchable_frames && !in_ref[co]) continue;
    ++r.num_recall_frames;
    if (recalled[f]) ++r.num_recalled_frames;
  }
  r.precision = Ratio(r.num_correct, r.num_evaluated);
  r.recall = Ratio(r.num_recalled_frames, r.num_recall_frames);
  r.f1 = r.precision + r.recall > 0.0
             ? 2.0 * r.precision * r.recall / (r.precision + r.recall)
             : 0.0;

  r.num_aligned = static_cast<int>(errors.size());
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    double sum = 0.0;
    int within = 0;
    for (int e : errors) {
      sum += e;
      if (e <= options.frame_tolerance) ++within;
    }
    const size_t n = errors.size();
    r.mean_abs_frame_error = sum / n;
    r.median_abs_frame_error =
        n % 2 == 1 ? errors[n / 2] : 0.5 * (errors[n / 2 - 1] + errors[n / 2]);
    r.max_abs_frame_error = errors.back();
    r.within_tolerance = Ratio(within, static_cast<int>(n));
  }
  return r;
}

std::string FrameEvaluationResult::Report() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << "Frame-based evaluation\n";
  out << "matches: " << num_matches << " given, " << num_no_match
      << " without match, " << num_duplicates << " duplicates, "
      << num_unlabelled << " with an unlabelled frame, " << num_evaluated
      << " evaluated, " << num_correct << " correct\n";
  out << "observation frames: " << num_labelled_obs_frames << " labelled, "
      << num_recall_frames << " matchable, " << num_recalled_frames
      << " with a correct match\n";
  out << "precision " << precision << " recall " << recall << " F1 " << f1
      << "\n";
  if (has_alignment) {
    out << "alignment error over " << num_aligned << " matches: mean "
        << mean_abs_frame_error << " median " << median_abs_frame_error
        << " max " << max_abs_frame_error << " frames, " << within_tolerance
        << " within " << frame_tolerance << " frames\n";
  }
  return out.str();
}

}  // namespace artis::eval
