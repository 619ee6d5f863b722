// The evaluation of the step tracker's fixed-lag output (artis_eval --online
// --method track --track.fixed_lag L; docs/EVALUATION.md, "Fixed lag") on a
// synthetic KALLAX task (synth::GenerateTaskDataset: 2 runs, the labels are
// the generator's ground truth).
//
// Known answer: the lagged accuracy the evaluation reports (per pair and
// pooled) equals the one counted here frame by frame from the on-line
// recognizer's Estimate::lagged_frame / lagged_action on the same features
// against the generator's labels, and the causal step on the same frames
// likewise; the lagged calibration is that of Estimate::lagged_confidence on
// those frames (its sum and its frames >= 0.9, counted here), not of
// lagged_probability. L = 0 (and a paper method, and the baselines) has no
// lagged output: its tables are those of before (no fixed-lag column at all),
// and the L > 0 summary less its appended columns is the L = 0 summary byte for
// byte (the current step does not depend on the lag).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "artis/features/feature_cache.h"
#include "artis/online/online_recognizer.h"
#include "artis/pipeline/evaluate_dataset.h"
#include "artis/pipeline/evaluation_report.h"
#include "artis/synth/synthetic_task.h"
#include "test_util/test_util.h"

namespace artis::pipeline {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kLag = 5;
// Columns that summary.csv / pairs.csv append with a lag.
constexpr int kSummaryLagColumns = 6;

const synth::SyntheticDataset& Dataset() {
  static const synth::SyntheticDataset ds = [] {
    synth::SyntheticTaskOptions o;
    o.task = "kallax";
    o.width = 160;
    o.height = 90;
    o.min_step_frames = 24;
    o.max_step_frames = 40;
    o.runs = 2;
    const std::string dir = test::TempDir() + "/pipeline_fixed_lag_data";
    fs::remove_all(dir);
    return synth::GenerateTaskDataset(o, dir, false);
  }();
  return ds;
}

EvaluateOptions Options(const std::string& out, int lag) {
  EvaluateOptions o;
  o.dataset = Dataset().dir;
  o.out_dir = out;
  o.methods = {"track", "seqslam"};
  o.online = true;
  o.figures = 0;
  o.progress = false;
  // The model-free thumbnails: fast, and the answer is an equality.
  o.features.stack.methods = {"seqslam"};
  o.matcher.track.fixed_lag = lag;
  o.cache_dir = test::TempDir() + "/pipeline_fixed_lag_cache";
  return o;
}

const MethodSummary& Find(const EvaluationReport& r, const std::string& m) {
  for (const MethodSummary& s : r.summaries)
    if (s.method == m) return s;
  ADD_FAILURE() << "no summary of " << m;
  return r.summaries.front();
}

std::string Header(const std::string& csv) {
  return csv.substr(0, csv.find('\n'));
}

// `csv` with its last `k` columns removed from every line (no quoted
// fields in these tables).
std::string DropLastColumns(const std::string& csv, int k) {
  std::istringstream in(csv);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    for (int c = 0; c < k; ++c) line = line.substr(0, line.rfind(','));
    out << line << "\n";
  }
  return out.str();
}

struct Counts {
  int frames = 0, lagged_correct = 0, causal_correct = 0;
  // The lagged confidence over the counted frames: its sum, the frames at
  // or above 0.9 and the right ones among them; the lagged probability's sum.
  double confidence_sum = 0.0, probability_sum = 0.0;
  int high_frames = 0, high_right = 0;
};

