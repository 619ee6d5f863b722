#include "artis/io/task_dataset.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "artis/io/video_source.h"
#include "artis/util/check.h"

namespace artis::io {
namespace fs = std::filesystem;

RunLabels TaskDataset::LoadLabels(size_t i, int num_frames) const {
  ARTIS_THROW_CHECK_LT(i, runs.size());
  return ReadRunLabels(runs[i].labels_path, actions, num_frames);
}

TaskDataset LoadTaskDataset(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw IoError("Task folder does not exist: " + dir);
  TaskDataset task;
  task.dir = dir;
  task.name = fs::path(dir).filename().string();
  if (task.name.empty())
    task.name = fs::path(dir).parent_path().filename().string();
  const fs::path actions = fs::path(dir) / "actions.txt";
  if (!fs::exists(actions, ec))
    throw IoError("Task folder " + dir + " has no actions.txt");
  task.actions = ReadActionList(actions.string());

  static const char* kVideoExts[] = {
      ".mp4", ".avi", ".mkv", ".mov", ".webm", ".txt"};
  std::map<std::string, std::string> videos, labels;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path p = entry.path();
    const std::string stem = p.stem().string();
    const std::string ext = p.extension().string();
    if (entry.is_directory()) {
      if (!ListImages(p.string()).empty())
        videos[p.filename().string()] = p.string();
      continue;
    }
    if (ext == ".csv") {
      // <run>.align.csv files are ground-truth alignments, not labels.
      if (fs::path(stem).extension() == ".align") continue;
      labels[stem] = p.string();
    } else if (std::any_of(std::begin(kVideoExts),
                           std::end(kVideoExts),
                           [&](const char* e) { return ext == e; }) &&
               p.filename() != "actions.txt") {
      if (videos.count(stem)) {
        throw IoError("Task folder " + dir + ": run '" + stem +
                      "' has two videos: " + videos[stem] + " and " +
                      p.string());
      }
      videos[stem] = p.string();
    }
  }
  for (const auto& [name, path] : labels) {
    if (!videos.count(name))
      throw IoError("Labels " + path + " have no video " + name +
                    ".mp4|.avi|/");
  }
  for (const auto& [name, path] : videos) {
    if (!labels.count(name))
      throw IoError("Video " + path + " has no labels " + name + ".csv");
    task.runs.push_back({name, path, labels[name]});
  }
  if (task.runs.empty()) throw IoError("Task folder " + dir + " has no runs");
  std::sort(task.runs.begin(),
            task.runs.end(),
            [](const TaskRun& a, const TaskRun& b) {
              return NaturalLess(a.name, b.name);
            });
  return task;
}

std::vector<TaskDataset> LoadDatasets(const std::string& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw IoError("Dataset folder does not exist: " + root);
  if (fs::exists(fs::path(root) / "actions.txt"))
    return {LoadTaskDataset(root)};
  std::vector<std::string> dirs;
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "actions.txt")) {
      dirs.push_back(entry.path().string());
    }
  }
  std::sort(dirs.begin(), dirs.end(), NaturalLess);
  if (dirs.empty())
    throw IoError("No task folders (with actions.txt) in " + root);
  std::vector<TaskDataset> out;
  for (const auto& d : dirs) out.push_back(LoadTaskDataset(d));
  return out;
}

}  // namespace artis::io
