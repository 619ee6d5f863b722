// TPDF benchmarks: rank-pooled windows per second (Ceres cold / warm,
// approximate) and the whole TPDF match of a 4000 x 4000 pair.
//   build/bin/tpdf_bench --benchmark_filter=...
#include <benchmark/benchmark.h>

#include <random>

#include "artis/deep/rank_pooling.h"
#include "artis/matching/temporal_consistency.h"
#include "artis/similarity/cosine_similarity.h"

namespace {

using artis::Descriptors;

// Non-negative, slowly drifting features like CNN pool5 outputs.
Descriptors DriftingFeatures(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  Descriptors X(n, d);
  Eigen::RowVectorXf level(d);
  for (int j = 0; j < d; ++j) level[j] = std::abs(g(rng));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j)
      level[j] = std::max(0.0f, level[j] + 0.05f * g(rng));
    X.row(i) = level;
  }
  return X;
}

constexpr int kWindows = 100;

// Args: D, mode (0 Ceres warm, 1 Ceres cold, 2 approximate, 3 Ceres cold
// full-space D-dim solve, 4 Ceres warm 1 thread, 5 Ceres cold 1 thread);
// modes 0-3 use all OpenMP threads.
void BM_RankPoolSequence(benchmark::State& state) {
  const int D = static_cast<int>(state.range(0));
  const int mode = static_cast<int>(state.range(1));
  artis::deep::RankPoolingOptions options;
  options.warm_start = mode == 0 || mode == 4;
  if (mode == 2) options.solver = artis::deep::RankPoolingSolver::kApproximate;
  if (mode == 3) options.solve_in_span = false;
  if (mode >= 4) options.num_threads = 1;
  const int windows = mode == 3 ? 2 : kWindows;
  const Descriptors X = DriftingFeatures(options.window + windows, D, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(artis::deep::RankPoolSequence(X, options));
  }
  state.SetItemsProcessed(state.iterations() * windows);
  static const char* names[] = {"ceres_warm",
                                "ceres_cold",
                                "approximate",
                                "ceres_full_D",
                                "ceres_warm_1thread",
                                "ceres_cold_1thread"};
  state.SetLabel(names[mode]);
}
BENCHMARK(BM_RankPoolSequence)
    ->ArgsProduct({{1280, 2048}, {0, 1, 2, 4, 5}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RankPoolSequence)
    ->Args({1280, 3})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// Ceres iterations per solve, cold vs warm-started from the previous window.
void BM_WarmStartIterations(benchmark::State& state) {
  const int D = static_cast<int>(state.range(0));
  artis::deep::RankPoolingOptions options;
  const Descriptors X = DriftingFeatures(options.window + kWindows, D, 2);
  double cold_its = 0, warm_its = 0;
  int solves = 0;
  for (auto _ : state) {
    Eigen::VectorXd previous;
    for (int i = 0; i < kWindows; ++i) {
      const Eigen::MatrixXd V = artis::deep::RankPoolingPreprocess(
          X.middleRows(i, options.window), options);
      int its = 0;
      const Eigen::VectorXd w = artis::deep::SolveRankSvr(V, options, {}, &its);
      cold_its += its;
      if (previous.size() > 0) {
        artis::deep::SolveRankSvr(V, options, previous, &its);
        warm_its += its;
        ++solves;
      }
      previous = w;
    }
  }
  state.counters["cold_iterations"] =
      cold_its / (state.iterations() * kWindows);
  state.counters["warm_iterations"] = warm_its / solves;
}
BENCHMARK(BM_WarmStartIterations)
    ->Arg(2048)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// One window's stages (forward direction only). Args: D, stage
// (0 preprocess, 1 Ceres solve in span, 2 preprocess + solve).
void BM_RankPoolStages(benchmark::State& state) {
  const int D = static_cast<int>(state.range(0));
  const int stage = static_cast<int>(state.range(1));
  artis::deep::RankPoolingOptions options;
  const Descriptors X = DriftingFeatures(options.window, D, 5);
  if (state.range(2) == 1)
    options.ceres_interface = artis::deep::CeresInterface::kSolve;
  const Eigen::MatrixXd V = artis::deep::RankPoolingPreprocess(X, options);
  for (auto _ : state) {
    if (stage == 0)
      benchmark::DoNotOptimize(artis::deep::RankPoolingPreprocess(X, options));
    if (stage == 1)
      benchmark::DoNotOptimize(artis::deep::SolveRankSvr(V, options));
    if (stage == 2) {
      benchmark::DoNotOptimize(artis::deep::SolveRankSvr(
          artis::deep::RankPoolingPreprocess(X, options), options));
    }
  }
  static const char* names[] = {"preprocess", "solve", "preprocess+solve"};
  state.SetLabel(std::string(names[stage]) +
                 (state.range(2) ? " ceres::Solve" : " TinySolver"));
}
BENCHMARK(BM_RankPoolStages)
    ->ArgsProduct({{31, 2048}, {0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// The TPDF match of two 4000-window sequences of 2 x 2048-d pooled features:
// the reference is three segments, the observation the same in another order.
struct TpdfPair {
  Descriptors ref;
  Descriptors obs;
  TpdfPair() {
    const int n = 4000, d = 4096;
    ref = DriftingFeatures(n, d, 3);
    obs.resize(n, d);
    obs << ref.middleRows(2500, 1500), ref.middleRows(0, 1000),
        ref.middleRows(1000, 1500);
    std::mt19937 rng(4);
    std::normal_distribution<float> g;
    for (Eigen::Index k = 0; k < obs.size(); ++k)
      obs.data()[k] += 0.05f * g(rng);
    artis::similarity::CosineSimilarityOptions options;
    options.keep_similarity = true;
    artis::similarity::CosineSimilarity(ref, obs, options, &sim);
  }
  artis::similarity::CosineSimilarityResult sim;
};
const TpdfPair& Pair() {
  static const TpdfPair pair;
  return pair;
}

// Args: stage (0 cosine GEMM, 1 threshold, 2 temporal consistency,
// 3 causal temporal consistency, 4 whole match = 0 + 1 + 2).
void BM_TpdfMatch4000(benchmark::State& state) {
  const int stage = static_cast<int>(state.range(0));
  const TpdfPair& pair = Pair();
  artis::similarity::CosineSimilarityResult sim = pair.sim;
  const artis::MatrixXf& raw = pair.sim.similarity;
  artis::Matches matches;
  for (auto _ : state) {
    switch (stage) {
      case 0:
        benchmark::DoNotOptimize(
            artis::similarity::CosineSimilarityMatrix(pair.ref, pair.obs));
        break;
      case 1: {
        state.PauseTiming();
        artis::MatrixXf A = raw;
        state.ResumeTiming();
        artis::similarity::ThresholdSimilarity({}, &A, &sim);
        break;
      }
      case 2:
        artis::matching::TemporalConsistencySearch(
            sim.thresholded, {}, &matches);
        break;
      case 3:
        artis::matching::CausalTemporalConsistencySearch(
            sim.thresholded, {}, &matches);
        break;
      case 4: {
        artis::similarity::CosineSimilarityResult result;
        artis::similarity::CosineSimilarity(pair.ref, pair.obs, {}, &result);
        artis::matching::TemporalConsistencySearch(
            result.thresholded, {}, &matches);
        break;
      }
    }
  }
  static const char* names[] = {"cosine_gemm",
                                "threshold",
                                "temporal_consistency",
                                "causal_tc",
                                "whole_match"};
  state.SetLabel(names[stage]);
  int correct = 0;
  artis::matching::TemporalConsistencySearch(sim.thresholded, {}, &matches);
  for (const artis::Match& match : matches) {
    const int j = match.obs_frame;
    const int expected = j < 1500 ? j + 2500 : j - 1500;
    correct += std::abs(match.ref_frame - expected) <= 3;
  }
  state.counters["correct_fraction"] = correct / 4000.0;
}
BENCHMARK(BM_TpdfMatch4000)
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
