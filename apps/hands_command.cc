// artis_hands SOURCE [--json hands.json] [--sheet sheet.png] [options]
//
// Runs the hand tracker (MediaPipe Hands through cv::dnn, hands/hand_tracker.h)
// on a video and writes the hands of every frame as JSON (crop, 21 landmarks
// in pixels, handedness, presence, track id) and/or a contact sheet of evenly
// spaced frames with the landmarks drawn on them.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "app_util.h"
#include "artis/hands/hand_drawing.h"
#include "artis/hands/hand_tracker.h"
#include "artis/io/video_source.h"
#include "artis/util/check.h"
#include "commands.h"

namespace artis::apps {

int RunHands(int argc, char** argv) {
  return RunGuarded("artis_hands", [&]() -> int {
    CLI::App app{"Track hands (21 landmarks) through a video", "artis_hands"};
    std::string source_spec, json_out, sheet_out;
    int sheet_frames = 6, sheet_cols = 3, max_frames = 0;
    double sheet_width = 0;
    hands::HandTrackerOptions options;
    app.add_option("SOURCE", source_spec, "Video file or image folder")
        ->required();
    app.add_option("--json", json_out, "Write the hands of every frame here");
    app.add_option("--sheet", sheet_out, "Write a contact sheet PNG here");
    app.add_option("--sheet-frames", sheet_frames, "Frames on the sheet")
        ->capture_default_str();
    std::vector<int> sheet_at;
    app.add_option("--sheet-at",
                   sheet_at,
                   "Frame indices on the sheet (instead of evenly spaced)");
    app.add_option("--sheet-cols", sheet_cols, "Columns of the sheet")
        ->capture_default_str();
    app.add_option("--sheet-width",
                   sheet_width,
                   "Width of one sheet tile in pixels (0 = frame width)");
    app.add_option("--max-frames", max_frames, "Stop after N frames (0 = all)");
    app.add_option("--palm-model", options.palm_model)->capture_default_str();
    app.add_option("--landmark-model", options.landmark_model)
        ->capture_default_str();
    app.add_option("--max-hands", options.max_num_hands)->capture_default_str();
    app.add_option("--min-detection", options.min_detection_confidence)
        ->capture_default_str();
    app.add_option("--min-tracking", options.min_tracking_confidence)
        ->capture_default_str();
    app.add_flag(
        "--static", options.static_image_mode, "Palm detection on every frame");
    app.add_option("--threads", options.threads)->capture_default_str();
    bool quiet = false;
    app.add_flag(
        "-q,--quiet",
        quiet,
        "No progress and no informational lines (errors still go to stderr)");
    AddConfigFileOption(&app);
    AddVersionFlag(&app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return ParseErrorExit(app, e);
    }
    ARTIS_THROW_CHECK(sheet_frames >= 1 && sheet_cols >= 1,
                      "--sheet-frames and --sheet-cols must be >= 1");
    hands::HandTracker tracker(options);
    auto source = io::VideoSource::Open(source_spec);
    int total = source->frame_count();
    if (max_frames > 0)
      total = total < 0 ? max_frames : std::min(total, max_frames);
    std::vector<int> picks = sheet_at;
    for (int i = 0; sheet_at.empty() && i < sheet_frames && total > 0; ++i) {
      picks.push_back(static_cast<int>((i + 0.5) * total / sheet_frames));
    }
    nlohmann::json frames = nlohmann::json::array();
    std::vector<cv::Mat> tiles;
    cv::Mat frame;
    int n = 0, with_hands = 0, hand_count = 0;
    while ((max_frames <= 0 || n < max_frames) && source->Read(&frame)) {
      const std::vector<hands::Hand> found = tracker.Track(frame);
      with_hands += found.empty() ? 0 : 1;
      hand_count += static_cast<int>(found.size());
      if (!json_out.empty()) {
        nlohmann::json f = nlohmann::json::array();
        for (const auto& h : found) {
          nlohmann::json lm = nlohmann::json::array();
          for (const auto& p : h.landmarks) lm.push_back({p.x, p.y, p.z});
          f.push_back({{"track_id", h.track_id},
                       {"right", h.right},
                       {"handedness", h.handedness},
                       {"presence", h.presence},
                       {"from_detection", h.from_detection},
                       {"crop",
                        {h.crop.center.x,
                         h.crop.center.y,
                         h.crop.size.width,
                         h.crop.size.height,
                         h.crop.angle}},
                       {"landmarks", lm}});
        }
        frames.push_back(f);
      }
      if (!sheet_out.empty() &&
          std::find(picks.begin(), picks.end(), n) != picks.end()) {
        cv::Mat tile = frame.clone();
        if (tile.channels() == 1) cv::cvtColor(tile, tile, cv::COLOR_GRAY2BGR);
        const double scale = std::max(1.0, tile.cols / 480.0);
        hands::DrawHands(found, &tile, scale);
        cv::putText(tile,
                    "frame " + std::to_string(n),
                    cv::Point(6, 18),
                    cv::FONT_HERSHEY_SIMPLEX,
                    0.5 * scale,
                    cv::Scalar(255, 255, 255),
                    std::max(1, (int)scale),
                    cv::LINE_AA);
        if (sheet_width > 0) {
          cv::resize(
              tile,
              tile,
              cv::Size(static_cast<int>(sheet_width),
                       static_cast<int>(sheet_width * tile.rows / tile.cols)),
              0,
              0,
              cv::INTER_AREA);
        }
        tiles.push_back(tile);
      }
      ++n;
    }
    if (!quiet)
      std::fprintf(stderr,
                   "artis_hands: %d frames, %d with hands, %.2f hands a frame, "
                   "palm detection on %d frames\n",
                   n,
                   with_hands,
                   n > 0 ? 1.0 * hand_count / n : 0.0,
                   tracker.palm_runs());
    if (!json_out.empty()) {
      std::ofstream out(json_out);
      ARTIS_THROW_CHECK(out.good(), "cannot write " << json_out);
      out << nlohmann::json({{"source", source_spec},
                             {"width", source->frame_size().width},
                             {"height", source->frame_size().height},
                             {"frames", frames}})
                 .dump()
          << "\n";
    }
    if (!sheet_out.empty() && !tiles.empty()) {
      const int cols =
          std::min<int>(sheet_cols, static_cast<int>(tiles.size()));
      const int rows = (static_cast<int>(tiles.size()) + cols - 1) / cols;
      const cv::Size ts = tiles[0].size();
      cv::Mat sheet(
          rows * ts.height, cols * ts.width, CV_8UC3, cv::Scalar::all(0));
      for (size_t i = 0; i < tiles.size(); ++i) {
        cv::Mat t = tiles[i];
        if (t.size() != ts) cv::resize(t, t, ts);
        t.copyTo(sheet(cv::Rect(static_cast<int>(i % cols) * ts.width,
                                static_cast<int>(i / cols) * ts.height,
                                ts.width,
                                ts.height)));
      }
      ARTIS_THROW_CHECK(cv::imwrite(sheet_out, sheet),
                        "cannot write " << sheet_out);
    }
    return 0;
  });
}

}  // namespace artis::apps
