// artis_online REFERENCE --ref-labels L.csv [--actions actions.txt]
//              --source VIDEO|DEVICE [--method fhdof|tpdf|seqslam|track]
//              [--realtime] [--obs-labels L.csv]
//
// Recognises the current and the next action frame by frame against a
// one-shot reference (online/online_recognizer.h). REFERENCE is a video,
// image folder, clip list or HDF5 feature file of the reference run.
//
// Streaming contract (docs/ONLINE.md, docs/online.schema.json): stdout
// carries one JSON object per line, written and flushed as a whole, each
// with "type": "estimate" (one per processed frame), then one "summary"
// (frames, processed, dropped, fps, latency p50/p99, and with --obs-labels
// the anticipation metrics of online/anticipation.h), or an "error" line
// before a non-zero exit. SIGINT / SIGTERM stop the run after the current
// frame: the summary follows (with "interrupted") and the exit code is 0.
// A closed stdout (a reader that has seen enough) ends the run quietly
// (exit 0, nothing on stderr).
//
// Stamps: a video's frame k is stamped k / fps (its position), a camera's
// frame with the time it was read (seconds since the start); latency_ms is
// the time from the frame being read (released, in real time) to its
// estimate.
//
// --track.fixed_lag L (method track) adds to every estimate line the step
// of the frame L frames back, smoothed over the L frames since (fields
// fixed_lag, lagged_frame, lagged_action, lagged_action_id,
// lagged_probability, lagged_confidence; -1 / "" / 0 before L frames and for
// the paper's methods).
//
// --overlay out.mp4 writes the live overlay (online/overlay.h) of every
// processed frame (H.264, else MPEG-4 Part 2, in mp4 at the source's fps);
// --show shows it in a window (needs a display).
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
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app_util.h"
#include "artis/features/stacked_features.h"
#include "artis/io/labels.h"
#include "artis/io/video_source.h"
#include "artis/online/anticipation.h"
#include "artis/online/online_recognizer.h"
#include "artis/online/overlay.h"
#include "artis/util/check.h"
#include "artis/util/options_cli.h"
#include "commands.h"
#include "matcher_flags.h"
#ifdef ARTIS_HAVE_HIGHGUI
#include <opencv2/highgui.hpp>
#endif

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

// The signal that asked the run to stop (0: none).
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void OnStopSignal(int signal) { g_stop_signal = signal; }

void InstallSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // writes in progress complete
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A closed stdout shows as EPIPE from the write instead of killing us.
  std::signal(SIGPIPE, SIG_IGN);
}

// Writes whole JSON lines to stdout, flushed one by one; false once stdout
// is closed (then everything after is dropped quietly).
class LineWriter {
 public:
  bool Write(const nlohmann::json& j) {
    if (closed_) return false;
    const std::string line = j.dump() + '\n';
    if (std::fwrite(line.data(), 1, line.size(), stdout) != line.size() ||
        std::fflush(stdout) != 0) {
      closed_ = true;
    }
    return !closed_;
  }
  bool closed() const { return closed_; }

 private:
  bool closed_ = false;
};

// The newest frame not yet processed (single slot; an unprocessed frame is
// replaced, and counted as dropped, when a newer one arrives).
struct Mailbox {
  std::mutex mutex;
  std::condition_variable ready;
  cv::Mat frame;
  int index = -1;
  double stamp = 0.0;
  std::chrono::steady_clock::time_point released;
  bool full = false;
  bool done = false;
  int dropped = 0;
  std::exception_ptr error;
};

}  // namespace

