// HOF/MBH (features/motion_histograms.h) per frame at 640x480, beside the
// dense flow they are computed from (Google Benchmark; figures, not a test).
//
//   motion_bench [--benchmark_filter=...]
//
// Frames: the first two of ../shared/data/video-samples/box.mp4 (640x480)
// when present, else a textured 640x480 pair moved by 2 px. Benchmarks:
//  * BM_Flow/<w>: DenseFlow::PushPreparedFlow on a prepared pair, flow at
//    working width w (320 = ARTiS's default; 640 = full resolution);
//  * BM_HofMbh/<w>: the histogram stage alone on that flow
//    (HofMbhExtractor::PushFlow: polar images, HOF + MBHx + MBHy on the
//    default 2x2 grid, 3 temporal cells of 5 pairs, RootSIFT) -- the
//    ">= 30 fps on the existing flow" figure;
//  * BM_HofMbhRegions/<w>: the same in two 160x160 boxes (hand regions);
//  * BM_HofMbhMethod/<w>: the whole "hofmbh" frame feature (prepare + flow +
//    histograms).
// Counters: proc_cpu_ms = process CPU milliseconds a frame (all threads), and
// fps_cpu = 1000 / proc_cpu_ms, the rate one core's worth of CPU gives; the
// Time column is wall time, which on a shared machine depends on the load.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "artis/features/dense_flow.h"
#include "artis/features/motion_histograms.h"

namespace {

namespace af = artis::features;

#ifndef ARTIS_SOURCE_DIR
#define ARTIS_SOURCE_DIR "."
#endif

struct Pair {
  cv::Mat a, b;
  std::string what;
};

const Pair& Frames() {
  static const Pair pair = [] {
    Pair p;
    const std::string sample =
        std::string(ARTIS_SOURCE_DIR) + "/../shared/data/video-samples/box.mp4";
    cv::VideoCapture cap;
    if (std::filesystem::exists(sample) && cap.open(sample)) {
      cv::Mat f;
      for (int i = 0; i < 10 && cap.read(f); ++i) {
        if (i == 8) p.a = f.clone();
        if (i == 9) p.b = f.clone();
      }
    }
    if (!p.a.empty() && !p.b.empty()) {
      cv::resize(p.a, p.a, cv::Size(640, 480));
      cv::resize(p.b, p.b, cv::Size(640, 480));
      p.what = "box.mp4 frames 8-9";
    } else {
      cv::Mat noise(500, 700, CV_8UC3);
      cv::RNG(1).fill(noise, cv::RNG::UNIFORM, 0, 256);
      cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
      p.a = noise(cv::Rect(20, 10, 640, 480)).clone();
      p.b = noise(cv::Rect(18, 10, 640, 480)).clone();
      p.what = "synthetic texture (box.mp4 absent)";
    }
    std::fprintf(stderr, "motion_bench: 640x480 input: %s\n", p.what.c_str());
    return p;
  }();
  return pair;
}

af::DenseFlowOptions FlowAt(int width) {
  af::DenseFlowOptions o;
  o.width = width;
  return o;
}

cv::Mat FlowField(int width) {
  af::DenseFlow flow(FlowAt(width));
  cv::Mat ga, gb;
  flow.Prepare(Frames().a, &ga);
  flow.Prepare(Frames().b, &gb);
  flow.PushPreparedFlow(ga);
  flow.PushPreparedFlow(gb);
  return flow.flow().clone();
}

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) +
         1e-6 * static_cast<double>(ts.tv_nsec);
}

// Process CPU time over the timed loop (all threads: Farnebäck runs on
// OpenCV's pool, which the per-thread "CPU" column misses). On the shared
// 2-core machine wall times vary several-fold with the load; CPU time does
// not.
struct ProcessCpu {
  double start = ProcessCpuMs();
};

void SetFps(benchmark::State& state, const ProcessCpu& cpu) {
  const double ms = (ProcessCpuMs() - cpu.start) /
                    static_cast<double>(std::max<int64_t>(
                        1, static_cast<int64_t>(state.iterations())));
  state.counters["proc_cpu_ms"] = ms;
  state.counters["fps_cpu"] = ms > 0 ? 1e3 / ms : 0.0;
}

void BM_Flow(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  af::DenseFlow flow(FlowAt(width));
  cv::Mat ga, gb;
  flow.Prepare(Frames().a, &ga);
  flow.Prepare(Frames().b, &gb);
  bool odd = false;
  const ProcessCpu cpu;
  for (auto _ : state) {
    flow.PushPreparedFlow(odd ? ga : gb);
    odd = !odd;
    benchmark::DoNotOptimize(flow.flow().data);
  }
  state.SetLabel(std::to_string(ga.cols) + "x" + std::to_string(ga.rows) +
                 " flow");
  SetFps(state, cpu);
}

void BM_HofMbh(benchmark::State& state) {
  const cv::Mat flow = FlowField(static_cast<int>(state.range(0)));
  af::HofMbhExtractor e(af::HofMbhOptions{});
  std::vector<float> out(static_cast<size_t>(e.dim()));
  const ProcessCpu cpu;
  for (auto _ : state) {
    e.PushFlow(flow, nullptr, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(std::to_string(flow.cols) + "x" + std::to_string(flow.rows) +
                 " flow, dim " + std::to_string(e.dim()));
  SetFps(state, cpu);
}

void BM_HofMbhRegions(benchmark::State& state) {
  const cv::Mat flow = FlowField(static_cast<int>(state.range(0)));
  af::HofMbhOptions o;
  o.num_regions = 2;
  af::HofMbhExtractor e(o);
  const double s = flow.cols / 640.0;
  const std::vector<cv::Rect> boxes = {
      cv::Rect(cv::Point(static_cast<int>(100 * s), static_cast<int>(200 * s)),
               cv::Size(static_cast<int>(160 * s), static_cast<int>(160 * s))),
      cv::Rect(cv::Point(static_cast<int>(380 * s), static_cast<int>(200 * s)),
               cv::Size(static_cast<int>(160 * s), static_cast<int>(160 * s)))};
  std::vector<float> out(static_cast<size_t>(e.dim()));
  const ProcessCpu cpu;
  for (auto _ : state) {
    e.PushFlow(flow, &boxes, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel("2 boxes of 160x160 input px");
  SetFps(state, cpu);
}

void BM_HofMbhMethod(benchmark::State& state) {
  af::HofMbhOptions o;
  o.flow = FlowAt(static_cast<int>(state.range(0)));
  af::HofMbhExtractor e(o);
  std::vector<float> out(static_cast<size_t>(e.dim()));
  cv::Mat g;
  bool odd = false;
  const ProcessCpu cpu;
  for (auto _ : state) {
    const cv::Mat& f = odd ? Frames().a : Frames().b;
    odd = !odd;
    e.Prepare(f, &g);
    e.PushPrepared(g, f.size(), nullptr, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel("prepare + flow + histograms");
  SetFps(state, cpu);
}

BENCHMARK(BM_Flow)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HofMbh)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HofMbhRegions)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HofMbhMethod)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
