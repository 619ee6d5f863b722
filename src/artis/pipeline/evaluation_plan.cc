#include "artis/pipeline/evaluation_plan.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "artis/features/feature_cache.h"
#include "artis/matching/matcher_options_json.h"
#include "artis/pipeline/alignment.h"
#include "artis/pipeline/pair_result.h"
#include "artis/util/atomic_file.h"
#include "artis/util/check.h"

namespace artis::pipeline {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

uint64_t Fnv1a(const std::string& text, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string Hex(uint64_t v) {
  char buf[17];
  std::snprintf(
      buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string FileText(const std::string& path) {
  return fs::exists(path) ? ReadFileToString(path) : std::string();
}

// The per-method part of the matcher options (what a pair depends on).
std::string MatcherKeyJson(matching::MatcherOptions options,
                           const std::string& method) {
  options.method = matching::MatchMethodFromString(method);
  const json all = json::parse(matching::MatcherOptionsToJson(options, -1));
  return json{{"method", method}, {method, all.at(method)}}.dump();
}

std::string CoverageKeyJson(const eval::ClassCoverageOptions& c,
                            const eval::FrameEvaluationOptions& f) {
  return json{{"area_mode", eval::AreaModeName(c.area_mode)},
              {"fixed_threshold", c.fixed_threshold},
              {"sweep", c.sweep_thresholds},
              {"count_unmatchable_frames", f.count_unmatchable_frames},
              {"frame_tolerance", f.frame_tolerance}}
      .dump();
}

}  // namespace

std::vector<std::pair<int, int>> PairsOf(int runs, PairMode mode) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < runs; ++i) {
    for (int j = 0; j < runs; ++j) {
      if (i == j) continue;
      if (mode == PairMode::kFirstAsReference && i != 0) continue;
      pairs.emplace_back(i, j);
    }
  }
  return pairs;
}

EvaluationPlan MakeEvaluationPlan(const EvaluateOptions& options) {
  ThrowIfInvalid(options, "EvaluateOptions");
  EvaluationPlan plan;
  plan.tasks = io::LoadDatasets(options.dataset);
  fs::create_directories(options.out_dir);

  // Frame-feature options per method.
  std::map<std::string, features::ExtractorOptions> extractors;
  for (const auto& m : options.methods) {
    const features::ExtractorOptions ext = ExtractorOptionsFor(options, m);
    // Fail early on bad options (and unknown methods) before any work.
    features::FrameFeatureExtractor::Create(ext);
    extractors[m] = ext;
  }
  features::FeatureCacheOptions cache;
  cache.cache_dir = CacheDirOf(options);
  cache.video = options.video;
  cache.pipeline = options.pipeline;
  const std::string coverage_key =
      CoverageKeyJson(options.coverage, options.frames);

  std::set<std::string> extracted;
  for (const io::TaskDataset& task : plan.tasks) {
    const int n = static_cast<int>(task.runs.size());
    ARTIS_THROW_CHECK(n >= 2,
                      "task " << task.dir << " has " << n
                              << " run(s); at least 2 are needed");
    const auto pairs = PairsOf(n, options.pairs);
    std::vector<std::string> align_path(n), run_key(n);
    bool has_alignment = false;
    for (int i = 0; i < n; ++i) {
      task.LoadLabels(i);  // Bad labels fail before any work.
      const std::string path =
          (fs::path(task.dir) / (task.runs[i].name + ".align.csv")).string();
      if (fs::exists(path)) {
        ReadAlignmentFile(path);  // Likewise.
        align_path[i] = path;
        if (i > 0) has_alignment = true;
      }
      run_key[i] = FileText(task.runs[i].labels_path) + "\n" + FileText(path);
    }
    for (const std::string& method : options.methods) {
      const features::ExtractorOptions& ext = extractors.at(method);
      const std::string matcher_key = MatcherKeyJson(options.matcher, method);
      const bool lagged = options.online &&
                          matching::MatchMethodFromString(method) ==
                              matching::MatchMethod::kTrack &&
                          options.matcher.track.fixed_lag > 0;
      const fs::path dir = fs::path(options.out_dir) / task.name / method;
      fs::create_directories(dir);
      std::vector<std::string> cache_path(n);
      for (int i = 0; i < n; ++i)
        cache_path[i] =
            features::FeatureCachePath(task.runs[i].video, ext, cache);
      for (size_t p = 0; p < pairs.size(); ++p) {
        const auto [i, j] = pairs[p];
        PairTask t;
        t.task = task;
        t.reference = i;
        t.observation = j;
        t.pair_index = static_cast<int>(p);
        t.method = method;
        t.ref_cache_path = cache_path[i];
        t.obs_cache_path = cache_path[j];
        t.ref_align_path = align_path[i];
        t.obs_align_path = align_path[j];
        t.task_has_alignment = has_alignment;
        const std::string stem = task.runs[i].name + "__" + task.runs[j].name;
        t.json_path = (dir / (stem + ".json")).string();
        t.png_path = (dir / (stem + ".png")).string();
        t.figure = options.figures < 0 || static_cast<int>(p) < options.figures;
        t.key = Hex(Fnv1a(
            std::to_string(kPairFormat) + "\n" + cache_path[i] + "\n" +
            cache_path[j] + "\n" + matcher_key + "\n" + coverage_key + "\n" +
            run_key[i] + "\n" + run_key[j] + "\n" + std::to_string(i == 0) +
            std::to_string(j == 0) + (options.online ? "\nonline" : "") +
            // The fixed-lag metrics (pair_task.cc; a stored pair of before
            // has none, or the calibration of lagged_probability): only
            // lagged runs change key, the others are reused.
            (lagged ? "\nfixed_lag\nlagged_confidence" : "")));
        PairResult stored;
        if (fs::exists(t.json_path) &&
            PairResultFromJson(ReadFileToString(t.json_path), t.key, &stored)) {
          ++plan.pairs_stored;
        } else {
          for (const int r : {i, j}) {
            if (!extracted.insert(cache_path[r]).second) continue;
            ExtractionTask e;
            e.task = task.name;
            e.run = task.runs[r].name;
            e.video = task.runs[r].video;
            e.method = method;
            e.cache_path = cache_path[r];
            plan.extractions.push_back(e);
          }
        }
        plan.pairs.push_back(std::move(t));
      }
    }
  }
  return plan;
}

}  // namespace artis::pipeline
