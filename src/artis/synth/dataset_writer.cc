#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <utility>

#include "artis/synth/synthetic_task.h"
#include "artis/util/atomic_file.h"
#include "artis/util/check.h"
#include "artis/util/progress.h"
#include "artis/util/types.h"

namespace artis::synth {
namespace fs = std::filesystem;

// ---- dataset
// -----------------------------------------------------------------------

std::string SyntheticDataset::Report() const {
  std::ostringstream out;
  out << "Synthetic task " << dir << ": " << actions.size() << " actions, "
      << runs.size() << " runs\n";
  for (const auto& r : runs) {
    out << "  " << r.name << ": " << r.num_frames << " frames, macro order "
        << r.macro_order << ", person " << r.person_id << ", segments";
    for (const auto& s : r.labels.segments)
      out << " [" << s.action << " " << s.start << "-" << s.end << "]";
    out << "\n";
  }
  return out.str();
}

SyntheticDataset GenerateTaskDataset(const SyntheticTaskOptions& options,
                                     const std::string& out_dir,
                                     bool progress) {
  ThrowIfInvalid(options, "SyntheticTaskOptions");
  const TaskSpec task = GetTaskSpec(options.task);
  const fs::path dir = fs::path(out_dir) / task.name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError("Cannot create task folder " + dir.string() + ": " +
                  ec.message());
  }
  SyntheticDataset ds;
  ds.dir = dir.string();
  ds.actions = task.ActionNames();
  std::string actions_txt =
      "# actions of the synthetic task " + task.name + " in reference order\n";
  for (const auto& a : ds.actions) actions_txt += a + "\n";
  WriteStringAtomically(dir / "actions.txt", actions_txt);
  if (fs::exists(dir / "synth.json")) {
    // A folder this generator wrote before: remove its runs, so that a run
    // left from an earlier, larger --runs does not join the new dataset.
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      const bool run_file = n.size() > 5 && n.compare(0, 3, "run") == 0 &&
                            std::isdigit(static_cast<unsigned char>(n[3])) &&
                            (n.find(".mp4") != std::string::npos ||
                             n.find(".avi") != std::string::npos ||
                             n.find(".csv") != std::string::npos);
      if (run_file && e.is_regular_file()) fs::remove(e.path(), ec);
    }
  }

  std::vector<SyntheticRunPlan> plans;
  int64_t total = 0;
  for (int r = 0; r < options.runs; ++r) {
    plans.push_back(PlanRun(options, r));
    total += plans.back().num_frames;
  }
  const bool avi = options.codec == "MJPG" || options.codec == "XVID" ||
                   options.codec == "mjpg";
  const std::string ext = avi ? ".avi" : ".mp4";
  const int fourcc = cv::VideoWriter::fourcc(
      options.codec[0], options.codec[1], options.codec[2], options.codec[3]);
  Progress bar("artis_synth " + task.name, total, progress);
  int64_t done = 0;
  nlohmann::json meta;
  meta["task"] = task.name;
  meta["description"] = task.description;
  meta["seed"] = options.seed;
  meta["width"] = options.width;
  meta["height"] = options.height;
  meta["fps"] = options.fps;
  meta["codec"] = options.codec;
  meta["actions"] = ds.actions;
  for (const auto& plan : plans) {
    SyntheticTaskRenderer renderer(options, plan);
    SyntheticRunOutput out;
    out.name = plan.name;
    out.video = (dir / (plan.name + ext)).string();
    out.labels_path = (dir / (plan.name + ".csv")).string();
    out.align_path = (dir / (plan.name + ".align.csv")).string();
    out.num_frames = plan.num_frames;
    out.macro_order = plan.macro_order;
    out.person_id = plan.person_id;
    WriteFileAtomically(out.video, [&](const fs::path& tmp) {
      // FFmpeg picks the container from the extension: write tmp + ext, then
      // move it onto `tmp` (which WriteFileAtomically renames onto the target).
      const fs::path tmp_video = tmp.string() + ext;
      // Removed on SIGINT/SIGTERM too (and by the stale sweep after a kill).
      ScopedTemporaryFile video_guard(tmp_video);
      try {
        cv::VideoWriter writer(tmp_video.string(),
                               cv::CAP_FFMPEG,
                               fourcc,
                               options.fps,
                               cv::Size(options.width, options.height),
                               true);
        if (!writer.isOpened()) {
          throw IoError("Cannot open a video writer for " + out.video +
                        " (codec " + options.codec + ")");
        }
        cv::Mat frame;
        for (int f = 0; f < plan.num_frames; ++f) {
          renderer.RenderFrame(f, &frame);
          writer.write(frame);
          bar.Update(++done);
        }
        writer.release();
        if (options.verify) {
          cv::VideoCapture cap(tmp_video.string(), cv::CAP_FFMPEG);
          int n = 0;
          while (cap.isOpened() && cap.grab()) ++n;
          if (n != plan.num_frames) {
            throw IoError("Written video " + out.video + " reads back " +
                          std::to_string(n) + " frames, expected " +
                          std::to_string(plan.num_frames));
          }
        }
        std::error_code rec;
        fs::rename(tmp_video, tmp, rec);
        if (rec)
          throw IoError("Cannot move " + tmp_video.string() + " to " +
                        tmp.string());
      } catch (...) {
        std::error_code rec;
        fs::remove(tmp_video, rec);
        throw;
      }
    });
    out.labels = plan.Labels(ds.actions);
    out.labels.path = out.labels_path;
    io::WriteRunLabels(out.labels_path, out.labels);
    out.alignment = GroundTruthAlignment(plan, plans[0]);
    std::string align = "frame,ref_frame\n";
    for (int f = 0; f < plan.num_frames; ++f) {
      align +=
          std::to_string(f) + "," + std::to_string(out.alignment[f]) + "\n";
    }
    WriteStringAtomically(out.align_path, align);

    nlohmann::json jr;
    jr["name"] = plan.name;
    jr["frames"] = plan.num_frames;
    jr["macro_order"] = plan.macro_order;
    jr["person"] = plan.person_id;
    jr["speed"] = plan.person.speed;
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : plan.steps) {
      steps.push_back({{"step", task.steps[s.step].label},
                       {"action", ds.actions[s.action]},
                       {"start", s.start},
                       {"end", s.end},
                       {"warp", s.warp}});
    }
    jr["steps"] = steps;
    meta["runs"].push_back(jr);
    ds.runs.push_back(std::move(out));
  }
  bar.Finish();
  WriteStringAtomically(dir / "synth.json", meta.dump(2) + "\n");
  return ds;
}

}  // namespace artis::synth
