#include "artis/pipeline/pair_task.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "artis/eval/calibration.h"
#include "artis/features/feature_cache.h"
#include "artis/online/anticipation.h"
#include "artis/online/online_recognizer.h"
#include "artis/pipeline/alignment.h"
#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/vis/plots.h"
#include "internal.h"

namespace artis::io {
// JSON of the task folder inside a PairTask (by field name).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TaskRun, name, video, labels_path)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TaskDataset, name, dir, actions, runs)
}  // namespace artis::io

namespace artis::pipeline {
namespace {

namespace fs = std::filesystem;
using internal::Fmt;
using nlohmann::json;

void RenderPairFigure(const std::string& path,
                      const MatrixXf& matrix,
                      bool higher_is_better,
                      const PairResult& r,
                      const io::RunLabels& ref_labels,
                      const io::RunLabels& obs_labels,
                      const eval::ClassCoverageOptions& coverage) {
  vis::MatchPlotOptions plot;
  plot.area_mode = coverage.area_mode;
  plot.matrix_is_similarity = higher_is_better;
  std::ostringstream title;
  title << r.task << " " << r.method << ": ref " << r.reference << ", obs "
        << r.observation << "  P " << Fmt(r.coverage.at_fixed.precision, 2)
        << " R " << Fmt(r.coverage.at_fixed.recall, 2) << " F1 "
        << Fmt(r.coverage.at_fixed.f1, 2);
  plot.title = title.str();
  // The matrix is drawn where it is given in frame coordinates; otherwise
  // (a reused pair, whose matrix is not kept) a white background.
  const bool by_frame =
      matrix.rows() == r.ref_frames && matrix.cols() == r.obs_frames;
  const MatrixXf none;
  vis::WritePng(
      path,
      vis::RenderMatchPlot(
          by_frame ? matrix : none, r.matches, ref_labels, obs_labels, plot));
}

// The lagged steps of an on-line run, by the frame they are about
// (Estimate::lagged_frame).
struct LaggedSteps {
  explicit LaggedSteps(size_t frames)
      : action(frames), confidence(frames, 0.0), has(frames, false) {}

  void Add(const online::Estimate& e) {
    fixed_lag = std::max(fixed_lag, e.fixed_lag);
    if (e.lagged_frame < 0 || e.lagged_frame >= static_cast<int>(has.size()))
      return;
    action[e.lagged_frame] = e.lagged_action;
    confidence[e.lagged_frame] = e.lagged_confidence;
    has[e.lagged_frame] = true;
  }

  // Adds fixed_lag and the lagged_* metrics to the pair's on-line JSON
  // (docs/EVALUATION.md, "Fixed lag"): over the labelled frames that got a
  // lagged step, the lagged step's accuracy, the causal step's
  // (`causal_right`: ActionCorrectness of the current actions) on the same
  // frames, and the calibration of the lagged confidence (lagged_confidence:
  // the smoothed posterior times the factor of the frame's confidence, what a
  // robot acts on; the smoothed posterior alone is over-confident).
  void AddToJson(const std::vector<int>& causal_right,
                 const io::RunLabels& labels,
                 const eval::CalibrationOptions& calibration,
                 json* online) const {
    std::vector<int> right = eval::ActionCorrectness(action, labels);
    int frames = 0, correct = 0, causal = 0;
    for (size_t f = 0; f < right.size(); ++f) {
      if (!has[f]) right[f] = -1;  // No lagged step (the last L frames).
      if (right[f] < 0) continue;
      ++frames;
      correct += right[f];
      causal += causal_right[f] == 1 ? 1 : 0;
    }
    const auto ratio = [frames](int k) -> json {
      return frames > 0 ? json(static_cast<double>(k) / frames) : json();
    };
    (*online)["fixed_lag"] = fixed_lag;
    (*online)["lagged_labelled_frames"] = frames;
    (*online)["lagged_correct_frames"] = correct;
    (*online)["lagged_accuracy"] = ratio(correct);
    (*online)["lagged_causal_correct_frames"] = causal;
    (*online)["lagged_causal_accuracy"] = ratio(causal);
    (*online)["lagged_calibration"] = internal::CalibrationToJson(
        eval::EvaluateCalibration(confidence, right, calibration));
  }

