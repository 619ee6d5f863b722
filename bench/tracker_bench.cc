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
// [feature_options_json ...] (each merged into the end-to-end features'
// options and measured in turn, e.g. '{}' for the defaults,
// '{"hofmbh": {"flow_width": 160}}' or '{"cnn": {"frame_stride": 2}}' for the
// default stack, '{"methods": "cnn,hofmbh,hands", "weights": [1, 1, 0.5]}'
// with a hand block (on the noise frames the palm detector finds no hand
// and runs on every frame: the worst case); none: the defaults only). The step
// is measured with the reference stored as float32 and as float16
// (FrameEmissionOptions::reference_precision). Thread CPU times for the step;
// end to end the process CPU time (all threads: the CNN may use several) and
// the wall time: on a shared machine wall times include waiting for a core,
// so the CPU time per frame is the figure that says what 2 free cores allow.
// End to end the figures are means over the frames (with a CNN stride
// frames alternate between a full and a cheap one).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "artis/deep/cnn_frame_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/online/online_recognizer.h"
#include "artis/util/reference_precision.h"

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
  // The hand methods too (hands, hofmbh_hands, cnn_hands as stack blocks).
  artis::hands::RegisterHandFrameFeatures();
  const int frames = argc > 1 ? std::atoi(argv[1]) : 500;
  const int e2e_frames = argc > 2 ? std::atoi(argv[2]) : 30;
  const int m = 4000, d = argc > 3 ? std::atoi(argv[3]) : 1580;
  const Descriptors ref = Random(m, d, 1);
  const Descriptors obs = Random(frames, d, 2);
  OnlineRecognizerOptions o;
  o.method = OnlineMethod::kTrack;
  const artis::ReferencePrecision default_precision =
      o.tracker.emission.reference_precision;
  // The two storages with the default tracker, then the float16 default with
  // each of session 6's options (docs/TRACKER.md): whitening at rank 64 and
  // 256, a 10-frame fixed lag, every segment exit landing; session 7's
  // whitening of the segment pooling only (session 8: one pass over the
  // reference for both z, plus an m x rank product).
  struct Variant {
    artis::ReferencePrecision precision;
    const char* name;
    double whiten;
    int rank, lag;
    double exits;
    artis::tracking::WhitenTarget target = artis::tracking::WhitenTarget::kAll;
  };
  const Variant variants_step[] = {
      {artis::ReferencePrecision::kFloat32, "", 0.0, 256, 0, 0.0},
      {artis::ReferencePrecision::kFloat16, "", 0.0, 256, 0, 0.0},
      {artis::ReferencePrecision::kFloat16,
       " + whiten 0.05 rank 64",
       0.05,
       64,
       0,
       0.0},
      {artis::ReferencePrecision::kFloat16,
       " + whiten 0.05 rank 256",
       0.05,
       256,
       0,
       0.0},
      {artis::ReferencePrecision::kFloat16,
       " + whiten 0.05 rank 64, whiten_target segments",
       0.05,
       64,
       0,
       0.0,
       artis::tracking::WhitenTarget::kSegments},
      {artis::ReferencePrecision::kFloat16,
       " + whiten 0.03 rank 256, whiten_target segments",
       0.03,
       256,
       0,
       0.0,
       artis::tracking::WhitenTarget::kSegments},
      {artis::ReferencePrecision::kFloat16,
       " + fixed_lag 10",
       0.0,
       256,
       10,
       0.0},
      {artis::ReferencePrecision::kFloat16,
       " + segment_exit_landing 1",
       0.0,
       256,
       0,
       1.0}};
  for (const Variant& v : variants_step) {
    const artis::ReferencePrecision precision = v.precision;
    OnlineRecognizerOptions op = o;
    op.tracker.emission.reference_precision = precision;
    op.tracker.emission.whiten = v.whiten;
    op.tracker.emission.whiten_rank = v.rank;
    op.tracker.emission.whiten_target = v.target;
    op.tracker.fixed_lag = v.lag;
    op.tracker.segment_exit_landing = v.exits;
    OnlineRecognizer r(ref, Labels(m, 40), {}, op);
    std::vector<double> cpu, wall;
    for (int t = 0; t < frames; ++t) {
      const double c0 = ThreadCpuMs(), w0 = WallMs();
      r.Push(obs.row(t));
      cpu.push_back(ThreadCpuMs() - c0);
      wall.push_back(WallMs() - w0);
    }
    const double p99 = Pct(cpu, 0.99);
    std::printf(
        "track step, reference %d x %d stored as %s%s%s, %d frames: thread "
        "CPU p50 %.3f ms, p99 %.3f ms (goal p99 <= 2 ms: %s); wall p50 %.3f "
        "ms, p99 %.3f ms\n",
        m,
        d,
        artis::ReferencePrecisionToString(precision).c_str(),
        precision == default_precision ? " (the default)" : "",
        v.name,
        frames,
        Pct(cpu, 0.5),
        p99,
        p99 <= 2.0 ? "met" : "MISSED",
        Pct(wall, 0.5),
        Pct(wall, 0.99));
  }

  if (e2e_frames <= 0) return 0;
  // End to end with the default features at 640x480 (and the variants).
  std::vector<std::string> variants;
  for (int i = 4; i < argc; ++i) variants.push_back(argv[i]);
  if (variants.empty()) variants.push_back("");
  for (const std::string& variant : variants) {
    try {
      cv::Mat frame(480, 640, CV_8UC3);
      cv::randu(frame, 0, 255);
      OnlineRecognizerOptions e = o;
      if (!variant.empty())
        artis::features::ApplyOptionsJson(variant, &e.track_features);
      artis::deep::RegisterCnnFrameFeatures();
      // The reference: the features of a few frames (their dimension).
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
      double wall_sum = 0.0, cpu_sum = 0.0;
      for (size_t t = 0; t < ms.size(); ++t) {
        wall_sum += ms[t];
        cpu_sum += cpu_ms[t];
      }
      const double wall_mean = wall_sum / e2e_frames;
      const double cpu_mean = cpu_sum / e2e_frames;
      const double fps = 1000.0 / wall_mean;
      // What the CPU time allows: on 2 free cores when a frame's work spreads
      // over both (an upper bound: the CNN's layers use several threads, the
      // flow and the step one), and on one free core (the other one busy
      // with other work: the margin the goal needs on a loaded machine).
      const double fps_two = 2000.0 / cpu_mean;
      const double fps_one = 1000.0 / cpu_mean;
      std::printf(
          "track end to end 640x480, features \"%s\" %s (%d-d), %d frames: "
          "wall mean %.1f ms/frame = %.1f fps (goal >= 15 fps: %s here; wall "
          "p50 %.1f ms); process CPU mean %.1f ms/frame (p50 %.1f) = at most "
          "%.1f fps on 2 free cores, %.1f fps on one (>= 15 fps with one core "
          "busy elsewhere: %s)\n",
          e.track_features.method.c_str(),
          variant.empty() ? "(defaults)" : variant.c_str(),
          static_cast<int>(extractor->dim()),
          e2e_frames,
          wall_mean,
          fps,
          fps >= 15.0 ? "met" : "MISSED",
          Pct(ms, 0.5),
          cpu_mean,
          Pct(cpu_ms, 0.5),
          fps_two,
          fps_one,
          fps_one >= 15.0 ? "met" : "MISSED");
    } catch (const std::exception& ex) {
      std::printf("track end to end %s skipped: %s\n",
                  variant.empty() ? "(defaults)" : variant.c_str(),
                  ex.what());
    }
  }
  return 0;
}
