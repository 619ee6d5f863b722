// Every options struct described once (util/options_visit.h): each leaf of
// every struct round-trips through the app flags, JSON and YAML (a config
// file read by the apps) with the same dotted name and the struct's default.

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "app_util.h"
#include "artis/deep/cnn_features.h"
#include "artis/features/extractor.h"
#include "artis/features/hofmbh_features.h"
#include "artis/features/motion_histograms.h"
#include "artis/hands/hand_crop_features.h"
#include "artis/hands/hand_motion_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/hands/palm_decoding.h"
#include "artis/matching/matcher.h"
#include "artis/online/online_recognizer.h"
#include "artis/pipeline/evaluate_options.h"
#include "artis/util/options_cli.h"
#include "artis/util/options_json.h"
#include "artis/util/options_yaml.h"
#include "feature_flags.h"
#include "matcher_flags.h"
#include "test_util/test_util.h"

namespace artis {
namespace {

using nlohmann::json;
using util::OptionKind;

// A value of `leaf` that differs from `def` (its default).
template <class T>
json Changed(const util::OptionLeaf<T>& leaf, const json& def) {
  switch (leaf.kind) {
    case OptionKind::kBool:
      return !def.get<bool>();
    case OptionKind::kInt:
      return def.get<int>() + 3;
    case OptionKind::kFloat: {
      if (def.is_string()) return 2.5;
      const double d = def.get<double>();
      return d * 2 + 0.5 != d ? d * 2 + 0.5 : d + 1;  // (-0.5 * 2 + 0.5)
    }
    case OptionKind::kString:
      return def.get<std::string>() + "x";
    case OptionKind::kEnum:
      for (const auto& c : leaf.choices)
        if (c != def.get<std::string>()) return c;
      return def;
    case OptionKind::kIntList:
      return def.empty() ? json({4, 5}) : json(std::vector<int>(def.size(), 7));
    case OptionKind::kFloatList:
      return json(std::vector<double>(std::max<size_t>(def.size(), 1), 0.125));
    case OptionKind::kStringList:
      return json({"a", "b"});
  }
  return def;
}

// Writes `text` to a file in the test's temporary folder.
std::string WriteFile(const std::string& name, const std::string& text) {
  // One fresh folder per process: a fixed /tmp name was shared by every
  // checkout's concurrent run of this test.
  static const std::filesystem::path dir = artis::test::TempDir();
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// {"a": {"b": v}} for path "a.b".
json Nest(const std::string& path, const json& v) {
  json j;
  std::string pointer = "/" + path;
  for (char& c : pointer) c = c == '.' ? '/' : c;
  j[json::json_pointer(pointer)] = v;
  return j;
}

// One leaf through generic JSON, YAML and flags of T; returns the number of
// leaves checked.
template <class T>
int CheckStruct(const std::string& prefix) {
  const T defaults;
  std::set<std::string> paths;
  int n = 0;
  for (const auto& leaf : util::OptionLeaves<T>()) {
    SCOPED_TRACE(prefix + leaf.path);
    EXPECT_TRUE(paths.insert(leaf.path).second) << "duplicate name";
    EXPECT_FALSE(leaf.doc.empty());
    const json def = leaf.get(defaults);
    const json value = Changed(leaf, def);
    if (value == def) {
      ADD_FAILURE() << "no second value to try";
      continue;
    }
    // JSON, nested and dotted.
    T a;
    util::ApplyOptionsJson(Nest(leaf.path, value), &a, "test");
    const json got = leaf.get(a);
    EXPECT_NE(got, def) << "JSON did not change the field";
    T a2;
    util::ApplyOptionsJson(json{{leaf.path, value}}, &a2, "test");
    EXPECT_EQ(leaf.get(a2), got);
    // YAML (text scalars typed by the field).
    T y;
    // (A string in YAML's double quotes, which are JSON's.)
    const std::string yaml_value = leaf.kind == OptionKind::kString
                                       ? value.dump()
                                       : util::OptionJsonToText(value);
    util::ApplyOptionsYaml(leaf.path + ": " + yaml_value + "\n", &y, "test");
    EXPECT_EQ(leaf.get(y), got) << "YAML";
    // Flags: the name, the default in --help, the parsed value.
    T c;
    CLI::App app;
    const auto flags = util::AddOptionFlags(&app, &c, prefix, "test");
    const std::string name = "--" + prefix + leaf.path;
    CLI::Option* opt = app.get_option_no_throw(name);
    if (opt == nullptr) {
      ADD_FAILURE() << "no flag " << name;
      continue;
    }
    EXPECT_EQ(opt->get_default_str(), util::OptionJsonToText(def));
    app.parse(std::vector<std::string>{util::OptionJsonToText(value), name});
    EXPECT_EQ(leaf.get(c), got) << "flag";
    EXPECT_EQ(util::GivenOptionsJson(flags, c), json({{leaf.path, got}}));
    // Every other field keeps its default.
    for (const auto& other : util::OptionLeaves<T>()) {
      if (other.path != leaf.path) {
        EXPECT_EQ(other.get(c), other.get(defaults)) << other.path;
      }
    }
    ++n;
  }
  // The whole struct: JSON and YAML write what they read.
  T j;
  util::ApplyOptionsJson(util::OptionsToJson(defaults), &j, "test");
  EXPECT_EQ(util::OptionsToJson(j), util::OptionsToJson(defaults));
  T yy;
  util::ApplyOptionsYaml(util::OptionsToYaml(defaults), &yy, "test");
  EXPECT_EQ(util::OptionsToJson(yy), util::OptionsToJson(defaults));
  return n;
}

TEST(Options, EveryFieldRoundTripsThroughJsonYamlAndFlags) {
  EXPECT_GT(CheckStruct<matching::MatcherOptions>(""), 90);
  EXPECT_EQ(CheckStruct<features::FhdofOptions>("features.fhdof."), 27);
  EXPECT_EQ(CheckStruct<features::HofMbhOptions>("features.hofmbh."), 22);
  EXPECT_EQ(
      CheckStruct<features::SeqslamDescriptorOptions>("features.seqslam."), 7);
  EXPECT_EQ(CheckStruct<tracking::StepTrackerOptions>("track."), 47);
  EXPECT_EQ(CheckStruct<deep::CnnFeatureOptions>("features.cnn."), 23);
  EXPECT_GT(CheckStruct<online::OnlineRecognizerOptions>("online."), 150);
  // The tracker's 15 fields (MediaPipe's constants included) + 1 pose + the
  // frame stride.
  EXPECT_EQ(CheckStruct<hands::HandFeatureOptions>("features.hands."), 17);
  EXPECT_EQ(CheckStruct<hands::HandTrackerOptions>("tracker."), 15);
  // cnn_hands: the tracker's 15, the CNN's 23 under "cnn", 9 of its own.
  EXPECT_EQ(CheckStruct<hands::HandCropOptions>("cnn_hands."), 15 + 23 + 9);
  // hofmbh_hands: the tracker's 15, hofmbh's 22, 2 of its own.
  EXPECT_EQ(CheckStruct<hands::HandMotionOptions>("hofmbh_hands."),
            15 + 22 + 2);
  EXPECT_EQ(CheckStruct<hands::SsdAnchorOptions>("anchors."), 8);
  EXPECT_EQ(CheckStruct<hands::PalmDecodingOptions>("palm."), 9);
  EXPECT_EQ(CheckStruct<io::VideoSourceOptions>("video."), 7);
  EXPECT_EQ(CheckStruct<features::PipelineOptions>("pipeline."), 2);
  EXPECT_EQ(CheckStruct<features::StackOptions>("features.stack."), 2);
  EXPECT_EQ(CheckStruct<eval::ClassCoverageOptions>("eval.coverage."), 3);
  EXPECT_EQ(CheckStruct<eval::FrameEvaluationOptions>("eval.frames."), 2);
  EXPECT_EQ(CheckStruct<eval::RandomBaselineOptions>("eval.random_baseline."),
            2);
  EXPECT_EQ(CheckStruct<eval::CalibrationOptions>("eval.calibration."), 2);
  EXPECT_EQ(CheckStruct<pipeline::EvaluationFeatureOptions>("features."),
            27 + 22 + 7 + 23 + 17 + 2);
  // 8 own fields, 9 of the evaluation, 7 video, 2 pipeline, the features
  // (27 fhdof + 22 hofmbh + 7 seqslam + 23 cnn + 17 hands + 2 stack) and the
  // matcher's.
  const int eval_fields = CheckStruct<pipeline::EvaluateOptions>("eval.");
  EXPECT_EQ(eval_fields,
            8 + 9 + 7 + 2 + 27 + 22 + 7 + 23 + 17 + 2 +
                static_cast<int>(
                    util::OptionLeaves<matching::MatcherOptions>().size()));
}

// The --eval.* flags of artis_eval: the evaluation's own leaves (not the
// features, video, pipeline and matcher, which have their own flags), and
// the short names of earlier versions as other names of the same flag.
TEST(Options, EvalFlagsAndTheirOtherNames) {
  pipeline::EvaluateOptions o;
  CLI::App app;
  const auto flags = util::AddOptionFlags(
      &app,
      &o,
      "eval.",
      "test",
      {"dataset", "features.", "video.", "pipeline.", "matcher."},
      {{"out_dir", "--out,-o"},
       {"coverage.fixed_threshold", "--fixed-threshold"}});
  EXPECT_EQ(flags.size(), 7u + 9u);
  EXPECT_EQ(app.get_option_no_throw("--eval.dataset"), nullptr);
  EXPECT_EQ(app.get_option_no_throw("--eval.video.stride"), nullptr);
  app.parse(std::vector<std::string>{"0.25",
                                     "--fixed-threshold",
                                     "segment-pairs",
                                     "--eval.coverage.area_mode",
                                     "x",
                                     "-o",
                                     "fhdof,track",
                                     "--eval.methods"});
  EXPECT_EQ(o.coverage.fixed_threshold, 0.25);
  EXPECT_EQ(o.coverage.area_mode, eval::AreaMode::kSegmentPairs);
  EXPECT_EQ(o.out_dir, "x");
  EXPECT_EQ(o.methods, (std::vector<std::string>{"fhdof", "track"}));
  // A bad enum name: the flag, the value and the nearest name.
  pipeline::EvaluateOptions p;
  CLI::App bad;
  util::AddOptionFlags(&bad, &p, "eval.", "test");
  try {
    bad.parse(std::vector<std::string>{"first-as-ref", "--eval.pairs"});
    ADD_FAILURE() << "no error";
  } catch (const CLI::ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--eval.pairs"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'first-as-reference'"), std::string::npos)
        << what;
  }
}

// The feature-file `options` attribute is the description's JSON: the same
// keys and defaults.
TEST(Options, FeatureFileOptionsAreTheDescription) {
  features::ExtractorOptions o;
  auto fhdof = features::FrameFeatureExtractor::Create(o);
  EXPECT_EQ(json::parse(fhdof->OptionsJson()),
            util::OptionsToJson(features::FhdofOptions()));
  o.method = "hofmbh";
  auto hofmbh = features::FrameFeatureExtractor::Create(o);
  EXPECT_EQ(json::parse(hofmbh->OptionsJson()),
            util::OptionsToJson(features::HofMbhOptions()));
  // (The "hands" extractor loads its models: its JSON is checked by name.)
  EXPECT_EQ(json::parse(hands::HandOptionsToJson(hands::HandFeatureOptions())),
            util::OptionsToJson(hands::HandFeatureOptions()));
  o.method = "seqslam";
  auto seqslam = features::FrameFeatureExtractor::Create(o);
  EXPECT_EQ(json::parse(seqslam->OptionsJson()),
            util::OptionsToJson(features::SeqslamDescriptorOptions()));
}

// The apps' own flags and config files: every matcher and feature option by
// the same name on the command line and in a YAML --config.
struct AppFlags {
  CLI::App app;
  apps::FeatureFlags features;
  apps::MatcherFlags matcher;
  AppFlags() {
    features.Add(&app);
    matcher.Add(&app);
    apps::AddConfigFileOption(&app);
  }
};

TEST(Options, AppFlagsAndYamlConfigAgree) {
  int n = 0;
  for (const auto& leaf : util::OptionLeaves<matching::MatcherOptions>()) {
    if (leaf.path == "method") continue;
    SCOPED_TRACE(leaf.path);
    const json value = Changed(leaf, leaf.get(matching::MatcherOptions()));
    const std::string text = util::OptionJsonToText(value);
    AppFlags flag;
    flag.app.parse(std::vector<std::string>{text, "--" + leaf.path});
    flag.matcher.Apply();
    AppFlags yaml;
    const std::string file =
        WriteFile("m.yaml", leaf.path + ": " + text + "\n");
    yaml.app.parse(std::vector<std::string>{file, "--config"});
    yaml.matcher.Apply();
    EXPECT_EQ(leaf.get(flag.matcher.options), leaf.get(yaml.matcher.options));
    EXPECT_NE(leaf.get(flag.matcher.options),
              leaf.get(matching::MatcherOptions()));
    ++n;
  }
  EXPECT_GT(n, 90);
  for (const auto& leaf : util::OptionLeaves<features::HofMbhOptions>()) {
    SCOPED_TRACE(leaf.path);
    const json value = Changed(leaf, leaf.get(features::HofMbhOptions()));
    const std::string text = util::OptionJsonToText(value);
    AppFlags flag;
    flag.features.options.method = "hofmbh";
    flag.app.parse(
        std::vector<std::string>{text, "--features.hofmbh." + leaf.path});
    flag.features.Apply();
    // Nested YAML: features: {hofmbh: {bins: 12}}.
    AppFlags yaml;
    yaml.features.options.method = "hofmbh";
    const std::string file = WriteFile(
        "h.yaml",
        "features:\n  hofmbh:\n    " + leaf.path + ": " + text + "\n");
    yaml.app.parse(std::vector<std::string>{file, "--config"});
    yaml.features.Apply();
    // (Read without Check(): a changed value may be out of range.)
    features::HofMbhOptions a, b;
    util::ApplyOptionsJsonText(
        flag.features.options.method_options_json, &a, "flags");
    util::ApplyOptionsJsonText(
        yaml.features.options.method_options_json, &b, "yaml");
    EXPECT_EQ(leaf.get(a), leaf.get(b));
    EXPECT_NE(leaf.get(a), leaf.get(features::HofMbhOptions()));
  }
}

// The stack's methods and weights by their new and their old names, and the
// video source's.
TEST(Options, StackAndVideoFlags) {
  AppFlags a;
  a.features.options.method = "stack";
  a.app.parse(std::vector<std::string>{"2,1",
                                       "--features.stack.weights",
                                       "fhdof,hofmbh",
                                       "--stack-methods",
                                       "4",
                                       "--start-frame",
                                       "3",
                                       "--video.stride"});
  a.features.Apply();
  const json j = json::parse(a.features.options.method_options_json);
  EXPECT_EQ(j["methods"], json({"fhdof", "hofmbh"}));
  EXPECT_EQ(j["weights"], json({2.0, 1.0}));
  EXPECT_EQ(a.features.source.start_frame, 4);
  EXPECT_EQ(a.features.source.stride, 3);
  // artis_eval's typed feature options (its stack blocks' source).
  EXPECT_EQ(a.features.Typed().stack.weights, (std::vector<double>{2.0, 1.0}));
  EXPECT_EQ(a.features.Typed().stack.methods,
            (std::vector<std::string>{"fhdof", "hofmbh"}));
  auto stack = features::FrameFeatureExtractor::Create(a.features.options);
  EXPECT_EQ(json::parse(stack->OptionsJson())["weights"], json({2.0, 1.0}));
  // A misspelt key of the stack's JSON: the key and the nearest one.
  features::ExtractorOptions bad;
  bad.method = "stack";
  bad.method_options_json = R"({"methds": ["fhdof"]})";
  try {
    features::FrameFeatureExtractor::Create(bad);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'methods'"),
              std::string::npos)
        << e.what();
  }
}