// By hand: the pair's on-line run frame by frame on the features the
// evaluation cached, the lagged step of each estimate against the
// generator's label of its lagged frame.
Counts CountByHand(const EvaluateOptions& options, int ref, int obs) {
  const synth::SyntheticDataset& ds = Dataset();
  features::FeatureCacheOptions cache;
  cache.cache_dir = CacheDirOf(options);
  cache.progress = false;
  const features::ExtractorOptions ext = ExtractorOptionsFor(options, "track");
  const Descriptors r =
      features::LoadOrExtractFeatures(ds.runs[ref].video, ext, cache);
  const Descriptors o =
      features::LoadOrExtractFeatures(ds.runs[obs].video, ext, cache);
  matching::MatcherOptions matcher = options.matcher;
  matcher.method = matching::MatchMethod::kTrack;
  online::OnlineRecognizer recognizer(
      r,
      ds.runs[ref].labels,
      ds.actions,
      online::OnlineOptionsFromMatcher(matcher));
  // The generator's label of every observation frame ("" = idle).
  std::vector<std::string> truth(o.rows());
  for (const io::Segment& seg : ds.runs[obs].labels.segments)
    for (int f = seg.start; f <= seg.end && f < o.rows(); ++f)
      truth[f] = seg.action;
  std::vector<std::string> current;
  Counts c;
  for (Eigen::Index f = 0; f < o.rows(); ++f) {
    const online::Estimate e = recognizer.Push(o.row(f));
    current.push_back(e.action);
    EXPECT_EQ(e.fixed_lag, kLag);
    EXPECT_EQ(e.lagged_frame, f >= kLag ? f - kLag : -1);
    if (e.lagged_frame < 0) continue;
    const std::string& label = truth[e.lagged_frame];
    if (label.empty()) continue;  // Unlabelled (idle) frame.
    ++c.frames;
    c.lagged_correct += e.lagged_action == label ? 1 : 0;
    c.causal_correct += current[e.lagged_frame] == label ? 1 : 0;
    c.confidence_sum += e.lagged_confidence;
    c.probability_sum += e.lagged_probability;
    if (e.lagged_confidence >= 0.9) {
      ++c.high_frames;
      c.high_right += e.lagged_action == label ? 1 : 0;
    }
  }
  return c;
}

