// Latency of the step tracker (tracking/step_tracker.h, method "track"),
// printed as figures:
//  1. the on-line step (OnlineRecognizer::Push(descriptor), features
//     excluded) against a 4000-frame reference of 1580-d descriptors (the
//     default stack's size: cnn 1280 + hofmbh 300), 40 labelled segments
//     (goal: p99 <= 2 ms CPU);
//  2. end to end at 640x480 with the default features
//     (matching::kTrackFeatureMethod), Push(frame) (goal: >= 15 fps), when
//     the CNN model is present (models/).
// Usage: tracker_bench [frames=500] [e2e_frames=30] [dim=1580]
// [feature_options_json] (merged into the end-to-end features' options, e.g.
// '{"hofmbh": {"flow_width": 160}}' for the default stack). Thread CPU
// times (process CPU time end to end, where the CNN may use several
// threads): on a shared machine wall times include waiting for a core.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <random>
#include <vector>

#include "artis/deep/cnn_frame_features.h"
#include "artis/online/online_recognizer.h"

namespace {

using artis::Descriptors;
using artis::online::OnlineMethod;
using artis::online::OnlineRecognizer;
using artis::online::OnlineRecognizerOptions;

double Pct(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double ProcessCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double WallMs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

artis::io::RunLabels Labels(int frames, int segments) {
  artis::io::RunLabels l;
  const int len = frames / segments;
  for (int s = 0; s < segments; ++s) {
    artis::io::Segment seg;
    seg.action = "a" + std::to_string(s);
    seg.start = s * len;
    seg.end = s == segments - 1 ? frames - 1 : (s + 1) * len - 1;
    l.segments.push_back(seg);
  }
  return l;
}

Descriptors Random(int n, int d, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  Descriptors x(n, d);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 500;
  const int e2e_frames = argc > 2 ? std::atoi(argv[2]) : 30;
  const int m = 4000, d = argc > 3 ? std::atoi(argv[3]) : 1580;
  const Descriptors ref = Random(m, d, 1);
  const Descriptors obs = Random(frames, d, 2);
  OnlineRecognizerOptions o;
  o.method = OnlineMethod::kTrack;
  OnlineRecognizer r(ref, Labels(m, 40), {}, o);
  std::vector<double> cpu, wall;
  for (int t = 0; t < frames; ++t) {
    const double c0 = ThreadCpuMs(), w0 = WallMs();
    r.Push(obs.row(t));
    cpu.push_back(ThreadCpuMs() - c0);
    wall.push_back(WallMs() - w0);
  }
  std::printf(
      "track step, reference %d x %d, %d frames: CPU p50 %.3f ms, p99 %.3f "
      "ms (goal <= 2 ms); wall p50 %.3f ms, p99 %.3f ms\n",
      m,
      d,
      frames,
      Pct(cpu, 0.5),
      Pct(cpu, 0.99),
      Pct(wall, 0.5),
      Pct(wall, 0.99));

  if (e2e_frames <= 0) return 0;
  // End to end with the default features at 640x480.
  try {
    std::mt19937 rng(3);
    cv::Mat frame(480, 640, CV_8UC3);
    cv::randu(frame, 0, 255);
    OnlineRecognizerOptions e = o;
    if (argc > 4) artis::features::ApplyOptionsJson(argv[4], &e.track_features);
    artis::deep::RegisterCnnFrameFeatures();
    // The reference: the default features of a few frames (their dimension).
    auto extractor =
        artis::features::FrameFeatureExtractor::Create(e.track_features);
    Descriptors small(200, extractor->dim());
    Eigen::RowVectorXf row(extractor->dim());
    extractor->Push(frame, row.data());
    for (int i = 0; i < small.rows(); ++i)
      small.row(i) = row + 0.01f * Random(1, extractor->dim(), i).row(0);
    OnlineRecognizer rr(small, Labels(200, 4), {}, e);
    std::vector<double> ms, cpu_ms;
    for (int t = 0; t < e2e_frames; ++t) {
      cv::randu(frame, 0, 255);
      const double w0 = WallMs(), c0 = ProcessCpuMs();
      rr.Push(frame);
      ms.push_back(WallMs() - w0);
      cpu_ms.push_back(ProcessCpuMs() - c0);
    }
    const double p50 = Pct(ms, 0.5);
    std::printf(
        "track end to end 640x480, features \"%s\" %s (%d-d): wall p50 %.1f "
        "ms/frame = %.1f fps (goal >= 15 fps); process CPU p50 %.1f "
        "ms/frame\n",
        e.track_features.method.c_str(),
        argc > 4 ? argv[4] : "(defaults)",
        static_cast<int>(extractor->dim()),
        p50,
        1000.0 / p50,
        Pct(cpu_ms, 0.5));
  } catch (const std::exception& ex) {
    std::printf("track end to end skipped: %s\n", ex.what());
  }
  return 0;
}
