#include "artis/pipeline/evaluate_options.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "artis/deep/cnn_frame_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/util/check.h"
#include "artis/util/options_changed.h"
#include "artis/util/options_json.h"

namespace artis::pipeline {

bool EvaluationFeatureOptions::Check(std::string* why) const {
  return fhdof.Check(why) && hofmbh.Check(why) && seqslam.Check(why) &&
         cnn.Check(why) && hands.Check(why) && stack.Check(why);
}

bool EvaluateOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(!dataset.empty(), dataset, "must name a dataset folder");
  ARTIS_CHECK_OPTION(!out_dir.empty(), out_dir, "must name an output folder");
  ARTIS_CHECK_OPTION(!methods.empty(), methods.size(), "must be at least 1");
  for (size_t k = 0; k < methods.size(); ++k) {
    const std::string& m = methods[k];
    const std::string field =
        "methods[" + std::to_string(k) + "] = \"" + m + "\" ";
    const bool known =
        m == "fhdof" || m == "seqslam" || m == "tpdf" || m == "track";
    if (!known) {
      return internal::OptionFailed(
          why, field + "is not a method (fhdof, seqslam, tpdf, track)");
    }
    if (std::count(methods.begin(), methods.end(), m) != 1)
      return internal::OptionFailed(why, field + "is listed more than once");
  }
  ARTIS_CHECK_OPTION_GE(figures, -1);
  std::string sub;
  if (!random_baseline.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(random baseline options)");
  }
  if (!calibration.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(calibration options)");
  }
  if (!matcher.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(matcher options)");
  }
  if (!coverage.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(class-coverage options)");
  }
  if (!frames.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(frame-evaluation options)");
  }
  if (!features.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(feature options)");
  }
  if (!video.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(video options)");
  }
  if (!pipeline.Check(&sub)) {
    ARTIS_CHECK_OPTION(false, sub, "(pipeline options)");
  }
  return true;
}

features::ExtractorOptions FeatureExtractorOptions(
    const EvaluationFeatureOptions& features, const std::string& method) {
  features::ExtractorOptions ext;
  ext.method = method;
  ext.fhdof = features.fhdof;
  // The method, or a stack's block, may be a cnn or hands method
  // (registration is idempotent and cheap).
  deep::RegisterCnnFrameFeatures();
  hands::RegisterHandFrameFeatures();
  // The changed fields of the typed options of `m` ({} for a method
  // without typed options here, and for fhdof, which is typed in ext).
  auto changed = [&features](const std::string& m) {
    if (m == "hofmbh") return util::ChangedOptionsJson(features.hofmbh);
    if (m == "seqslam") return util::ChangedOptionsJson(features.seqslam);
    if (m == "cnn") return util::ChangedOptionsJson(features.cnn);
    if (m == "hands") return util::ChangedOptionsJson(features.hands);
    return nlohmann::json::object();
  };
  nlohmann::json j = nlohmann::json::object();
  if (method == "stack") {
    j = util::ChangedOptionsJson(features.stack);
    for (const std::string& block : features.stack.methods) {
      nlohmann::json b = changed(block);
      if (!b.empty()) j[block] = std::move(b);
    }
  } else {
    j = changed(method);
  }
  ext.method_options_json = j.dump();
  return ext;
}

features::ExtractorOptions ExtractorOptionsFor(const EvaluateOptions& options,
                                               const std::string& method) {
  return FeatureExtractorOptions(
      options.features,
      matching::FeatureMethodFor(matching::MatchMethodFromString(method)));
}

std::string CacheDirOf(const EvaluateOptions& options) {
  return options.cache_dir.empty()
             ? (std::filesystem::path(options.out_dir) / "cache").string()
             : options.cache_dir;
}

}  // namespace artis::pipeline
