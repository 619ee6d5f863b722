#pragma once

#include <string>
#include <vector>

#include "artis/io/labels.h"

namespace artis::io {

/// One run of a task: a video (file or image folder) and its labels.
struct TaskRun {
  /// Run name: the file stem, e.g. "run01".
  std::string name;
  /// Path of the video file or image folder.
  std::string video;
  /// Path of `<run>.csv`.
  std::string labels_path;
};

/// A task folder: runs `<run>.mp4|.avi|<image dir>`, each with `<run>.csv`,
/// and one `actions.txt` listing the task's actions in reference order.
struct TaskDataset {
  std::string name;
  std::string dir;
  std::vector<std::string> actions;
  /// Runs in natural name order.
  std::vector<TaskRun> runs;

  /// Loads and validates the labels of run `i` (num_frames checks the range
  /// when >= 0).
  RunLabels LoadLabels(size_t i, int num_frames = -1) const;
};

/// Loads a task folder. Throws IoError when actions.txt is missing, a run has
/// no labels, or labels have no video.
TaskDataset LoadTaskDataset(const std::string& dir);

/// Loads every task folder below `root` (sub-folders holding actions.txt), or
/// `root` itself when it is a task folder.
std::vector<TaskDataset> LoadDatasets(const std::string& root);

}  // namespace artis::io
