// Hand pipeline benchmarks (MediaPipe Hands through cv::dnn), on 2 OpenCV
// threads: the plain cv::dnn forward of each model, then whole frames at
// 640 x 480 with two tracked hands (palm detection only when a track is lost)
// for the lite and the full landmark model, the "hands" frame features, and
// palm detection on every frame for comparison. items_per_second = frames
// (or forwards) a second. Skips what needs absent models or data.
//   build/bin/hands_bench [--benchmark_filter=...] [--threads N]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "artis/features/extractor.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/hands/hand_tracker.h"
#include "artis/io/video_source.h"
#include "artis/util/check.h"

namespace {

namespace fs = std::filesystem;
using artis::hands::HandTracker;
using artis::hands::HandTrackerOptions;

int g_threads = 2;

bool Have(const std::string& model) {
  try {
    artis::hands::ResolveHandModelPath(model);
    return true;
  } catch (const artis::IoError&) {
    return false;
  }
}

// 640 x 480 with two hands: frame 90 of video-samples/cup.mp4 (one hand
// holding a cup) at half size, mirrored on the left, as is on the right.
const cv::Mat& TwoHandFrame() {
  static const cv::Mat frame = [] {
    const std::string path =
        std::string(ARTIS_SOURCE_DIR) + "/../shared/data/video-samples/cup.mp4";
    if (!fs::exists(path)) return cv::Mat();
    auto source = artis::io::VideoSource::Open(path);
    cv::Mat f;
    for (int i = 0; i <= 90; ++i) {
      if (!source->Read(&f)) return cv::Mat();
    }
    cv::Mat half, mirrored;
    cv::resize(f, half, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
    cv::flip(half, mirrored, 1);
    cv::Mat out(480, 640, CV_8UC3, cv::Scalar::all(0));
    mirrored.copyTo(out(cv::Rect(0, 120, 320, 240)));
    half.copyTo(out(cv::Rect(320, 120, 320, 240)));
    return out;
  }();
  return frame;
}

// Args: model index.
void BM_Forward(benchmark::State& state) {
  static const char* kModels[] = {"palm_detection_full.onnx",
                                  "palm_detection_lite.onnx",
                                  "hand_landmark_full.onnx",
                                  "hand_landmark_lite.onnx"};
  const std::string model = kModels[state.range(0)];
  state.SetLabel(model);
  if (!Have(model)) {
    state.SkipWithError(("absent: " + model).c_str());
    return;
  }
  cv::dnn::Net net =
      cv::dnn::readNetFromONNX(artis::hands::ResolveHandModelPath(model));
  const int size = model.rfind("palm", 0) == 0 ? 192 : 224;
  const int shape[4] = {1, 3, size, size};
  cv::Mat blob(4, shape, CV_32F);
  cv::randu(blob, 0.0f, 1.0f);
  net.setInput(blob);
  net.forward();  // warm-up
  for (auto _ : state) {
    net.setInput(blob);
    benchmark::DoNotOptimize(net.forward());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Forward)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// Args: 0 lite landmark model, 1 full; 0 tracking, 1 palm detection on
// every frame (static_image_mode).
void BM_TrackTwoHands(benchmark::State& state) {
  HandTrackerOptions options;
  options.landmark_model = state.range(0) == 0 ? "hand_landmark_lite.onnx"
                                               : "hand_landmark_full.onnx";
  options.static_image_mode = state.range(1) == 1;
  state.SetLabel(options.landmark_model + (options.static_image_mode
                                               ? " palm every frame"
                                               : " tracked"));
  if (!Have(options.palm_model) || !Have(options.landmark_model)) {
    state.SkipWithError("hand models absent");
    return;
  }
  const cv::Mat& frame = TwoHandFrame();
  if (frame.empty()) {
    state.SkipWithError("../shared/data/video-samples/cup.mp4 absent");
    return;
  }
  HandTracker tracker(options);
  tracker.Track(frame);  // first palm detection
  const int palm_before = tracker.palm_runs();
  double hands = 0;
  for (auto _ : state) {
    hands += static_cast<double>(tracker.Track(frame).size());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hands_per_frame"] =
      hands / static_cast<double>(state.iterations());
  state.counters["palm_runs_per_frame"] =
      (tracker.palm_runs() - palm_before) /
      static_cast<double>(state.iterations());
}
BENCHMARK(BM_TrackTwoHands)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// The "hands" frame-feature method (tracker + 134-d descriptor), default
// options, through FrameFeatureExtractor::Push.
void BM_HandsFeatures(benchmark::State& state) {
  if (!Have("palm_detection_full.onnx") || !Have("hand_landmark_lite.onnx")) {
    state.SkipWithError("hand models absent");
    return;
  }
  const cv::Mat& frame = TwoHandFrame();
  if (frame.empty()) {
    state.SkipWithError("../shared/data/video-samples/cup.mp4 absent");
    return;
  }
  artis::hands::RegisterHandFrameFeatures();
  artis::features::ExtractorOptions options;
  options.method = "hands";
  auto extractor = artis::features::FrameFeatureExtractor::Create(options);
  std::vector<float> out(extractor->dim());
  extractor->Push(frame, out.data());
  for (auto _ : state) {
    extractor->Push(frame, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["present_left"] = out[0];
  state.counters["present_right"] = out[artis::hands::kSlotDim];
}
BENCHMARK(BM_HandsFeatures)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0)
      g_threads = std::atoi(argv[i + 1]);
  }
  cv::setNumThreads(g_threads);
  std::printf("hands_bench: OpenCV threads %d\n", cv::getNumThreads());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
