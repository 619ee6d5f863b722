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

}  // namespace
}  // namespace artis::pipeline
