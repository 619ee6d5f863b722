#include "artis/matching/matcher_options_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace artis::matching {
namespace {

TEST(MatcherOptionsJson, RoundTripsEveryOption) {
  MatcherOptions a;
  a.method = MatchMethod::kTpdf;
  a.fhdof.search.ds = 14;
  a.fhdof.enhancement.mode = similarity::ContrastMode::kSquareCausal;
  a.seqslam.difference.metric = similarity::DifferenceMetric::kSsd;
  a.tpdf.pooling.window = 17;
  a.tpdf.pooling.solver = deep::RankPoolingSolver::kApproximate;
  a.tpdf.similarity.k = 0.25;
  a.tpdf.anchor = PooledFrameAnchor::kEnd;
  const std::string text = MatcherOptionsToJson(a);
  MatcherOptions b;
  ApplyMatcherOptionsJson(text, &b);
  EXPECT_EQ(MatcherOptionsToJson(b), text);
  EXPECT_EQ(b.method, MatchMethod::kTpdf);
  EXPECT_EQ(b.fhdof.search.ds, 14);
  EXPECT_EQ(b.tpdf.pooling.window, 17);
  EXPECT_EQ(b.tpdf.anchor, PooledFrameAnchor::kEnd);
  // -inf survives as a string.
  EXPECT_TRUE(std::isinf(b.tpdf.similarity.below_threshold_value));
  EXPECT_NE(text.find("\"-inf\""), std::string::npos);
}

TEST(MatcherOptionsJson, PartialAndDottedKeys) {
  MatcherOptions o;
  ApplyMatcherOptionsJson(
      R"({"fhdof": {"search": {"ds": 20}}, "tpdf.pooling.C": 10})", &o);
  EXPECT_EQ(o.fhdof.search.ds, 20);
  EXPECT_EQ(o.tpdf.pooling.C, 10.0);
  EXPECT_EQ(o.fhdof.search.vmin, 0.8);  // untouched
}

void ExpectError(const std::string& json, const std::string& fragment) {
  MatcherOptions o;
  const std::string before = MatcherOptionsToJson(o);
  try {
    ApplyMatcherOptionsJson(json, &o);
    FAIL() << json;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(MatcherOptionsToJson(o), before)
      << "options changed by a failed apply";
}

TEST(MatcherOptionsJson, ErrorsNameTheKey) {
  ExpectError(R"({"fhdof": {"search": {"dss": 3}}})", "fhdof.search.dss");
  ExpectError(R"({"fhdof": {"search": {"ds": 2.5}}})", "fhdof.search.ds = 2.5");
  ExpectError(R"({"fhdof": {"enhancement": {"mode": "round"}}})",
              "square|square_causal");
  ExpectError(R"({"method": "sift"})", "fhdof|seqslam|tpdf");
  ExpectError(R"({"tpdf": 3})", "tpdf");
  ExpectError(R"({"fhdof": {"search": {"ds": 12}, "x": 1}})", "fhdof.x");
  ExpectError("{not json", "not valid JSON");
}

TEST(MatcherOptionsJson, DescribeAndSetFromText) {
  MatcherOptions o;
  const auto info = DescribeMatcherOptions(o);
  std::set<std::string> paths;
  for (const auto& i : info) {
    paths.insert(i.path);
    EXPECT_FALSE(i.help.empty()) << i.path;
  }
  EXPECT_TRUE(paths.count("fhdof.search.ds"));
  EXPECT_TRUE(paths.count("tpdf.consistency.min_chain_length"));
  EXPECT_TRUE(paths.count("method"));
  SetMatcherOption("fhdof.search.ds", "16", &o);
  SetMatcherOption("fhdof.enhancement.mode", "reference_1d", &o);
  SetMatcherOption("tpdf.pooling.reverse", "false", &o);
  SetMatcherOption("tpdf.consistency.min_similarity", "-inf", &o);
  EXPECT_EQ(o.fhdof.search.ds, 16);
  EXPECT_EQ(o.fhdof.enhancement.mode, similarity::ContrastMode::kReference1d);
  EXPECT_FALSE(o.tpdf.pooling.reverse);
  EXPECT_THROW(SetMatcherOption("fhdof.search.ds", "ten", &o),
               std::invalid_argument);
  EXPECT_THROW(SetMatcherOption("nope", "1", &o), std::invalid_argument);
}

// Found by fuzz_matcher_options_json (corpus/number_overflow.json): a number
// too large for a double escaped as nlohmann's out_of_range.
TEST(MatcherOptionsJson, NumberOverflowIsInvalidArgument) {
  MatcherOptions o;
  EXPECT_THROW(ApplyMatcherOptionsJson("7777e777777", &o),
               std::invalid_argument);
  EXPECT_THROW(
      ApplyMatcherOptionsJson(R"({"fhdof": {"search": {"ds": 1e999}}})", &o),
      std::invalid_argument);
}

}  // namespace
}  // namespace artis::matching
