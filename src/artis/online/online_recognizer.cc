#include "artis/online/online_recognizer.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "artis/deep/cnn_frame_features.h"
#include "artis/features/feature_cache.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/online/action_tracker.h"
#include "artis/util/check.h"
#include "artis/util/finite.h"
#include "dot_kernels.h"

namespace artis::online {
namespace {

// Running mean / variance (Chan et al.'s merge of Welford accumulators).
struct RunningStats {
  double count = 0.0;
  double mean = 0.0;
  double m2 = 0.0;

  void AddBatch(double n, double batch_mean, double batch_m2) {
    if (n <= 0.0) return;
    const double total = count + n;
    const double delta = batch_mean - mean;
    mean += delta * n / total;
    m2 += batch_m2 + delta * delta * count * n / total;
    count = total;
  }
  template <typename Vec>
  void AddValues(const Vec& v) {
    const double n = static_cast<double>(v.size());
    if (n <= 0.0) return;
    const double bm = v.template cast<double>().mean();
    const double bm2 = (v.template cast<double>().array() - bm).square().sum();
    AddBatch(n, bm, bm2);
  }
  double Variance() const { return count > 1.0 ? m2 / (count - 1.0) : 0.0; }
};

}  // namespace

similarity::DifferenceMatrixOptions
OnlineRecognizerOptions::DefaultDifference() {
  similarity::DifferenceMatrixOptions o;
  o.num_threads = 1;
  return o;
}

similarity::ContrastEnhancementOptions
OnlineRecognizerOptions::DefaultEnhancement() {
  similarity::ContrastEnhancementOptions o;
  o.mode = similarity::ContrastMode::kSquareCausal;
  o.num_threads = 1;
  return o;
}

matching::SeqslamSearchOptions OnlineRecognizerOptions::DefaultSearch() {
  matching::SeqslamSearchOptions o;
  o.placement = matching::TrajectoryPlacement::kTrailing;
  o.num_threads = 1;
  return o;
}

matching::SeqslamBaselineOptions OnlineRecognizerOptions::DefaultSeqslam() {
  matching::SeqslamBaselineOptions o;
  o.search.placement = matching::TrajectoryPlacement::kTrailing;
  o.search.num_threads = 1;
  o.difference.num_threads = 1;
  o.enhancement.num_threads = 1;
  return o;
}

features::ExtractorOptions OnlineRecognizerOptions::DefaultTrackFeatures() {
  features::ExtractorOptions o;
  o.method = matching::kTrackFeatureMethod;
  return o;
}

bool OnlineRecognizerOptions::Check(std::string* why) const {
  if (method == OnlineMethod::kTrack) {
    if (!tracker.Check(why)) return false;
  } else if (method == OnlineMethod::kFhdof) {
    if (!difference.Check(why) || !enhancement.Check(why) ||
        !search.Check(why) || !extractor.Check(why)) {
      return false;
    }
    ARTIS_CHECK_OPTION(
        enhancement.mode != similarity::ContrastMode::kSquare,
        similarity::ContrastModeToString(enhancement.mode),
        "(enhancement.mode) is not causal: use square_causal or reference_1d");
    ARTIS_CHECK_OPTION(
        search.placement == matching::TrajectoryPlacement::kTrailing,
        matching::TrajectoryPlacementToString(search.placement),
        "(search.placement) is not causal: use trailing");
  } else if (method == OnlineMethod::kSeqslam) {
    if (!seqslam.Check(why)) return false;
    ARTIS_CHECK_OPTION(
        seqslam.enhancement.mode != similarity::ContrastMode::kSquare,
        similarity::ContrastModeToString(seqslam.enhancement.mode),
        "(seqslam.enhancement.mode) is not causal");
    ARTIS_CHECK_OPTION(
        seqslam.search.placement == matching::TrajectoryPlacement::kTrailing,
        matching::TrajectoryPlacementToString(seqslam.search.placement),
        "(seqslam.search.placement) is not causal: use trailing");
  } else {
    if (!pooling.Check(why) || !similarity.Check(why) ||
        !consistency.Check(why)) {
      return false;
    }
    ARTIS_CHECK_OPTION_EQ(pooling.stride, 1);
  }
  ARTIS_CHECK_OPTION(
      reference_precision == ReferencePrecision::kFloat32 ||
          method != OnlineMethod::kTpdf,
      ReferencePrecisionToString(reference_precision),
      "(reference_precision) is for the difference matchers only");
  ARTIS_CHECK_OPTION_GE(hysteresis_frames, 1);
  ARTIS_CHECK_OPTION_GE(min_confidence, 0.0);
  ARTIS_CHECK_OPTION_LE(min_confidence, 1.0);
  ARTIS_CHECK_OPTION_GE(visit_fraction, 0.0);
  ARTIS_CHECK_OPTION_LE(visit_fraction, 1.0);
  ARTIS_CHECK_OPTION_GE(speed_window, 2);
  ARTIS_CHECK_OPTION_GT(min_speed, 0.0);
  ARTIS_CHECK_OPTION_GE(max_speed, min_speed);
  ARTIS_CHECK_OPTION_GE(fps, 0.0);
  ARTIS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

OnlineRecognizerOptions OnlineOptionsFromMatcher(
    const matching::MatcherOptions& matcher) {
  auto causal = [](similarity::ContrastEnhancementOptions e) {
    if (e.mode == similarity::ContrastMode::kSquare) {
      e.mode = similarity::ContrastMode::kSquareCausal;
    }
    return e;
  };
  OnlineRecognizerOptions o;
  switch (matcher.method) {
    case matching::MatchMethod::kFhdof:
      o.method = OnlineMethod::kFhdof;
      break;
    case matching::MatchMethod::kSeqslam:
      o.method = OnlineMethod::kSeqslam;
      break;
    case matching::MatchMethod::kTpdf:
      o.method = OnlineMethod::kTpdf;
      break;
    case matching::MatchMethod::kTrack:
      o.method = OnlineMethod::kTrack;
      break;
  }
  o.tracker = matcher.track;
  o.difference = matcher.fhdof.difference;
  o.enhancement = causal(matcher.fhdof.enhancement);
  o.search = matcher.fhdof.search;
  o.search.placement = matching::TrajectoryPlacement::kTrailing;
  o.seqslam = matcher.seqslam;
  o.seqslam.enhancement = causal(matcher.seqslam.enhancement);
  o.seqslam.search.placement = matching::TrajectoryPlacement::kTrailing;
  o.pooling = matcher.tpdf.pooling;
  o.pooling.stride = 1;
  o.similarity = matcher.tpdf.similarity;
  o.consistency = matcher.tpdf.consistency;
  return o;
}

// ---------------------------------------------------------------------------

struct OnlineRecognizer::Impl {
  OnlineRecognizerOptions options;
  // The rows matched against: reference frame descriptors (fhdof, seqslam)
  // or L2-normalised pooled reference windows (tpdf).
  Descriptors rows;
  int ref_frames = 0;
  int d = 0;  // frame descriptor length
  // Row r stands for reference frame r + row_offset (tpdf: W - 1).
  int row_offset = 0;
  std::vector<std::string> actions;
  io::RunLabels labels;
  std::vector<int> segment_of_frame;  // per reference frame, -1 unlabelled
  int labelled_total = 0;

  // ---- difference-based matchers ----
  similarity::DifferenceMatrixOptions diff_options;
  similarity::ContrastEnhancementOptions enh_options;
  matching::SeqslamSearchOptions search_options;
  Eigen::VectorXf row_norms;  // ||R_i||^2 / z (SSD)
  int h = 0;                  // contrast half width
  int diff_cols = 1;          // raw columns kept (2h + 1 or 1)
  MatrixXf diff_ring;         // m x diff_cols
  MatrixXf enh_ring;          // m x (ds + 1)
  MatrixXf window;            // m x (ds + 1), ordered, minus the minimum
  Eigen::VectorXf column;     // m
  std::vector<double> col_sum, col_sq, pre1, pre2;  // m, m, m+1, m+1
  double centre = 0.0;
  RunningStats diff_stats;
  float enh_min = std::numeric_limits<float>::infinity();

  // ---- tpdf ----
  Descriptors frame_ring;  // W x d, slot t % W
  Descriptors clip;        // W x d, ordered
  Eigen::VectorXd warm_fwd, warm_rev;
  std::unique_ptr<matching::CausalTemporalConsistency> consistency;
  Eigen::VectorXf sim;  // m'
  RunningStats sim_stats;
  std::vector<RunningStats> row_stats;

  // ---- frame features ----
  std::unique_ptr<features::FrameFeatureExtractor> extractor;
  std::unique_ptr<deep::CnnFeatureExtractor> cnn;
  Eigen::RowVectorXf frame_descriptor;

  // ---- action state ----
  int frames = 0;
  // From the matched reference frame to actions (action_tracker.h).
  std::unique_ptr<ActionTracker> tracker;
  // Time of the frame being pushed (seconds; frames / fps without a stamp,
  // the frame index when fps = 0) and the last given stamp.
  double time = 0.0;
  double last_stamp = -std::numeric_limits<double>::infinity();
  // Sets `time` for the next frame from `stamp` (NaN: none); returns the
  // stamp to report.
  double BeginFrame(double stamp);

  // ---- kTrack ----
  std::unique_ptr<tracking::StepTracker> step_tracker;
  Match MatchTrack(const Eigen::Ref<const Eigen::RowVectorXf>& x, Estimate* e);

  // Half-float copy of `rows` (reference_precision = kFloat16).
  std::vector<uint16_t> rows_half;

  int m() const { return static_cast<int>(rows.rows()); }
  // y = rows * x (m values), or with `sad` y_i = |rows_i - x|_1, on
  // options.num_threads threads.
  void RowProducts(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                   float* y,
                   bool sad = false);

  void Init(const Descriptors& reference,
            const io::RunLabels& ref_labels,
            const std::vector<std::string>& action_list);
  void ResetState();
  Match MatchDifference(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                        float* confidence);
  Match MatchTpdf(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                  float* confidence);
  void Update(const Match& match, float confidence, Estimate* e) {
    tracker->Update(match, confidence, time, e);
  }
  void ExtractFrame(const cv::Mat& frame);
  /// One frame's matching and action tracking, for the method (both Push()
  /// overloads).
  void Step(const Eigen::Ref<const Eigen::RowVectorXf>& x, Estimate* e) {
    if (options.method == OnlineMethod::kTrack) {
      MatchTrack(x, e);
    } else {
      float confidence = 0.0f;
      const Match match = options.method == OnlineMethod::kTpdf
                              ? MatchTpdf(x, &confidence)
                              : MatchDifference(x, &confidence);
      Update(match, confidence, e);
    }
    ++frames;
  }
};

void OnlineRecognizer::Impl::Init(const Descriptors& reference,
                                  const io::RunLabels& ref_labels,
                                  const std::vector<std::string>& action_list) {
  ThrowIfInvalid(options, "OnlineRecognizerOptions");
  ARTIS_THROW_CHECK(reference.rows() > 0 && reference.cols() > 0,
                    "OnlineRecognizer: the reference is empty ("
                        << reference.rows() << " x " << reference.cols()
                        << ")");
  ARTIS_THROW_CHECK(AllFinite(reference),
                    "OnlineRecognizer: the reference holds NaN or infinity");
  ref_frames = static_cast<int>(reference.rows());
  d = static_cast<int>(reference.cols());

  // Actions and labels.
  labels =
      ResolveReferenceActions(ref_labels, action_list, ref_frames, &actions);
  segment_of_frame.assign(ref_frames, -1);
  labelled_total = 0;
  for (size_t k = 0; k < labels.segments.size(); ++k) {
    const auto& seg = labels.segments[k];
    for (int f = seg.start; f <= seg.end; ++f) {
      ARTIS_THROW_CHECK(
          segment_of_frame[f] < 0,
          "OnlineRecognizer: reference segments overlap at frame " << f);
      segment_of_frame[f] = static_cast<int>(k);
    }
    labelled_total += seg.length();
  }

  if (options.method == OnlineMethod::kTrack) {
    step_tracker = std::make_unique<tracking::StepTracker>(
        reference, labels, static_cast<int>(actions.size()), options.tracker);
  } else if (options.method == OnlineMethod::kTpdf) {
    deep::RankPoolingOptions pool = options.pooling;
    pool.include_last_window = true;
    const int W = pool.window;
    ARTIS_THROW_CHECK(ref_frames >= W,
                      "OnlineRecognizer: the reference has "
                          << ref_frames << " frames, fewer than W = " << W);
    rows = deep::RankPoolSequence(reference, pool);
    for (Eigen::Index r = 0; r < rows.rows(); ++r) {
      const float n = rows.row(r).norm();
      if (n > 0.0f) rows.row(r) /= n;
    }
    row_offset = W - 1;
    frame_ring.resize(W, d);
    clip.resize(W, d);
    sim.resize(m());
  } else {
    rows = reference;
    row_offset = 0;
    if (options.reference_precision == ReferencePrecision::kFloat16) {
      // Store half floats; the float copy holds the same rounded values, so
      // that the norms (and SAD) agree with the products.
      rows_half.resize(static_cast<size_t>(rows.size()));
      internal::FloatToHalf(rows.data(), rows.size(), rows_half.data());
      internal::HalfToFloat(rows_half.data(), rows.size(), rows.data());
    }
    const bool fhdof = options.method == OnlineMethod::kFhdof;
    diff_options = fhdof ? options.difference : options.seqslam.difference;
    enh_options = fhdof ? options.enhancement : options.seqslam.enhancement;
    search_options = fhdof ? options.search : options.seqslam.search;
    search_options.num_threads = 1;
    h = enh_options.window / 2;
    diff_cols = enh_options.mode == similarity::ContrastMode::kReference1d
                    ? 1
                    : 2 * h + 1;
    const int M = m();
    double z = 1.0;
    if (diff_options.normalisation ==
        similarity::DifferenceNormalisation::kDimension) {
      z = d;
    } else if (diff_options.normalisation ==
               similarity::DifferenceNormalisation::kReferenceCount) {
      z = M;
    }
    row_norms.resize(M);
    for (int i = 0; i < M; ++i) {
      row_norms[i] =
          static_cast<float>(rows.row(i).cast<double>().squaredNorm() / z);
    }
    diff_ring.setZero(M, diff_cols);
    enh_ring.setZero(M, search_options.ds + 1);
    window.setZero(M, search_options.ds + 1);
    column.resize(M);
    col_sum.assign(M, 0.0);
    col_sq.assign(M, 0.0);
    pre1.assign(M + 1, 0.0);
    pre2.assign(M + 1, 0.0);
  }
  tracker =
      std::make_unique<ActionTracker>(labels, actions, ref_frames, options);
  ResetState();
}

void OnlineRecognizer::Impl::ResetState() {
  frames = 0;
  tracker->Reset();
  last_stamp = -std::numeric_limits<double>::infinity();
  diff_stats = RunningStats();
  enh_min = std::numeric_limits<float>::infinity();
  centre = 0.0;
  sim_stats = RunningStats();
  row_stats.assign(
      options.method == OnlineMethod::kTpdf &&
              options.similarity.scope == similarity::ThresholdScope::kPerRow
          ? m()
          : 0,
      RunningStats());
  warm_fwd.resize(0);
  warm_rev.resize(0);
  if (options.method == OnlineMethod::kTpdf) {
    consistency = std::make_unique<matching::CausalTemporalConsistency>(
        options.consistency, m());
  }
  if (extractor) extractor->Reset();
  if (step_tracker) step_tracker->Reset();
}

Match OnlineRecognizer::Impl::MatchTrack(
    const Eigen::Ref<const Eigen::RowVectorXf>& x, Estimate* e) {
  const tracking::StepEstimate s = step_tracker->Step(x);
  Match match;
  match.obs_frame = s.frame;
  match.ref_frame = s.ref_frame;
  match.score = s.score;
  e->frame = s.frame;
  e->ref_frame = s.ref_frame;
  e->score = s.ref_frame == kNoMatch ? std::numeric_limits<float>::quiet_NaN()
                                     : s.score;
  e->confidence = static_cast<float>(s.confidence);
  e->announced =
      s.ref_frame != kNoMatch && s.confidence >= options.min_confidence;
  e->action_id = s.action_id;
  e->action = s.action_id >= 0 ? actions[s.action_id] : std::string();
  e->segment = s.segment;
  e->next_action_id = s.next_action_id;
  e->next_action =
      s.next_action_id >= 0 ? actions[s.next_action_id] : std::string();
  e->progress = s.progress;
  e->speed = s.tempo;
  e->frames_to_next = s.frames_to_next;
  e->seconds_to_next = s.seconds_to_next;
  e->action_probabilities = s.action_probabilities;
  return match;
}

void OnlineRecognizer::Impl::RowProducts(
    const Eigen::Ref<const Eigen::RowVectorXf>& x, float* y, bool sad) {
  const int M = m();
  const int D = static_cast<int>(rows.cols());
  const Eigen::RowVectorXf xc = x;  // contiguous
  const bool half = !rows_half.empty();
  auto run = [&](int r0, int r1) {
    if (sad && half) {
      internal::SadRowsF16(rows_half.data(), D, xc.data(), r0, r1, y);
    } else if (sad) {
      internal::SadRowsF32(rows.data(), D, xc.data(), r0, r1, y);
    } else if (half) {
      internal::DotRowsF16(rows_half.data(), D, xc.data(), r0, r1, y);
    } else {
      internal::DotRowsF32(rows.data(), D, xc.data(), r0, r1, y);
    }
  };
  const int threads =
      options.num_threads > 0 ? options.num_threads : omp_get_max_threads();
  if (threads <= 1 || M < 256) {
    run(0, M);
    return;
  }
  const int block = (M + threads - 1) / threads;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int b = 0; b < threads; ++b) {
    const int r0 = b * block;
    const int r1 = std::min(M, r0 + block);
    if (r0 < r1) run(r0, r1);
  }
}

Match OnlineRecognizer::Impl::MatchDifference(
    const Eigen::Ref<const Eigen::RowVectorXf>& x, float* confidence) {
  const int M = m();
  const int t = frames;
  // 1. The difference column against every reference frame.
  const double z =
      diff_options.normalisation ==
              similarity::DifferenceNormalisation::kDimension
          ? d
          : (diff_options.normalisation ==
                     similarity::DifferenceNormalisation::kReferenceCount
                 ? M
                 : 1.0);
  if (diff_options.metric == similarity::DifferenceMetric::kSsd) {
    const float on = static_cast<float>(x.cast<double>().squaredNorm() / z);
    const float alpha = static_cast<float>(-2.0 / z);
    RowProducts(x, column.data());
    column = (alpha * column.array() + row_norms.array() + on).max(0.0f);
  } else {
    RowProducts(x, column.data(), /*sad=*/true);
    column *= static_cast<float>(1.0 / z);
  }
  diff_stats.AddValues(column);
  if (t == 0) centre = column.cast<double>().mean();
  diff_ring.col(t % diff_cols) = column;

  // 2. Causal contrast enhancement of column t.
  const double min_var = enh_options.min_relative_std *
                         enh_options.min_relative_std * diff_stats.Variance();
  const int ncols = std::min(t + 1, diff_cols);
  std::fill(col_sum.begin(), col_sum.end(), 0.0);
  std::fill(col_sq.begin(), col_sq.end(), 0.0);
  for (int k = 0; k < ncols; ++k) {
    const float* c = diff_ring.col((t - k) % diff_cols).data();
    for (int i = 0; i < M; ++i) {
      const double v = c[i] - centre;
      col_sum[i] += v;
      col_sq[i] += v * v;
    }
  }
  for (int i = 0; i < M; ++i) {
    pre1[i + 1] = pre1[i] + col_sum[i];
    pre2[i + 1] = pre2[i] + col_sq[i];
  }
  const int slot = t % (search_options.ds + 1);
  float* enh = enh_ring.col(slot).data();
  for (int i = 0; i < M; ++i) {
    const int lo = std::max(0, i - h);
    const int hi = std::min(M - 1, i + h);
    const double cnt = static_cast<double>(hi - lo + 1) * ncols;
    double value = 0.0;
    if (cnt >= 2.0) {
      const double s1 = pre1[hi + 1] - pre1[lo];
      const double s2 = pre2[hi + 1] - pre2[lo];
      const double mean = s1 / cnt;
      const double var = (s2 - s1 * mean) / (cnt - 1.0);
      if (var > min_var) value = ((column[i] - centre) - mean) / std::sqrt(var);
    }
    enh[i] = static_cast<float>(value);
  }
  if (enh_options.subtract_min) {
    enh_min = std::min(enh_min, enh_ring.col(slot).minCoeff());
  } else {
    enh_min = 0.0f;
  }

  // 3. Trailing sequence search over the last ds + 1 columns.
  const int cols = search_options.ds + 1;
  if (t + 1 < cols) {
    *confidence = 0.0f;
    Match none;
    none.obs_frame = t;
    return none;
  }
  for (int k = 0; k < cols; ++k) {
    const int src = (t - (cols - 1) + k) % cols;
    window.col(k) = enh_ring.col(src).array() - enh_min;
  }
  Match match = matching::SeqslamSearchFrame(window, search_options, cols - 1);
  match.obs_frame = t;
  *confidence = std::isfinite(match.ratio)
                    ? std::clamp(1.0f - match.ratio, 0.0f, 1.0f)
                    : 0.0f;
  if (match.ref_frame == kNoMatch) *confidence = 0.0f;
  return match;
}

Match OnlineRecognizer::Impl::MatchTpdf(
    const Eigen::Ref<const Eigen::RowVectorXf>& x, float* confidence) {
  const int W = options.pooling.window;
  const int t = frames;
  frame_ring.row(t % W) = x;
  Match none;
  none.obs_frame = t;
  *confidence = 0.0f;
  if (t + 1 < W) return none;
  for (int k = 0; k < W; ++k) clip.row(k) = frame_ring.row((t - W + 1 + k) % W);
  // Rank pooling of frames t - W + 1 .. t, warm-started.
  Eigen::VectorXf pooled;
  const deep::RankPoolingOptions& pool = options.pooling;
  if (pool.solver == deep::RankPoolingSolver::kApproximate ||
      !pool.warm_start) {
    pooled = deep::RankPool(clip, pool);
  } else {
    const Eigen::MatrixXd vf = deep::RankPoolingPreprocess(clip, pool);
    warm_fwd = deep::SolveRankSvr(vf, pool, warm_fwd);
    if (pool.reverse) {
      const Descriptors reversed = clip.colwise().reverse();
      const Eigen::MatrixXd vr = deep::RankPoolingPreprocess(reversed, pool);
      warm_rev = deep::SolveRankSvr(vr, pool, warm_rev);
      pooled.resize(warm_fwd.size() + warm_rev.size());
      pooled << warm_fwd.cast<float>(), warm_rev.cast<float>();
    } else {
      pooled = warm_fwd.cast<float>();
    }
  }
  ARTIS_THROW_CHECK(pooled.size() == rows.cols(),
                    "OnlineRecognizer: pooled feature has "
                        << pooled.size() << " values, the reference "
                        << rows.cols());
  const float n = pooled.norm();
  if (n > 0.0f && options.similarity.normalize) pooled /= n;
  RowProducts(pooled.transpose(), sim.data());
  // Causal threshold.
  const auto& so = options.similarity;
  auto threshold = [&](const RunningStats& s) {
    const double var =
        so.population_std ? (s.count > 0 ? s.m2 / s.count : 0.0) : s.Variance();
    return static_cast<float>(s.mean + so.k * std::sqrt(var));
  };
  Eigen::VectorXf thresholds;
  if (so.scope == similarity::ThresholdScope::kGlobal) {
    sim_stats.AddValues(sim);
    thresholds.setConstant(m(), threshold(sim_stats));
  } else if (so.scope == similarity::ThresholdScope::kPerColumn) {
    RunningStats s;
    s.AddValues(sim);
    thresholds.setConstant(m(), threshold(s));
  } else {
    thresholds.resize(m());
    for (int i = 0; i < m(); ++i) {
      row_stats[i].AddBatch(1.0, sim[i], 0.0);
      thresholds[i] = threshold(row_stats[i]);
    }
  }
  Eigen::VectorXf thresholded = sim;
  for (int i = 0; i < m(); ++i)
    if (!(sim[i] >= thresholds[i])) thresholded[i] = so.below_threshold_value;
  Match match = consistency->AddColumn(thresholded);
  match.obs_frame = t;
  if (match.ref_frame != kNoMatch) {
    const float T = thresholds[match.ref_frame];
    *confidence =
        T < 1.0f
            ? std::clamp((sim[match.ref_frame] - T) / (1.0f - T), 0.0f, 1.0f)
            : 1.0f;
    match.ref_frame += row_offset;
  }
  return match;
}

void OnlineRecognizer::Impl::ExtractFrame(const cv::Mat& frame) {
  ARTIS_THROW_CHECK(!frame.empty(), "OnlineRecognizer::Push: empty frame");
  switch (options.method) {
    case OnlineMethod::kFhdof:
      if (!extractor)
        extractor = features::FrameFeatureExtractor::Create(options.extractor);
      ARTIS_THROW_CHECK(extractor->dim() == d,
                        "OnlineRecognizer: the extractor gives "
                            << extractor->dim()
                            << " values per frame, the reference has " << d);
      frame_descriptor.resize(d);
      extractor->Push(frame, frame_descriptor.data());
      break;
    case OnlineMethod::kSeqslam:
      features::ComputeSeqslamDescriptor(
          frame, options.seqslam.descriptor, &frame_descriptor);
      break;
    case OnlineMethod::kTpdf:
      if (!cnn) cnn = std::make_unique<deep::CnnFeatureExtractor>(options.cnn);
      ARTIS_THROW_CHECK(cnn->dim() == d,
                        "OnlineRecognizer: the CNN gives "
                            << cnn->dim()
                            << " values per frame, the reference has " << d);
      frame_descriptor.resize(d);
      cnn->Extract(frame, frame_descriptor.data());
      break;
    case OnlineMethod::kTrack:
      if (!extractor) {
        deep::RegisterCnnFrameFeatures();
        extractor =
            features::FrameFeatureExtractor::Create(options.track_features);
      }
      ARTIS_THROW_CHECK(extractor->dim() == d,
                        "OnlineRecognizer: the extractor gives "
                            << extractor->dim()
                            << " values per frame, the reference has " << d);
      frame_descriptor.resize(d);
      extractor->Push(frame, frame_descriptor.data());
      break;
  }
}

// ---------------------------------------------------------------------------

OnlineRecognizer::OnlineRecognizer(const Descriptors& reference,
                                   const io::RunLabels& labels,
                                   const std::vector<std::string>& actions,
                                   const OnlineRecognizerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->Init(reference, labels, actions);
}

OnlineRecognizer::~OnlineRecognizer() = default;

std::unique_ptr<OnlineRecognizer> OnlineRecognizer::FromReference(
    const std::string& reference,
    const io::RunLabels& labels,
    const std::vector<std::string>& actions,
    const OnlineRecognizerOptions& options) {
  ThrowIfInvalid(options, "OnlineRecognizerOptions");
  // The reference's features as the batch tools compute them (feature files
  // are read as they are, after checking their method).
  features::ExtractorOptions extractor;
  switch (options.method) {
    case OnlineMethod::kFhdof:
      extractor = options.extractor;
      break;
    case OnlineMethod::kSeqslam:
      extractor.method = "seqslam";
      extractor.method_options_json =
          features::SeqslamOptionsToJson(options.seqslam.descriptor);
      break;
    case OnlineMethod::kTpdf:
      deep::RegisterCnnFrameFeatures();
      extractor.method = "cnn";
      extractor.method_options_json = deep::CnnOptionsToJson(options.cnn);
      break;
    case OnlineMethod::kTrack:
      deep::RegisterCnnFrameFeatures();
      extractor = options.track_features;
      break;
  }
  features::FeatureCacheOptions cache;
  cache.progress = false;
  const Descriptors features =
      features::LoadOrExtractFeatures(reference, extractor, cache);
  return std::make_unique<OnlineRecognizer>(features, labels, actions, options);
}

double OnlineRecognizer::Impl::BeginFrame(double stamp) {
  if (std::isfinite(stamp)) {
    ARTIS_THROW_CHECK(stamp >= last_stamp,
                      "OnlineRecognizer::Push: stamp "
                          << stamp << " s is before the previous stamp "
                          << last_stamp << " s");
    last_stamp = stamp;
    time = stamp;
    return stamp;
  }
  if (options.fps > 0.0) {
    time = frames / options.fps;
    return time;
  }
  time = frames;
  return std::numeric_limits<double>::quiet_NaN();
}

Estimate OnlineRecognizer::Push(const cv::Mat& frame) {
  return Push(frame, std::numeric_limits<double>::quiet_NaN());
}

Estimate OnlineRecognizer::Push(
    const Eigen::Ref<const Eigen::RowVectorXf>& descriptor) {
  return Push(descriptor, std::numeric_limits<double>::quiet_NaN());
}

Estimate OnlineRecognizer::Push(const cv::Mat& frame, double stamp) {
  const auto start = std::chrono::steady_clock::now();
  Estimate e;
  {
    std::lock_guard<std::mutex> lock(push_mutex_);
    e.stamp = impl_->BeginFrame(stamp);
    impl_->ExtractFrame(frame);
    const Eigen::RowVectorXf descriptor = impl_->frame_descriptor;
    impl_->Step(descriptor, &e);
  }
  e.latency_ms = std::chrono::duration<double, std::milli>(
                     std::chrono::steady_clock::now() - start)
                     .count();
  {
    std::lock_guard<std::mutex> lock(latest_mutex_);
    latest_ = e;
  }
  return e;
}

Estimate OnlineRecognizer::Push(
    const Eigen::Ref<const Eigen::RowVectorXf>& descriptor, double stamp) {
  const auto start = std::chrono::steady_clock::now();
  Estimate e;
  {
    std::lock_guard<std::mutex> lock(push_mutex_);
    e.stamp = impl_->BeginFrame(stamp);
    ARTIS_THROW_CHECK(descriptor.size() == impl_->d,
                      "OnlineRecognizer::Push: descriptor has "
                          << descriptor.size() << " values, the reference has "
                          << impl_->d);
    ARTIS_THROW_CHECK(AllFinite(descriptor),
                      "OnlineRecognizer::Push: descriptor holds NaN or "
                      "infinity");
    impl_->Step(descriptor, &e);
  }
  e.latency_ms = std::chrono::duration<double, std::milli>(
                     std::chrono::steady_clock::now() - start)
                     .count();
  {
    std::lock_guard<std::mutex> lock(latest_mutex_);
    latest_ = e;
  }
  return e;
}

Estimate OnlineRecognizer::Latest() const {
  std::lock_guard<std::mutex> lock(latest_mutex_);
  return latest_;
}

void OnlineRecognizer::Reset() {
  std::lock_guard<std::mutex> lock(push_mutex_);
  impl_->ResetState();
  std::lock_guard<std::mutex> lock2(latest_mutex_);
  latest_ = Estimate();
}

int OnlineRecognizer::frames() const {
  std::lock_guard<std::mutex> lock(push_mutex_);
  return impl_->frames;
}
int OnlineRecognizer::reference_frames() const { return impl_->ref_frames; }
int OnlineRecognizer::dim() const { return impl_->d; }
const std::vector<std::string>& OnlineRecognizer::actions() const {
  return impl_->actions;
}
const io::RunLabels& OnlineRecognizer::reference_labels() const {
  return impl_->labels;
}
const OnlineRecognizerOptions& OnlineRecognizer::options() const {
  return impl_->options;
}

BufferSizes OnlineRecognizer::buffer_sizes() const {
  std::lock_guard<std::mutex> lock(push_mutex_);
  const Impl& p = *impl_;
  BufferSizes b;
  b.difference_columns = static_cast<size_t>(p.diff_ring.cols());
  b.enhanced_columns = static_cast<size_t>(p.enh_ring.cols());
  b.frame_features = static_cast<size_t>(p.frame_ring.rows());
  b.speed_history = p.tracker->speed_history_size();
  b.total_floats = static_cast<size_t>(
      p.diff_ring.size() + p.enh_ring.size() + p.window.size() +
      p.column.size() + p.frame_ring.size() + p.clip.size() + p.sim.size() +
      p.warm_fwd.size() + p.warm_rev.size() + p.frame_descriptor.size());
  b.total_floats += p.col_sum.size() + p.col_sq.size() + p.pre1.size() +
                    p.pre2.size() + p.row_stats.size() * 3 +
                    p.tracker->state_size();
  return b;
}

}  // namespace artis::online
