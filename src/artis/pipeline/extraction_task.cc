#include "artis/pipeline/extraction_task.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "artis/features/feature_cache.h"

namespace artis::pipeline {

using nlohmann::json;

void RunExtractionTask(const ExtractionTask& task,
                       const EvaluateOptions& options) {
  const features::ExtractorOptions ext =
      ExtractorOptionsFor(options, task.method);
  features::FeatureCacheOptions cache;
  cache.cache_dir = CacheDirOf(options);
  cache.video = options.video;
  cache.pipeline = options.pipeline;
  cache.progress = options.progress;
  features::LoadOrExtractFeatures(task.video, ext, cache);
}

// The JSON form is nlohmann's own (de)serialisation of the fields, by name.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(
    ExtractionTask, task, run, video, method, cache_path)

std::string ExtractionTaskToJson(const ExtractionTask& task) {
  return json(task).dump();
}

ExtractionTask ExtractionTaskFromJson(const std::string& text) {
  try {
    return json::parse(text).get<ExtractionTask>();
  } catch (const json::exception& e) {
    throw std::invalid_argument("extraction task JSON: " +
                                std::string(e.what()));
  }
}

}  // namespace artis::pipeline