TEST(EvaluateFixedLag, LaggedAccuracyEqualsTheEstimatesFrameByFrame) {
  const std::string root = test::TempDir() + "/pipeline_fixed_lag";
  fs::remove_all(root);
  const EvaluateOptions options = Options(root + "/lag", kLag);
  const EvaluationReport report = EvaluateDataset(options);
  ASSERT_EQ(report.pairs_computed, 4);  // 2 methods x 2 ordered pairs

  Counts pooled;
  int track_pairs = 0;
  for (const PairResult& p : report.pairs) {
    const json online =
        p.online_json.empty() ? json() : json::parse(p.online_json);
    if (p.method != "track") {
      // A paper method and the baselines: no lagged output.
      EXPECT_FALSE(online.is_object() && online.contains("fixed_lag"))
          << p.method;
      continue;
    }
    ++track_pairs;
    const int ref = p.reference == "run00" ? 0 : 1;
    const Counts c = CountByHand(options, ref, 1 - ref);
    ASSERT_TRUE(online.is_object());
    EXPECT_EQ(online.at("fixed_lag").get<int>(), kLag);
    EXPECT_EQ(online.at("lagged_labelled_frames").get<int>(), c.frames);
    EXPECT_EQ(online.at("lagged_correct_frames").get<int>(), c.lagged_correct);
    EXPECT_EQ(online.at("lagged_causal_correct_frames").get<int>(),
              c.causal_correct);
    ASSERT_GT(c.frames, 100);
    EXPECT_DOUBLE_EQ(online.at("lagged_accuracy").get<double>(),
                     double(c.lagged_correct) / c.frames);
    // The calibration counts the same frames.
    EXPECT_EQ(online.at("lagged_calibration").at("frames").get<int>(),
              c.frames);
    EXPECT_EQ(online.at("lagged_calibration").at("right").get<int>(),
              c.lagged_correct);
    // ... of lagged_confidence (the default confidence mode, agreement).
    // (bins: [lower, upper, frames, right, confidence sum].)
    const json& cal = online.at("lagged_calibration");
    double sum = 0.0;
    for (const json& b : cal.at("bins")) sum += b.at(4).get<double>();
    EXPECT_NEAR(sum, c.confidence_sum, 1e-9 * c.frames);
    EXPECT_EQ(cal.at("high_confidence").get<double>(), 0.9);
    EXPECT_EQ(cal.at("high_frames").get<int>(), c.high_frames);
    EXPECT_EQ(cal.at("high_right").get<int>(), c.high_right);
    // The agreement factor is below 1 on this run: not the probability's.
    EXPECT_LT(c.confidence_sum, c.probability_sum - 1.0);
    pooled.frames += c.frames;
    pooled.lagged_correct += c.lagged_correct;
    pooled.causal_correct += c.causal_correct;
  }
  EXPECT_EQ(track_pairs, 2);

  const MethodSummary& track = Find(report, "track");
  EXPECT_EQ(track.fixed_lag, kLag);
  EXPECT_DOUBLE_EQ(track.online_lagged_accuracy,
                   double(pooled.lagged_correct) / pooled.frames);
  EXPECT_DOUBLE_EQ(track.online_lagged_causal_accuracy,
                   double(pooled.causal_correct) / pooled.frames);
  EXPECT_EQ(track.online_lagged_calibration.frames, pooled.frames);
  for (const char* m : {"seqslam", "linear", "random"})
    EXPECT_EQ(Find(report, m).fixed_lag, 0) << m;

  // The tables: the appended columns, empty for the rows without a lag.
  const std::string summary = SummaryCsv(report);
  EXPECT_NE(Header(summary).find(",fixed_lag,online_lagged_accuracy,"
                                 "online_lagged_causal_accuracy,"),
            std::string::npos);
  EXPECT_NE(Header(PairsCsv(report)).find(",fixed_lag,online_lagged_accuracy"),
            std::string::npos);
  std::istringstream rows(summary);
  std::string row;
  std::getline(rows, row);
  while (std::getline(rows, row)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream line(row + ",");  // (the last cell may be empty)
    while (std::getline(line, cell, ',')) cells.push_back(cell);
    ASSERT_GT(cells.size(), size_t(kSummaryLagColumns));
    const std::string& lag = cells[cells.size() - kSummaryLagColumns];
    const bool lagged = row.find(",track,") != std::string::npos;
    // fixed_lag, the two accuracies, the calibration (the high-confidence
    // accuracy may be empty: no such frame); every cell empty without a lag.
    EXPECT_EQ(lag, lagged ? std::to_string(kLag) : "") << row;
    for (size_t k = cells.size() - kSummaryLagColumns + 1; k < cells.size();
         ++k) {
      if (lagged && k + 2 == cells.size()) continue;
      EXPECT_EQ(cells[k].empty(), !lagged) << row << " column " << k;
    }
  }
  const std::string md = SummaryMarkdown(report, options);
  EXPECT_NE(md.find("## Fixed-lag output"), std::string::npos);

  // L = 0: no lagged output anywhere, the tables of before; the causal
  // columns are those of the lagged run.
  const EvaluateOptions none = Options(root + "/none", 0);
  const EvaluationReport plain = EvaluateDataset(none);
  for (const MethodSummary& s : plain.summaries)
    EXPECT_EQ(s.fixed_lag, 0) << s.method;
  for (const PairResult& p : plain.pairs) {
    const json online =
        p.online_json.empty() ? json() : json::parse(p.online_json);
    EXPECT_FALSE(online.is_object() && online.contains("fixed_lag"));
  }
  const std::string plain_summary = SummaryCsv(plain);
  EXPECT_EQ(plain_summary.find("lag"), std::string::npos);
  EXPECT_EQ(PairsCsv(plain).find("lag"), std::string::npos);
  EXPECT_EQ(SummaryMarkdown(plain, none).find("Fixed-lag"), std::string::npos);
  EXPECT_EQ(DropLastColumns(summary, kSummaryLagColumns), plain_summary);

  // A rerun reuses every pair and reads the lagged metrics back.
  const EvaluationReport again = EvaluateDataset(options);
  EXPECT_EQ(again.pairs_reused, 4);
  EXPECT_EQ(SummaryCsv(again), summary);
}

}  // namespace
}  // namespace artis::pipeline