int RunOnline(int argc, char** argv) {
  LineWriter out;
  std::filesystem::path overlay_tmp;  // removed when the run fails
  auto body = [&]() -> int {
    CLI::App app{"On-line recognition of the current and next action",
                 "artis_online"};
    std::string reference, ref_labels_path, actions_path, source_spec,
        obs_labels_path, method = "fhdof", next_rule = "first_pending",
                         overlay_path, ref_video;
    bool realtime = false, quiet = false, show = false;
    double fps = 0.0;
    online::OnlineRecognizerOptions options;
    online::OverlayOptions overlay_options;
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
    CLI::Option* ds_flag =
        app.add_option("--ds", options.search.ds, "Sequence length (fhdof)")
            ->capture_default_str();
    app.add_option(
           "--window", options.pooling.window, "Rank-pooling window W (tpdf)")
        ->capture_default_str();
    app.add_option("--fps", fps, "Observation fps (0: the source's)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--threads", options.num_threads, "Threads per frame")
        ->capture_default_str();
    app.add_flag("-q,--quiet",
                 quiet,
                 "Only print the summary line (no per-frame lines) and no "
                 "informational lines on stderr");
    app.add_option("--overlay",
                   overlay_path,
                   "Write the live overlay video (mp4) of the processed "
                   "frames");
    app.add_flag("--show", show, "Show the live overlay in a window");
    app.add_option("--ref-video",
                   ref_video,
                   "Reference video for the overlay (default: REFERENCE "
                   "unless it is a feature file)");
    app.add_option("--overlay-height",
                   overlay_options.panel_height,
                   "Overlay panel height (pixels)")
        ->capture_default_str();
    // The tracker's options by the matcher's names (--track.emission.beta).
    MatcherFlags track_flags;
    track_flags.Add(&app, {"track"});
    // The track method's stack by artis_match's names (--features.stack.*,
    // --stack-methods, --stack-weights): merged into
    // --online.track_features.method_options_json.
    features::StackOptions stack;
    const auto stack_flags = util::AddOptionFlags(
        &app,
        &stack,
        "features.stack.",
        "Features: the track method's stack (as artis_match)",
        {},
        {{"methods", "--stack-methods"}, {"weights", "--stack-weights"}});
    // Every other option of the recognizer by its path
    // (--online.hysteresis_frames, --online.search.ds, ...; the flags above
    // are shorthands for some of them).
    util::AddOptionFlags(&app,
                         &options,
                         "online.",
                         "On-line recognizer",
                         {"method", "tracker."});
    AddConfigFileOption(&app);
    AddVersionFlag(&app);
    if (HandleListMethods(&app, argc, argv)) return 0;
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return ParseErrorExit(app, e);
    }
    InstallSignalHandlers();
    if (show) {
#ifdef ARTIS_HAVE_HIGHGUI
      const char* display = std::getenv("DISPLAY");
      const char* wayland = std::getenv("WAYLAND_DISPLAY");
      ARTIS_THROW_CHECK((display && *display) || (wayland && *wayland),
                        "--show: no display (DISPLAY is not set)");
#else
      throw std::invalid_argument(
          "--show: this build has no OpenCV highgui (window support)");
#endif
    }
    options.method = online::OnlineMethodFromString(method);
    if (const nlohmann::json given = util::GivenOptionsJson(stack_flags, stack);
        !given.empty()) {
      features::MergeStackOptionsJson(
          given.dump(), &options.track_features, "--features.stack.*");
    }
    track_flags.Apply();
    options.tracker = track_flags.options.track;
    if (ds_flag->count() > 0) options.seqslam.search.ds = options.search.ds;
    options.next_action_rule = online::NextActionRuleFromString(next_rule);
    ThrowIfInvalid(overlay_options, "--overlay-height");
    const bool camera = IsCamera(source_spec);
    std::vector<std::string> actions;
    if (!actions_path.empty()) actions = io::ReadActionList(actions_path);
    const io::RunLabels ref_labels =
        io::ReadRunLabels(ref_labels_path, actions);

    auto source = io::VideoSource::Open(source_spec);
    options.fps =
        fps > 0.0 ? fps : (source->fps() > 0.0 ? source->fps() : 30.0);
    auto recognizer = online::OnlineRecognizer::FromReference(
        reference, ref_labels, actions, options);

    // The overlay: renderer, reference frames by index, writer / window.
    std::optional<online::OverlayRenderer> renderer;
    std::optional<online::ReferenceFrames> ref_frames;
    cv::VideoWriter writer;
    if (!overlay_path.empty() || show) {
      renderer.emplace(recognizer->actions(),
                       recognizer->reference_labels(),
                       recognizer->reference_frames(),
                       overlay_options);
      if (ref_video.empty()) {
        const std::string ext =
            std::filesystem::path(reference).extension().string();
        if (ext != ".h5" && ext != ".hdf5") ref_video = reference;
      }
      if (!ref_video.empty()) ref_frames.emplace(ref_video);
    }
    auto draw = [&](const cv::Mat& frame, const online::Estimate& e) {
      if (!renderer) return;
      const cv::Mat ref = ref_frames ? ref_frames->Get(e.ref_frame) : cv::Mat();
      const cv::Mat picture = renderer->Render(frame, ref, e);
      if (!overlay_path.empty()) {
        if (!writer.isOpened()) {
          // Written beside the target and renamed at the end, so a partial
          // video never appears under its name.
          const std::filesystem::path target(overlay_path);
          overlay_tmp = target.parent_path() /
                        ("." + target.filename().string() + ".tmp.mp4");
          // H.264 where OpenCV's FFmpeg has an encoder for it, else
          // MPEG-4 Part 2; both in mp4, both play in common players.
          for (const int fourcc :
               {cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                cv::VideoWriter::fourcc('m', 'p', '4', 'v')}) {
            if (writer.open(overlay_tmp.string(),
                            cv::CAP_FFMPEG,
                            fourcc,
                            options.fps,
                            picture.size())) {
              break;
            }
          }
          ARTIS_THROW_CHECK(writer.isOpened(),
                            "--overlay: cannot write " << overlay_path);
        }
        writer.write(picture);
      }
#ifdef ARTIS_HAVE_HIGHGUI
      if (show) {
        cv::imshow("artis_online", picture);
        if (cv::waitKey(1) == 27) g_stop_signal = SIGINT;  // Esc stops
      }
#endif
    };

    std::optional<online::AnticipationEvaluator> evaluator;
    if (!obs_labels_path.empty()) {
      evaluator.emplace(io::ReadRunLabels(obs_labels_path, actions));
    }

    std::vector<double> latencies;
    int processed = 0;
    auto emit = [&](int frame,
                    const online::Estimate& e,
                    std::chrono::steady_clock::time_point read_at) {
      const double latency = std::chrono::duration<double, std::milli>(
                                 std::chrono::steady_clock::now() - read_at)
                                 .count();
      latencies.push_back(latency);
      ++processed;
      if (evaluator) {
        evaluator->Add(frame, e.action, e.next_action, e.announced);
      }
      if (quiet) return;
      nlohmann::json j;
      j["type"] = "estimate";
      j["frame"] = frame;
      j["stamp"] = Number(e.stamp);
      j["ref_frame"] = e.ref_frame;
      j["score"] = Number(e.score);
      j["confidence"] = Number(e.confidence);
      j["announced"] = e.announced;
      j["action"] = e.action;
      j["action_id"] = e.action_id;
      j["next_action"] = e.next_action;
      j["next_action_id"] = e.next_action_id;
      j["progress"] = Number(e.progress);
      j["speed"] = Number(e.speed);
      j["frames_to_next"] = Number(e.frames_to_next);
      j["seconds_to_next"] = Number(e.seconds_to_next);
      j["action_probabilities"] = e.action_probabilities;
      j["fixed_lag"] = e.fixed_lag;
      j["lagged_frame"] = e.lagged_frame;
      j["lagged_action"] = e.lagged_action;
      j["lagged_action_id"] = e.lagged_action_id;
      j["lagged_probability"] = Number(e.lagged_probability);
      j["lagged_confidence"] = Number(e.lagged_confidence);
      j["latency_ms"] = Number(latency);
      j["compute_ms"] = Number(e.latency_ms);
      out.Write(j);
    };
    auto stopping = [&] { return g_stop_signal != 0 || out.closed(); };

    const auto start = std::chrono::steady_clock::now();
    const double source_fps = source->fps() > 0.0 ? source->fps() : 0.0;
    auto stamp_of = [&](int index) {
      if (camera || source_fps <= 0.0) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                             start)
            .count();
      }
      return index / source_fps;
    };
    int frames = 0, dropped = 0;
    if (!realtime && !camera) {
      cv::Mat frame;
      while (!stopping() && source->Read(&frame)) {
        const auto read_at = std::chrono::steady_clock::now();
        const online::Estimate e =
            recognizer->Push(frame, stamp_of(source->index()));
        emit(frames, e, read_at);
        draw(frame, e);
        ++frames;
      }
    } else {
      Mailbox box;
      const double period =
          source_fps > 0.0 && !camera ? 1.0 / source_fps : 0.0;
      std::thread reader([&] {
        try {
          cv::Mat frame;
          int k = 0;
          const auto t0 = std::chrono::steady_clock::now();
          while (g_stop_signal == 0 && source->Read(&frame)) {
            if (period > 0.0) {
              std::this_thread::sleep_until(
                  t0 + std::chrono::duration_cast<
                           std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(k * period)));
            }
            {
              std::lock_guard<std::mutex> lock(box.mutex);
              if (box.done) break;  // the consumer stopped
              if (box.full) ++box.dropped;
              frame.copyTo(box.frame);
              box.index = k;
              box.stamp = stamp_of(source->index());
              box.released = std::chrono::steady_clock::now();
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
        double stamp = 0.0;
        std::chrono::steady_clock::time_point released;
        {
          std::unique_lock<std::mutex> lock(box.mutex);
          // Woken by a frame, the end, or every 50 ms to see a signal.
          while (!box.full && !box.done && !stopping()) {
            box.ready.wait_for(lock, std::chrono::milliseconds(50));
          }
          if (!box.full || stopping()) {
            box.done = true;
            break;
          }
          cv::swap(frame, box.frame);
          index = box.index;
          stamp = box.stamp;
          released = box.released;
          box.full = false;
        }
        const online::Estimate e = recognizer->Push(frame, stamp);
        emit(index, e, released);
        draw(frame, e);
        frames = index + 1;
      }
      reader.join();
      if (box.error) std::rethrow_exception(box.error);
      dropped = box.dropped;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    if (writer.isOpened()) {
      writer.release();
      std::filesystem::rename(overlay_tmp, overlay_path);
    }
    if (out.closed()) return 0;  // the reader went away: end quietly

    nlohmann::json summary;
    summary["type"] = "summary";
    summary["frames"] = frames;
    summary["processed"] = processed;
    summary["dropped"] = dropped;
    summary["wall_s"] = wall;
    summary["fps"] = Number(wall > 0.0 ? processed / wall : 0.0);
    summary["latency_p50_ms"] = Number(Percentile(latencies, 0.50));
    summary["latency_p99_ms"] = Number(Percentile(latencies, 0.99));
    summary["method"] = method;
    summary["realtime"] = realtime;
    if (g_stop_signal != 0) {
      summary["interrupted"] = g_stop_signal == SIGTERM ? "SIGTERM" : "SIGINT";
    } else {
      summary["interrupted"] = nullptr;
    }
    summary["actions"] = recognizer->actions();
    if (evaluator) {
      const online::AnticipationReport report = evaluator->Finish();
      summary["anticipation"] = nlohmann::json::parse(report.ToJson());
      if (!quiet) std::cerr << report.Report();
    }
    out.Write(summary);
    return 0;
  };
  return RunGuarded("artis_online", [&]() -> int {
    try {
      return body();
    } catch (const std::exception& e) {
      out.Write({{"type", "error"}, {"message", e.what()}});
      if (!overlay_tmp.empty()) {
        std::error_code ignored;
        std::filesystem::remove(overlay_tmp, ignored);
      }
      throw;
    }
  });
}

}  // namespace artis::apps
