// EvaluateOptions: pair-mode names, defaults (artis_eval's) and Check()
// naming the bad field and value.
#include "artis/pipeline/evaluate_options.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace artis::pipeline {
namespace {

TEST(PairMode, Names) {
  EXPECT_EQ(PairModeFromString("all"), PairMode::kAll);
  EXPECT_EQ(PairModeFromString("first-as-reference"),
            PairMode::kFirstAsReference);
  EXPECT_EQ(PairModeToString(PairMode::kFirstAsReference),
            "first-as-reference");
  EXPECT_THROW(PairModeFromString("some"), std::invalid_argument);
}

TEST(EvaluateOptions, Check) {
  EvaluateOptions o;
  o.dataset = "d";
  o.out_dir = "o";
  EXPECT_TRUE(o.Check());
  o.methods = {"fhdof", "sift"};
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("methods[1] = \"sift\""), std::string::npos) << why;
  o.methods = {"fhdof", "fhdof"};
  EXPECT_FALSE(o.Check());
  o.methods = {"seqslam"};
  o.figures = -2;
  EXPECT_FALSE(o.Check());
}

TEST(EvaluateOptions, DefaultsAreArtisEvals) {
  const EvaluateOptions o;
  EXPECT_EQ(o.methods, (std::vector<std::string>{"fhdof", "tpdf", "seqslam"}));
  EXPECT_EQ(o.pairs, PairMode::kAll);
  EXPECT_EQ(o.figures, 3);
  EXPECT_TRUE(o.cache_dir.empty());
  EXPECT_TRUE(o.progress);
  EXPECT_FALSE(o.online);
  EXPECT_EQ(CacheDirOf([] {
              EvaluateOptions x;
              x.out_dir = "res";
              return x;
            }()),
            "res/cache");
}

TEST(EvaluateOptions, CheckNamesFieldAndValue) {
  EvaluateOptions o;
  o.dataset = "d";
  o.out_dir = "o";
  o.figures = -5;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("figures"), std::string::npos) << why;
  EXPECT_NE(why.find("-5"), std::string::npos) << why;
  o.figures = 0;
  o.out_dir.clear();
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("out_dir"), std::string::npos) << why;
}

// The typed feature options reach the extractor of each matcher: the
// seqslam descriptor's and the CNN's (tpdf) as their method JSON, FHDOF's as
// ExtractorOptions::fhdof; the video source's Check is part of the whole.
TEST(EvaluateOptions, FeatureOptionsReachTheExtractors) {
  EvaluateOptions o;
  o.features.seqslam.width = 32;
  o.features.cnn.input_width = 160;
  o.features.fhdof.histogram.normalize = true;
  const features::ExtractorOptions s = ExtractorOptionsFor(o, "seqslam");
  EXPECT_EQ(s.method, "seqslam");
  EXPECT_EQ(nlohmann::json::parse(s.method_options_json)["width"], 32);
  const features::ExtractorOptions c = ExtractorOptionsFor(o, "tpdf");
  EXPECT_EQ(c.method, "cnn");
  EXPECT_EQ(nlohmann::json::parse(c.method_options_json)["input_width"], 160);
  EXPECT_TRUE(ExtractorOptionsFor(o, "fhdof").fhdof.histogram.normalize);
  o.dataset = "d";
  o.out_dir = "o";
  EXPECT_TRUE(o.Check());
  o.video.stride = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("stride"), std::string::npos) << why;
}

// The track matcher's stack takes the typed options of its blocks and its
// own methods and weights: as the JSON of the fields that differ from their
// defaults ({} with every default, so the feature cache key stays).
TEST(EvaluateOptions, StackBlocksTakeTheTypedOptions) {
  EvaluateOptions o;
  features::ExtractorOptions t = ExtractorOptionsFor(o, "track");
  EXPECT_EQ(t.method, "stack");
  EXPECT_EQ(t.method_options_json, "{}");
  o.features.hofmbh.histograms.bins = 12;
  o.features.cnn.pool_p = 3.0;
  o.features.seqslam.width = 32;  // not a block of the default stack
  o.features.stack.weights = {2.0, 1.0};
  t = ExtractorOptionsFor(o, "track");
  EXPECT_EQ(nlohmann::json::parse(t.method_options_json),
            nlohmann::json::parse(
                R"({"weights": [2.0, 1.0], "hofmbh": {"bins": 12},
                    "cnn": {"pool_p": 3.0}})"));
  // The stack reads them back into its blocks.
  const features::StackOptions s =
      features::StackOptionsFromJson(t.method_options_json, t);
  ASSERT_EQ(s.blocks.size(), 2u);
  EXPECT_EQ(s.blocks[0].method, "cnn");
  EXPECT_EQ(nlohmann::json::parse(s.blocks[0].method_options_json)["pool_p"],
            3.0);
  EXPECT_EQ(nlohmann::json::parse(s.blocks[1].method_options_json)["bins"], 12);
  // Another method list: the seqslam and hands blocks get theirs.
  o.features.stack.methods = {"seqslam", "hands"};
  o.features.stack.weights.clear();
  o.features.hands.tracker.max_num_hands = 1;
  t = ExtractorOptionsFor(o, "track");
  EXPECT_EQ(nlohmann::json::parse(t.method_options_json),
            nlohmann::json::parse(
                R"({"methods": ["seqslam", "hands"], "seqslam": {"width": 32},
                    "hands": {"max_num_hands": 1}})"));
  // A bad stack is an error of the whole that names the field.
  o.dataset = "d";
  o.out_dir = "o";
  o.features.stack.weights = {1.0};
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("weights"), std::string::npos) << why;
}

}  // namespace
}  // namespace artis::pipeline
