// artis_online REFERENCE --ref-labels L.csv [--actions actions.txt]
//              --source VIDEO|DEVICE [--method fhdof|tpdf|seqslam]
//              [--realtime] [--obs-labels L.csv]
//
// Recognises the current and the next action frame by frame against a
// one-shot reference (online/online_recognizer.h). REFERENCE is a video,
// image folder, clip list or HDF5 feature file of the reference run. Prints
// one JSON line per processed frame (frame, ref_frame, score, confidence,
// action, next_action, progress, frames_to_next, seconds_to_next,
// latency_ms) on stdout, then one summary line {"summary": ...} (frames,
// processed, dropped, fps, latency p50/p99, and with --obs-labels the
// anticipation metrics of online/anticipation.h).
//
// --realtime replays a video at its own frame rate: a reader thread releases
// frame k at k / fps seconds and keeps only the newest unprocessed frame, so
// frames that arrive while the recognizer is busy are dropped (counted)
// instead of falling behind. Cameras (cam:N or N) always run this way.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app_util.h"
#include "artis/io/labels.h"
#include "artis/io/video_source.h"
#include "artis/online/anticipation.h"
#include "artis/online/online_recognizer.h"
#include "commands.h"
#include "matcher_flags.h"

namespace artis::apps {
namespace {

bool IsCamera(const std::string& spec) {
  if (spec.rfind("cam:", 0) == 0) return true;
  return !spec.empty() &&
         std::all_of(spec.begin(), spec.end(), [](unsigned char c) {
           return std::isdigit(c) != 0;
         });
}

nlohmann::json Number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t k = std::min(
      v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - (p > 0));
  return v[k];
}

// The newest frame not yet processed (single slot; an unprocessed frame is
// replaced, and counted as dropped, when a newer one arrives).
struct Mailbox {
  std::mutex mutex;
  std::condition_variable ready;
  cv::Mat frame;
  int index = -1;
  bool full = false;
  bool done = false;
  int dropped = 0;
  std::exception_ptr error;
};

}  // namespace

