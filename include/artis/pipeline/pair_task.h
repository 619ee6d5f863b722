#pragma once

// One pair of the evaluation plan: match the observation run against the
// reference run with one method, score it (ScorePair), optionally run it
// through the on-line recognizer, draw its match plot and store its result
// (OUT/<task>/<method>/<ref>__<obs>.json, .png). Independent of every other
// pair; reads the features its extraction tasks cached (or extracts them).

#include <string>

#include "artis/io/task_dataset.h"
#include "artis/pipeline/evaluate_options.h"
#include "artis/pipeline/pair_result.h"

namespace artis::pipeline {

struct PairTask {
  /// The task folder (runs, labels, actions).
  io::TaskDataset task;
  /// Reference and observation: indices into task.runs.
  int reference = 0;
  int observation = 1;
  /// Position of the pair in the task's pair order.
  int pair_index = 0;
  std::string method;
  /// Feature cache files of both runs.
  std::string ref_cache_path, obs_cache_path;
  /// True-alignment files (<run>.align.csv); empty when absent.
  std::string ref_align_path, obs_align_path;
  /// Whether any run but run 0 of the task has an alignment file.
  bool task_has_alignment = false;
  /// The stored result and the match plot.
  std::string json_path;
  std::string png_path;
  bool figure = false;
  /// Everything the result depends on, hashed: a stored result with this
  /// key is reused.
  std::string key;
};

/// Runs the pair: reads the stored result when its key matches (drawing the
/// plot if it is wanted and missing), else computes, draws and stores it.
/// Throws IoError on unreadable inputs or unwritable outputs,
/// std::invalid_argument on bad labels.
PairResult RunPairTask(const PairTask& task, const EvaluateOptions& options);

/// JSON form of a task (to send it to another process) and back; FromJson
/// throws std::invalid_argument on a malformed text.
std::string PairTaskToJson(const PairTask& task);
PairTask PairTaskFromJson(const std::string& text);

}  // namespace artis::pipeline
