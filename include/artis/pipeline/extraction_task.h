#pragma once

// One feature extraction of the evaluation plan: the features of one run for
// one method, extracted into the feature cache (features/feature_cache.h).
// Independent of every other task; explicit input (the video, the method and
// the EvaluateOptions) and output (the cache file).

#include <string>

#include "artis/pipeline/evaluate_options.h"

namespace artis::pipeline {

struct ExtractionTask {
  /// Task and run (for messages).
  std::string task;
  std::string run;
  /// The run's video (file, image folder or clip list).
  std::string video;
  /// The matcher whose features these are (ExtractorOptionsFor).
  std::string method;
  /// Where the features go (features::FeatureCachePath).
  std::string cache_path;
};

/// Extracts the task's features into the cache (nothing when they are
/// there). Throws what features::LoadOrExtractFeatures throws.
void RunExtractionTask(const ExtractionTask& task,
                       const EvaluateOptions& options);

/// JSON form of a task (to send it to another process) and back; FromJson
/// throws std::invalid_argument on a malformed text.
std::string ExtractionTaskToJson(const ExtractionTask& task);
ExtractionTask ExtractionTaskFromJson(const std::string& text);

}  // namespace artis::pipeline
