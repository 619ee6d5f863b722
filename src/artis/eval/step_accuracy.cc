#include "artis/eval/step_accuracy.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "artis/util/check.h"
#include "label_index.h"

namespace artis::eval {
namespace {

double Ratio(int num, int den) {
  return den > 0 ? static_cast<double>(num) / den : 0.0;
}

double F1(double p, double r) { return p + r > 0 ? 2 * p * r / (p + r) : 0.0; }

}  // namespace

void ClassStepScore::UpdateRatios() {
  accuracy = support > 0 ? static_cast<double>(correct) / support
                         : std::numeric_limits<double>::quiet_NaN();
  precision = Ratio(correct, predicted);
  recall = Ratio(correct, support);
  f1 = F1(precision, recall);
}

StepAccuracyResult EvaluateStepAccuracy(const Matches& matches,
                                        const io::RunLabels& ref_labels,
                                        const io::RunLabels& obs_labels) {
  const internal::PairLabels labels =
      internal::IndexPairLabels(ref_labels, obs_labels);
  StepAccuracyResult r;
  r.classes.resize(labels.NumClasses());
  for (int c = 0; c < labels.NumClasses(); ++c) {
    r.classes[c].cls = c;
    r.classes[c].action = labels.class_names[c];
  }
  for (const auto& s : labels.ref) r.classes[s.cls].in_reference = true;
  for (const auto& s : labels.obs) r.classes[s.cls].in_observation = true;

  // The first match with a reference frame per observation frame.
  const int n = static_cast<int>(labels.obs_frame_segment.size());
  std::vector<int> matched(n, kNoMatch);
  for (const Match& m : matches) {
    ARTIS_THROW_CHECK(
        m.obs_frame >= 0,
        "EvaluateStepAccuracy: obs_frame " << m.obs_frame << " < 0");
    ARTIS_THROW_CHECK(
        m.ref_frame >= kNoMatch,
        "EvaluateStepAccuracy: ref_frame " << m.ref_frame << " < -1");
    if (m.ref_frame == kNoMatch || m.obs_frame >= n) continue;
    if (matched[m.obs_frame] == kNoMatch) matched[m.obs_frame] = m.ref_frame;
  }
  for (int f = 0; f < n; ++f) {
    const int truth = labels.ObsClass(f);
    if (truth < 0) continue;
    ++r.labelled_frames;
    ++r.classes[truth].support;
    if (matched[f] == kNoMatch) {
      ++r.unmatched_frames;
      continue;
    }
    ++r.matched_frames;
    const int predicted = labels.RefClass(matched[f]);
    if (predicted < 0) continue;
    ++r.classes[predicted].predicted;
    if (predicted == truth) {
      ++r.correct_frames;
      ++r.classes[truth].correct;
    }
  }
  r.accuracy = Ratio(r.correct_frames, r.labelled_frames);
  for (auto& c : r.classes) c.UpdateRatios();
  return r;
}

void AddClassCoverage(const ClassCoverageResult& coverage,
                      double threshold,
                      StepAccuracyResult* result) {
  for (auto& c : result->classes) {
    c.has_coverage = false;
    c.coverage = std::numeric_limits<double>::quiet_NaN();
    c.coverage_hit = false;
  }
  for (const CoverageArea& a : coverage.areas) {
    if (!a.within_class) continue;
    ARTIS_THROW_CHECK(
        a.ref_class >= 0 &&
            a.ref_class < static_cast<int>(result->classes.size()),
        "AddClassCoverage: class " << a.ref_class
                                   << " is not a class of the step result ("
                                   << result->classes.size() << " classes)");
    ClassStepScore& c = result->classes[a.ref_class];
    // Segment-pairs mode: the best of the class's areas.
    c.coverage = c.has_coverage ? std::max(c.coverage, a.coverage) : a.coverage;
    c.has_coverage = true;
    c.coverage_hit = c.coverage_hit || a.IsHit(threshold);
  }
}

std::vector<PooledClassScore> PoolClassScores(
    const std::vector<StepAccuracyResult>& results) {
  std::vector<PooledClassScore> pooled;
  std::map<std::string, size_t> index;
  std::vector<double> coverage_sum;
  for (const auto& r : results) {
    for (const auto& c : r.classes) {
      // An id no segment of either run uses (ids from an action list).
      if (!c.in_reference && !c.in_observation) continue;
      auto it = index.find(c.action);
      if (it == index.end()) {
        it = index.emplace(c.action, pooled.size()).first;
        pooled.emplace_back();
        pooled.back().action = c.action;
        coverage_sum.push_back(0.0);
      }
      PooledClassScore& p = pooled[it->second];
      if (c.in_observation) ++p.pairs;
      p.support += c.support;
      p.predicted += c.predicted;
      p.correct += c.correct;
      if (c.has_coverage) {
        ++p.coverage_areas;
        p.coverage_hits += c.coverage_hit ? 1 : 0;
        coverage_sum[it->second] += c.coverage;
      }
    }
  }
  for (size_t k = 0; k < pooled.size(); ++k) {
    PooledClassScore& p = pooled[k];
    p.accuracy = p.support > 0 ? static_cast<double>(p.correct) / p.support
                               : std::numeric_limits<double>::quiet_NaN();
    p.precision = Ratio(p.correct, p.predicted);
    p.f1 = F1(p.precision, Ratio(p.correct, p.support));
    p.mean_coverage = p.coverage_areas > 0
                          ? coverage_sum[k] / p.coverage_areas
                          : std::numeric_limits<double>::quiet_NaN();
  }
  return pooled;
}

std::string StepAccuracyResult::Report() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "step accuracy " << accuracy
      << " (" << correct_frames << " of " << labelled_frames
      << " labelled observation frames; " << unmatched_frames
      << " unmatched)\n";
  for (const auto& c : classes) {
    out << "  " << (c.action.empty() ? std::to_string(c.cls) : c.action)
        << ": support " << c.support << ", predicted " << c.predicted
        << ", correct " << c.correct << ", accuracy " << c.accuracy << ", F1 "
        << c.f1;
    if (c.has_coverage) {
      out << ", coverage " << c.coverage << (c.coverage_hit ? " (hit)" : "");
    }
    if (!c.in_reference) out << " [not in the reference]";
    if (!c.in_observation) out << " [not in the observation]";
    out << "\n";
  }
  return out.str();
}

}  // namespace artis::eval