std::string ConfigError(const std::string& name, const std::string& text) {
  AppFlags f;
  const std::string file = WriteFile(name, text);
  try {
    f.app.parse(std::vector<std::string>{file, "--config"});
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(Options, ConfigErrorsNameFileKeyAndNearestKey) {
  std::string e = ConfigError("typo.yaml", "fhdof:\n  search:\n    dss: 3\n");
  EXPECT_NE(e.find("typo.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'fhdof.search.dss'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'fhdof.search.ds'"), std::string::npos) << e;
  e = ConfigError("type.json", R"({"fhdof": {"search": {"ds": "many"}}})");
  EXPECT_NE(e.find("type.json"), std::string::npos) << e;
  EXPECT_NE(e.find("fhdof.search.ds"), std::string::npos) << e;
  EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
  e = ConfigError("enum.yaml", "features.fhdof.flow: disk\n");
  EXPECT_NE(e.find("enum.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'dis'"), std::string::npos) << e;
  e = ConfigError("video.yaml", "video:\n  strid: 2\n");
  EXPECT_NE(e.find("video.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'video.stride'"), std::string::npos) << e;
  e = ConfigError("queue.json", R"({"pipeline": {"queue_size": "deep"}})");
  EXPECT_NE(e.find("queue.json"), std::string::npos) << e;
  EXPECT_NE(e.find("pipeline.queue_size"), std::string::npos) << e;
  EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
  e = ConfigError("syntax.yaml", "fhdof: [unclosed\n");
  EXPECT_NE(e.find("syntax.yaml"), std::string::npos) << e;
  EXPECT_EQ(ConfigError("ok.yaml", "fhdof.search.ds: 12\n"), "");
}

TEST(Options, PrintConfigReproducesTheRun) {
  AppFlags a;
  a.app.parse(std::vector<std::string>{"3",
                                       "--features.hofmbh.bins",
                                       "square_causal",
                                       "--fhdof.enhancement.mode",
                                       "14",
                                       "--fhdof.search.ds"});
  a.matcher.Apply();
  const std::string config = a.app.config_to_str(true, false);
  AppFlags b;
  b.app.parse(
      std::vector<std::string>{WriteFile("printed.json", config), "--config"});
  b.matcher.Apply();
  EXPECT_EQ(matching::MatcherOptionsToJson(b.matcher.options),
            matching::MatcherOptionsToJson(a.matcher.options));
  EXPECT_EQ(b.matcher.options.fhdof.search.ds, 14);
  EXPECT_EQ(b.features.hofmbh.histograms.bins, 3);
}

}  // namespace
}  // namespace artis