int RunOnline(int argc, char** argv) {
  return RunGuarded("artis_online", [&]() -> int {
    CLI::App app{"On-line recognition of the current and next action",
                 "artis_online"};
    std::string reference, ref_labels_path, actions_path, source_spec,
        obs_labels_path, method = "fhdof", next_rule = "first_pending";
    bool realtime = false, quiet = false;
    double fps = 0.0;
    online::OnlineRecognizerOptions options;
    app.add_option("REFERENCE",
                   reference,
                   "Reference run: video, image folder, clip list or HDF5 "
                   "feature file")
        ->required();
    app.add_option("--ref-labels", ref_labels_path, "Reference labels CSV")
        ->required();
    app.add_option("--actions", actions_path, "Action list (actions.txt)");
    app.add_option("--source", source_spec, "Observation video or device")
        ->required();
    app.add_option(
           "--method", method, "fhdof, tpdf, seqslam or track (recommended)")
        ->capture_default_str();
    app.add_flag("--realtime",
                 realtime,
                 "Replay the video at its own fps, dropping frames rather "
                 "than falling behind");
    app.add_option("--obs-labels",
                   obs_labels_path,
                   "Observation labels CSV: print anticipation metrics");
    app.add_option("--hysteresis",
                   options.hysteresis_frames,
                   "Frames a new action must persist")
        ->capture_default_str();
    app.add_option("--min-confidence",
                   options.min_confidence,
                   "Minimum confidence to announce")
        ->capture_default_str();
    app.add_option(
           "--next-rule", next_rule, "first_pending or reference_successor")
        ->capture_default_str();
    app.add_option("--ds", options.search.ds, "Sequence length (fhdof)")
        ->capture_default_str();
    app.add_option(
           "--window", options.pooling.window, "Rank-pooling window W (tpdf)")
        ->capture_default_str();
    app.add_option("--fps", fps, "Observation fps (0: the source's)");
    app.add_option("--threads", options.num_threads, "Threads per frame")
        ->capture_default_str();
    app.add_flag("--quiet", quiet, "Only print the summary");
    // The tracker's options by the matcher's names (--track.emission.beta).
    MatcherFlags track_flags;
    track_flags.Add(&app, {"track"});
    AddConfigFileOption(&app);
    if (HandleListMethods(&app, argc, argv)) return 0;
    CLI11_PARSE(app, argc, argv);

    options.method = online::OnlineMethodFromString(method);
    track_flags.Apply();
    options.tracker = track_flags.options.track;
    options.seqslam.search.ds = options.search.ds;
    options.next_action_rule = online::NextActionRuleFromString(next_rule);
    std::vector<std::string> actions;
    if (!actions_path.empty()) actions = io::ReadActionList(actions_path);
    const io::RunLabels ref_labels =
        io::ReadRunLabels(ref_labels_path, actions);

    auto source = io::VideoSource::Open(source_spec);
    options.fps =
        fps > 0.0 ? fps : (source->fps() > 0.0 ? source->fps() : 30.0);
    auto recognizer = online::OnlineRecognizer::FromReference(
        reference, ref_labels, actions, options);

    std::optional<online::AnticipationEvaluator> evaluator;
    if (!obs_labels_path.empty()) {
      evaluator.emplace(io::ReadRunLabels(obs_labels_path, actions));
    }

    std::vector<double> latencies;
    int processed = 0;
    auto emit = [&](int frame, const online::Estimate& e) {
      latencies.push_back(e.latency_ms);
      ++processed;
      if (evaluator) {
        evaluator->Add(frame, e.action, e.next_action, e.announced);
      }
      if (quiet) return;
      nlohmann::json j;
      j["frame"] = frame;
      j["ref_frame"] = e.ref_frame;
      j["score"] = Number(e.score);
      j["confidence"] = Number(e.confidence);
      j["announced"] = e.announced;
      j["action"] = e.action;
      j["next_action"] = e.next_action;
      j["progress"] = Number(e.progress);
      j["frames_to_next"] = Number(e.frames_to_next);
      j["seconds_to_next"] = Number(e.seconds_to_next);
      j["latency_ms"] = Number(e.latency_ms);
      j["action_probabilities"] = e.action_probabilities;
      std::cout << j.dump() << '\n';
    };

    const auto start = std::chrono::steady_clock::now();
    int frames = 0, dropped = 0;
    if (!realtime && !IsCamera(source_spec)) {
      cv::Mat frame;
      while (source->Read(&frame)) {
        emit(frames, recognizer->Push(frame));
        ++frames;
      }
    } else {
      Mailbox box;
      const double period = source->fps() > 0.0 && !IsCamera(source_spec)
                                ? 1.0 / source->fps()
                                : 0.0;
      std::thread reader([&] {
        try {
          cv::Mat frame;
          int k = 0;
          const auto t0 = std::chrono::steady_clock::now();
          while (source->Read(&frame)) {
            if (period > 0.0) {
              std::this_thread::sleep_until(
                  t0 + std::chrono::duration_cast<
                           std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(k * period)));
            }
            {
              std::lock_guard<std::mutex> lock(box.mutex);
              if (box.full) ++box.dropped;
              frame.copyTo(box.frame);
              box.index = k;
              box.full = true;
            }
            box.ready.notify_one();
            ++k;
          }
        } catch (...) {
          std::lock_guard<std::mutex> lock(box.mutex);
          box.error = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(box.mutex);
        box.done = true;
        box.ready.notify_one();
      });
      cv::Mat frame;
      while (true) {
        int index = -1;
        {
          std::unique_lock<std::mutex> lock(box.mutex);
          box.ready.wait(lock, [&] { return box.full || box.done; });
          if (!box.full) break;
          cv::swap(frame, box.frame);
          index = box.index;
          box.full = false;
        }
        emit(index, recognizer->Push(frame));
        frames = index + 1;
      }
      reader.join();
      if (box.error) std::rethrow_exception(box.error);
      dropped = box.dropped;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();

    nlohmann::json summary;
    summary["frames"] = frames;
    summary["processed"] = processed;
    summary["dropped"] = dropped;
    summary["wall_s"] = wall;
    summary["fps"] = Number(wall > 0.0 ? processed / wall : 0.0);
    summary["latency_p50_ms"] = Number(Percentile(latencies, 0.50));
    summary["latency_p99_ms"] = Number(Percentile(latencies, 0.99));
    summary["method"] = method;
    summary["realtime"] = realtime;
    if (evaluator) {
      const online::AnticipationReport report = evaluator->Finish();
      summary["anticipation"] = nlohmann::json::parse(report.ToJson());
      std::cerr << report.Report();
    }
    std::cout << nlohmann::json{{"summary", summary}}.dump() << std::endl;
    return 0;
  });
}

}  // namespace artis::apps
