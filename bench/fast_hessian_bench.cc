// Per-frame time of ARTiS's Fast-Hessian detector on 1920 x 1080 frames,
// beside OpenCV 4.6 SURF::detect's figure on the same 2-core machine (266 ms,
// detection only; measured where OpenCV had non-free xfeatures2d).
//
//   build/bin/fast_hessian_bench [--benchmark_filter=...]
//   [--benchmark_min_time=2]
//
// Images come from ../shared/reference/surf beside the source tree; each
// benchmark is skipped with a message when its image is absent.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "artis/features/fast_hessian.h"
#include "artis/features/keypoint_detector.h"

namespace {

constexpr double kOpenCvSurfMs =
    266.0;  // OpenCV 4.6 SURF::detect, 1920x1080, 2 cores

std::string SharedImage(const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::path(ARTIS_SOURCE_DIR).parent_path() / "shared" /
      "reference" / "surf" / name;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

void BM_FastHessian(benchmark::State& state,
                    const std::string& name,
                    bool gray_input,
                    int threads) {
  const std::string path = SharedImage(name);
  if (path.empty()) {
    state.SkipWithError(
        ("../shared/reference/surf/" + name + " is absent; skip").c_str());
    return;
  }
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  if (gray_input) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  const int saved_threads = cv::getNumThreads();
  cv::setNumThreads(threads);
  artis::features::FastHessianDetector detector;
  std::vector<cv::KeyPoint> keypoints;
  detector.Detect(image, &keypoints);  // first frame of this size: allocations
  double total_ms = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    detector.Detect(image, &keypoints);
    total_ms += std::chrono::duration<double, std::milli>(
                    std::chrono::steady_clock::now() - start)
                    .count();
    benchmark::DoNotOptimize(keypoints.data());
  }
  cv::setNumThreads(saved_threads);
  state.counters["keypoints"] = static_cast<double>(keypoints.size());
  state.counters["ms_per_frame"] =
      benchmark::Counter(total_ms, benchmark::Counter::kAvgIterations);
  state.counters["x_vs_opencv"] =
      state.iterations() > 0
          ? kOpenCvSurfMs / (total_ms / static_cast<double>(state.iterations()))
          : 0.0;
  state.counters["opencv_surf_ms"] = kOpenCvSurfMs;
  state.SetLabel(name + (gray_input ? " gray" : " bgr") +
                 " threads=" + std::to_string(threads));
}

void BM_KeypointDetector(benchmark::State& state,
                         artis::features::DetectorType type) {
  const std::string path = SharedImage("scene_1920x1080.png");
  if (path.empty()) {
    state.SkipWithError(
        "../shared/reference/surf/scene_1920x1080.png is absent; skip");
    return;
  }
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  artis::features::KeypointDetectorOptions options;
  options.type = type;
  auto detector = artis::features::KeypointDetector::Create(options);
  std::vector<cv::KeyPoint> keypoints;
  for (auto _ : state) {
    detector->Detect(image, &keypoints);
    benchmark::DoNotOptimize(keypoints.data());
  }
  state.counters["keypoints"] = static_cast<double>(keypoints.size());
  state.SetLabel(artis::features::DetectorTypeToString(type));
}

}  // namespace

int main(int argc, char** argv) {
  const int cores = cv::getNumberOfCPUs();
  for (const char* name : {"scene_1920x1080.png", "box_f200_1920x1080.png"}) {
    for (const int threads : {1, cores}) {
      benchmark::RegisterBenchmark((std::string("FastHessian/") + name +
                                    "/bgr/threads:" + std::to_string(threads))
                                       .c_str(),
                                   BM_FastHessian,
                                   std::string(name),
                                   false,
                                   threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MeasureProcessCPUTime();
    }
    benchmark::RegisterBenchmark(
        (std::string("FastHessian/") + name + "/gray").c_str(),
        BM_FastHessian,
        std::string(name),
        true,
        cores)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime();
  }
  using artis::features::DetectorType;
  for (const DetectorType t : {DetectorType::kFast,
                               DetectorType::kOrb,
                               DetectorType::kAgast,
                               DetectorType::kGftt}) {
    benchmark::RegisterBenchmark(
        ("KeypointDetector/" + artis::features::DetectorTypeToString(t))
            .c_str(),
        BM_KeypointDetector,
        t)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf(
      "OpenCV 4.6 SURF::detect on 1920x1080 (this 2-core machine): %.0f "
      "ms/frame; "
      "goal: >= 10x faster (<= %.1f ms)\n",
      kOpenCvSurfMs,
      kOpenCvSurfMs / 10);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
