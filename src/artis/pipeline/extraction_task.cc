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

std::string ExtractionTaskToJson(const ExtractionTask& task) {
  return json{{"task", task.task},
              {"run", task.run},
              {"video", task.video},
              {"method", task.method},
              {"cache_path", task.cache_path}}
      .dump();
}

ExtractionTask ExtractionTaskFromJson(const std::string& text) {
  try {
    const json j = json::parse(text);
    ExtractionTask task;
    task.task = j.at("task").get<std::string>();
    task.run = j.at("run").get<std::string>();
    task.video = j.at("video").get<std::string>();
    task.method = j.at("method").get<std::string>();
    task.cache_path = j.at("cache_path").get<std::string>();
    return task;
  } catch (const json::exception& e) {
    throw std::invalid_argument("extraction task JSON: " +
                                std::string(e.what()));
  }
}

}  // namespace artis::pipeline
