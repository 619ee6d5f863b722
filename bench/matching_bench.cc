// Benchmarks of the matching half of FHDOF and the SeqSLAM baseline:
//  * the SSD difference matrix (norm identity + GEMM) in GFLOP/s beside
//    Eigen's plain sgemm of the same shape (goal: >= 70 % of it), and beside
//    OpenBLAS's sgemm where the build has it; the matrix with each GEMM
//    backend (similarity/gemm.h: /0 = auto, /1 = eigen);
//  * the whole FHDOF-sized match, 4000 x 4000 frames of 2304-d descriptors:
//    difference matrix + square contrast enhancement + centred SeqSLAM search
//    (goal: < 1 s on 2 cores), with each GEMM backend, and each stage alone;
//  * the SeqSLAM baseline on Nordland-sized input (3576 x 3576, 2048-d SAD).
// Run: build/bin/matching_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>
#include <string>

#include "artis/matching/seqslam_baseline.h"
#include "artis/matching/seqslam_search.h"
#include "artis/similarity/contrast_enhancement.h"
#include "artis/similarity/difference_matrix.h"
#include "artis/similarity/gemm.h"

namespace {

using artis::Descriptors;
using artis::MatrixXf;

Descriptors RandomDescriptors(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Descriptors x(n, d);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = u(rng);
  return x;
}

void SetGflops(benchmark::State& state, double m, double n, double d) {
  state.counters["GFLOP/s"] = benchmark::Counter(
      2.0 * m * n * d * 1e-9 * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_EigenSgemm(benchmark::State& state) {
  const int m = state.range(0), n = state.range(1), d = state.range(2);
  const Descriptors a = RandomDescriptors(m, d, 1);
  const Descriptors b = RandomDescriptors(n, d, 2);
  Eigen::MatrixXf c(m, n);
  for (auto _ : state) {
    c.noalias() = a * b.transpose();
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  SetGflops(state, m, n, d);
}

void BM_BlasSgemm(benchmark::State& state) {
  if (!artis::HasBlas()) {
    state.SkipWithError("this build has no BLAS (ARTIS_USE_BLAS); skip");
    return;
  }
  const int m = state.range(0), n = state.range(1), d = state.range(2);
  const Descriptors a = RandomDescriptors(m, d, 1);
  const Descriptors b = RandomDescriptors(n, d, 2);
  Eigen::MatrixXf c(m, n);
  for (auto _ : state) {
    artis::similarity::MultiplyABt(a.data(),
                                   m,
                                   b.data(),
                                   n,
                                   d,
                                   1.0f,
                                   c.data(),
                                   m,
                                   artis::similarity::GemmBackend::kBlas);
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  SetGflops(state, m, n, d);
  state.SetLabel(artis::BlasInfo());
}

// range(3): the GEMM backend (0 = auto, 1 = eigen).
artis::similarity::DifferenceMatrixOptions DifferenceOptions(
    const benchmark::State& state) {
  artis::similarity::DifferenceMatrixOptions options;
  options.gemm = static_cast<artis::similarity::GemmBackend>(state.range(3));
  return options;
}

std::string BackendLabel(const artis::similarity::DifferenceMatrixOptions& o,
                         int m,
                         int n,
                         int d) {
  return "gemm=" + artis::similarity::GemmBackendToString(
                       artis::similarity::ResolveGemmBackend(o.gemm, m, n, d));
}

void BM_DifferenceMatrixSsd(benchmark::State& state) {
  const int m = state.range(0), n = state.range(1), d = state.range(2);
  const Descriptors a = RandomDescriptors(m, d, 1);
  const Descriptors b = RandomDescriptors(n, d, 2);
  const auto options = DifferenceOptions(state);
  MatrixXf c;
  for (auto _ : state) {
    artis::similarity::ComputeDifferenceMatrix(a, b, options, &c);
    benchmark::DoNotOptimize(c.data());
  }
  SetGflops(state, m, n, d);
  state.SetLabel(BackendLabel(options, m, n, d));
}

void BM_DifferenceMatrixSad(benchmark::State& state) {
  const int m = state.range(0), n = state.range(1), d = state.range(2);
  const Descriptors a = RandomDescriptors(m, d, 1);
  const Descriptors b = RandomDescriptors(n, d, 2);
  artis::similarity::DifferenceMatrixOptions options;
  options.metric = artis::similarity::DifferenceMetric::kSad;
  MatrixXf c;
  for (auto _ : state) {
    artis::similarity::ComputeDifferenceMatrix(a, b, options, &c);
    benchmark::DoNotOptimize(c.data());
  }
  // 3 operations per value pair (sub, abs, add), reported as "GOP/s".
  state.counters["GOP/s"] = benchmark::Counter(
      3.0 * m * n * static_cast<double>(d) * 1e-9 * state.iterations(),
      benchmark::Counter::kIsRate);
}

MatrixXf RandomMatrix(int m, int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  MatrixXf x(m, n);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = u(rng);
  return x;
}

void BM_EnhanceContrast(benchmark::State& state) {
  const MatrixXf s = RandomMatrix(state.range(0), state.range(1));
  artis::similarity::ContrastEnhancementOptions options;
  options.mode = static_cast<artis::similarity::ContrastMode>(state.range(2));
  MatrixXf out;
  for (auto _ : state) {
    artis::similarity::EnhanceContrast(s, options, &out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(artis::similarity::ContrastModeToString(options.mode));
}

void BM_SeqslamSearch(benchmark::State& state) {
  const MatrixXf s = RandomMatrix(state.range(0), state.range(1));
  artis::Matches matches;
  for (auto _ : state) {
    artis::matching::SeqslamSearch(s, {}, &matches);
    benchmark::DoNotOptimize(matches.data());
  }
}

// The whole FHDOF match: SSD matrix + square enhancement + centred search.
void BM_FhdofMatch(benchmark::State& state) {
  const int m = state.range(0), n = state.range(1), d = state.range(2);
  const Descriptors a = RandomDescriptors(m, d, 1);
  const Descriptors b = RandomDescriptors(n, d, 2);
  const auto options = DifferenceOptions(state);
  MatrixXf diff, enhanced;
  artis::Matches matches;
  for (auto _ : state) {
    artis::similarity::ComputeDifferenceMatrix(a, b, options, &diff);
    artis::similarity::EnhanceContrast(diff, {}, &enhanced);
    artis::matching::SeqslamSearch(enhanced, {}, &matches);
    benchmark::DoNotOptimize(matches.data());
  }
  state.SetLabel(BackendLabel(options, m, n, d));
}

void BM_SeqslamBaseline(benchmark::State& state) {
  const int m = state.range(0), d = state.range(1);
  const Descriptors a = RandomDescriptors(m, d, 1);
  const Descriptors b = RandomDescriptors(m, d, 2);
  artis::Matches matches;
  for (auto _ : state) {
    artis::matching::MatchSeqslamBaseline(a, b, {}, &matches);
    benchmark::DoNotOptimize(matches.data());
  }
}

constexpr int kSquare =
    static_cast<int>(artis::similarity::ContrastMode::kSquare);
constexpr int k1d =
    static_cast<int>(artis::similarity::ContrastMode::kReference1d);
constexpr int kAuto = static_cast<int>(artis::similarity::GemmBackend::kAuto);
constexpr int kEigen = static_cast<int>(artis::similarity::GemmBackend::kEigen);

BENCHMARK(BM_EigenSgemm)
    ->Args({4000, 4000, 2304})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_BlasSgemm)
    ->Args({4000, 4000, 2304})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_DifferenceMatrixSsd)
    ->Args({4000, 4000, 2304, kAuto})
    ->Args({4000, 4000, 2304, kEigen})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_EnhanceContrast)
    ->Args({4000, 4000, kSquare})
    ->Args({4000, 4000, k1d})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_SeqslamSearch)
    ->Args({4000, 4000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_FhdofMatch)
    ->Args({4000, 4000, 2304, kAuto})
    ->Args({4000, 4000, 2304, kEigen})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_DifferenceMatrixSad)
    ->Args({3576, 3576, 2048})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(1);
BENCHMARK(BM_SeqslamBaseline)
    ->Args({3576, 2048})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