  int fixed_lag = 0;
  std::vector<std::string> action;
  std::vector<double> confidence;
  std::vector<bool> has;
};

}  // namespace

PairResult RunPairTask(const PairTask& task, const EvaluateOptions& options) {
  const int i = task.reference, j = task.observation;
  const io::TaskDataset& ds = task.task;
  ARTIS_THROW_CHECK(i >= 0 && j >= 0 && i < static_cast<int>(ds.runs.size()) &&
                        j < static_cast<int>(ds.runs.size()),
                    "pair task " << i << ", " << j << " of task " << ds.dir
                                 << " names no run");
  PairResult rec;
  rec.task = ds.name;
  rec.method = task.method;
  rec.reference = ds.runs[i].name;
  rec.observation = ds.runs[j].name;
  const io::RunLabels ref_labels = ds.LoadLabels(i);
  const io::RunLabels obs_labels = ds.LoadLabels(j);
  if (fs::exists(task.json_path) &&
      PairResultFromJson(ReadFileToString(task.json_path), task.key, &rec)) {
    rec.reused = true;
    if (task.figure && !fs::exists(task.png_path)) {
      RenderPairFigure(task.png_path,
                       MatrixXf(),
                       false,
                       rec,
                       ref_labels,
                       obs_labels,
                       options.coverage);
    }
    return rec;
  }
  const features::ExtractorOptions ext =
      ExtractorOptionsFor(options, task.method);
  features::FeatureCacheOptions cache;
  cache.cache_dir = CacheDirOf(options);
  cache.video = options.video;
  cache.pipeline = options.pipeline;
  cache.progress = options.progress;
  const Descriptors ref =
      features::LoadOrExtractFeatures(ds.runs[i].video, ext, cache);
  // Labels past the end of the run are an error, as in artis_match.
  ds.LoadLabels(i, static_cast<int>(ref.rows()));
  const Descriptors obs =
      features::LoadOrExtractFeatures(ds.runs[j].video, ext, cache);
  ds.LoadLabels(j, static_cast<int>(obs.rows()));

  matching::MatcherOptions matcher = options.matcher;
  matcher.method = matching::MatchMethodFromString(task.method);
  if (matcher.method == matching::MatchMethod::kTrack)
    matching::ImputeBlocksFromFeatures(ext, &matcher.track);
  const auto t0 = std::chrono::steady_clock::now();
  matching::MatchResult result;
  matching::MatchSequences(ref,
                           obs,
                           matcher,
                           ref_labels,
                           static_cast<int>(ds.actions.size()),
                           &result);
  rec.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  rec.matches = result.matches;
  rec.matched_frames = result.NumMatched();
  rec.ref_frames = static_cast<int>(ref.rows());
  rec.obs_frames = static_cast<int>(obs.rows());
  std::vector<int> truth;
  if (task.task_has_alignment) {
    const std::vector<int> ref_align =
        task.ref_align_path.empty() ? std::vector<int>()
                                    : ReadAlignmentFile(task.ref_align_path);
    const std::vector<int> obs_align =
        task.obs_align_path.empty() ? std::vector<int>()
                                    : ReadAlignmentFile(task.obs_align_path);
    truth = ComposeAlignment(
        ref_align, i == 0, obs_align, j == 0, rec.ref_frames, rec.obs_frames);
  }
  ScorePair(
      result.matches, ref_labels, obs_labels, ds.actions, truth, options, &rec);
  if (options.online) {
    // The same pair frame by frame, causally, as a robot would see it.
    online::OnlineRecognizer recognizer(
        ref, ref_labels, ds.actions, online::OnlineOptionsFromMatcher(matcher));
    online::AnticipationEvaluator anticipation(obs_labels);
    std::vector<double> confidence;
    std::vector<std::string> current;
    // The fixed-lag output (method track with track.fixed_lag > 0), by the
    // frame it is about: frame f's lagged step arrives with frame f + L.
    const size_t n = static_cast<size_t>(obs.rows());
    LaggedSteps lagged(n);
    for (Eigen::Index f = 0; f < obs.rows(); ++f) {
      const online::Estimate e = recognizer.Push(obs.row(f));
      anticipation.Add(e);
      confidence.push_back(e.confidence);
      current.push_back(e.action);
      lagged.Add(e);
    }
    json online = json::parse(anticipation.Finish().ToJson());
    const std::vector<int> right = eval::ActionCorrectness(current, obs_labels);
    online["calibration"] = internal::CalibrationToJson(
        eval::EvaluateCalibration(confidence, right, options.calibration));
    // Only with a lag: a run without one keeps the keys of before.
    if (lagged.fixed_lag > 0)
      lagged.AddToJson(right, obs_labels, options.calibration, &online);
    rec.online_json = online.dump();
  }
  fs::create_directories(fs::path(task.json_path).parent_path());
  if (task.figure) {
    // In frame coordinates (TPDF: pooled windows mapped to frames).
    RenderPairFigure(
        task.png_path,
        matching::MatrixInFrames(result, rec.ref_frames, rec.obs_frames),
        result.higher_is_better,
        rec,
        ref_labels,
        obs_labels,
        options.coverage);
  }
  WriteStringAtomically(task.json_path, PairResultToJson(rec, task.key));
  return rec;
}

// The JSON form is nlohmann's own (de)serialisation of the fields, by name
// (the task folder's runs and actions included).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PairTask,
                                   task,
                                   reference,
                                   observation,
                                   pair_index,
                                   method,
                                   ref_cache_path,
                                   obs_cache_path,
                                   ref_align_path,
                                   obs_align_path,
                                   task_has_alignment,
                                   json_path,
                                   png_path,
                                   figure,
                                   key)

std::string PairTaskToJson(const PairTask& task) { return json(task).dump(); }

PairTask PairTaskFromJson(const std::string& text) {
  try {
    return json::parse(text).get<PairTask>();
  } catch (const json::exception& e) {
    throw std::invalid_argument("pair task JSON: " + std::string(e.what()));
  }
}

}  // namespace artis::pipeline
