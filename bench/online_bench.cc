// Latency of the on-line recognizer (online/online_recognizer.h), printed as
// figures: p50 / p99 per frame of
//  1. the matching step (Push(descriptor)) against a 4000-frame reference of
//     2304-d FHDOF-sized descriptors (goal: p99 <= 2 ms), 1 and 2 threads;
//  2. the TPDF matching step (warm-started rank pooling of W = 30 frames of
//     1280-d features + cosine + causal consistency) against 4000 frames;
//  3. end to end, Push(frame) with FHDOF extraction on 1920x1080 frames
//     (goal: >= 30 fps).
// Usage: online_bench [frames=500] [e2e_frames=60]. Runs single-process; on a
// shared machine the figures include other users' load.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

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
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Descriptors x(n, d);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = u(rng);
  return x;
}

// CPU time of the calling thread (ms): stable on a shared machine where wall
// times include waiting for a core.
double ThreadCpuMs(clockid_t clock = CLOCK_THREAD_CPUTIME_ID) {
  timespec ts;
  clock_gettime(clock, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void Report(const char* what,
            const std::vector<double>& ms,
            const std::vector<double>& cpu) {
  double sum = 0.0;
  for (double v : ms) sum += v;
  std::printf(
      "%-58s p50 %8.3f ms  p99 %8.3f ms  mean %8.3f ms  (%zu frames, "
      "%.1f fps)\n",
      what,
      Pct(ms, 0.50),
      Pct(ms, 0.99),
      sum / ms.size(),
      ms.size(),
      1000.0 * ms.size() / sum);
  std::printf(
      "%-58s   CPU time (e2e: all threads): p50 %8.3f ms  p99 %8.3f ms\n",
      "",
      Pct(cpu, 0.50),
      Pct(cpu, 0.99));
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 500;
  const int e2e_frames = argc > 2 ? std::atoi(argv[2]) : 60;
  constexpr int kRef = 4000;
  constexpr int kDim = 2304;
  const Descriptors reference = Random(kRef, kDim, 1);
  const Descriptors observation = Random(frames, kDim, 2);
  const auto labels = Labels(kRef, 20);

  struct Config {
    OnlineMethod method;
    artis::online::ReferencePrecision precision;
    int threads;
  };
  using artis::online::ReferencePrecision;
  const Config configs[] = {
      {OnlineMethod::kFhdof, ReferencePrecision::kFloat32, 1},
      {OnlineMethod::kFhdof, ReferencePrecision::kFloat32, 2},
      {OnlineMethod::kFhdof, ReferencePrecision::kFloat16, 1},
      {OnlineMethod::kFhdof, ReferencePrecision::kFloat16, 2},
      {OnlineMethod::kSeqslam, ReferencePrecision::kFloat32, 1},
  };
  for (const Config& c : configs) {
    OnlineRecognizerOptions o;
    o.method = c.method;
    o.num_threads = c.threads;
    o.reference_precision = c.precision;
    OnlineRecognizer r(reference, labels, {}, o);
    std::vector<double> ms, cpu;
    for (int t = 0; t < frames; ++t) {
      const double c0 = ThreadCpuMs();
      const auto e = r.Push(observation.row(t));
      const double c1 = ThreadCpuMs();
      if (t >= 20) {
        ms.push_back(e.latency_ms);
        cpu.push_back(c1 - c0);
      }
    }
    char what[128];
    std::snprintf(
        what,
        sizeof(what),
        "%s matching, ref %d x %d, %s, %d thread(s)",
        artis::online::OnlineMethodToString(c.method).c_str(),
        kRef,
        kDim,
        artis::online::ReferencePrecisionToString(c.precision).c_str(),
        c.threads);
    Report(what, ms, cpu);
  }
  {
    constexpr int kCnn = 1280;
    OnlineRecognizerOptions o;
    o.method = OnlineMethod::kTpdf;
    const Descriptors ref = Random(kRef, kCnn, 3);
    const Descriptors obs = Random(std::min(frames, 200), kCnn, 4);
    const auto t0 = std::chrono::steady_clock::now();
    OnlineRecognizer r(ref, labels, {}, o);
    const double build =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
            .count();
    std::vector<double> ms, cpu;
    for (Eigen::Index t = 0; t < obs.rows(); ++t) {
      const double c0 = ThreadCpuMs();
      const auto e = r.Push(obs.row(t));
      const double c1 = ThreadCpuMs();
      if (t >= o.pooling.window) {
        ms.push_back(e.latency_ms);
        cpu.push_back(c1 - c0);
      }
    }
    std::printf("(tpdf: pooling the 4000-frame reference took %.1f s)\n",
                build);
    Report("tpdf matching (W = 30, 1280-d CNN-sized), 1 thread", ms, cpu);
  }
  {
    // End to end: FHDOF extraction on 1920x1080 frames + matching.
    OnlineRecognizerOptions o;
    o.num_threads = 1;
    o.reference_precision = artis::online::ReferencePrecision::kFloat16;
    auto extractor =
        artis::features::FrameFeatureExtractor::Create(o.extractor);
    const int dim = extractor->dim();
    const Descriptors ref = Random(kRef, dim, 5);
    OnlineRecognizer r(ref, labels, {}, o);
    cv::Mat base(1080, 1920, CV_8UC3);
    cv::randu(base, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::GaussianBlur(base, base, cv::Size(0, 0), 3.0);
    std::vector<double> ms, cpu;
    cv::Mat frame;
    for (int t = 0; t < e2e_frames; ++t) {
      // A moving texture: a shifted crop of a larger pattern.
      const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 2.0 * t, 0, 1, t);
      cv::warpAffine(base,
                     frame,
                     shift,
                     base.size(),
                     cv::INTER_LINEAR,
                     cv::BORDER_REFLECT);
      const double c0 = ThreadCpuMs(CLOCK_PROCESS_CPUTIME_ID);
      const auto e = r.Push(frame);
      const double c1 = ThreadCpuMs(CLOCK_PROCESS_CPUTIME_ID);
      if (t >= 2) {
        ms.push_back(e.latency_ms);
        cpu.push_back(c1 - c0);
      }
    }
    char what[128];
    std::snprintf(what,
                  sizeof(what),
                  "end to end FHDOF 1920x1080 (%d-d) + matching (f16) vs %d",
                  dim,
                  kRef);
    Report(what, ms, cpu);
    std::printf("%-58s   (CPU time of all threads: 2-core bound %.1f fps)\n",
                "",
                2000.0 / Pct(cpu, 0.50));
  }
  return 0;
}
