#include "artis/features/stacked_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "artis/features/hofmbh_features.h"
#include "test_util/test_util.h"

namespace artis::features {
namespace {

// A test method whose descriptor is a fixed function of the frame's mean
// gray value g: "test-a" -> (g, 2g + 1), "test-b" -> (1, g, g*g / 100, 0).
class FnExtractor : public FrameFeatureExtractor {
 public:
  explicit FnExtractor(bool a) : a_(a) {}
  int dim() const override { return a_ ? 2 : 4; }
  std::string method() const override { return a_ ? "test-a" : "test-b"; }
  std::string OptionsJson() const override { return "{}"; }
  void PushPrepared(const PreparedFrame& p, float* out) override {
    const float g = static_cast<float>(cv::mean(p.images[0])[0]);
    if (a_) {
      out[0] = g;
      out[1] = 2 * g + 1;
    } else {
      out[0] = 1;
      out[1] = g;
      out[2] = g * g / 100;
      out[3] = 0;
    }
  }
  void Reset() override {}

 private:
  bool a_;
};

void RegisterTestMethods() {
  RegisterExtractor("test-a", [](const ExtractorOptions&) {
    return std::make_unique<FnExtractor>(true);
  });
  RegisterExtractor("test-b", [](const ExtractorOptions&) {
    return std::make_unique<FnExtractor>(false);
  });
}

std::unique_ptr<FrameFeatureExtractor> Stack(const std::string& json) {
  ExtractorOptions o;
  o.method = "stack";
  o.method_options_json = json;
  return FrameFeatureExtractor::Create(o);
}

double Cos(const float* a, const float* b, int n) {
  double ab = 0, aa = 0, bb = 0;
  for (int i = 0; i < n; ++i) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

TEST(StackedFeatures, NormalizeBlockWorkedByHand) {
  float x[2] = {3, 4};
  NormalizeBlock(0.25, 2, x);  // sqrt(0.25) / 5 * (3, 4)
  EXPECT_FLOAT_EQ(x[0], 0.3f);
  EXPECT_FLOAT_EQ(x[1], 0.4f);
  float z[3] = {0, 0, 0};
  NormalizeBlock(0.5, 3, z);
  EXPECT_EQ(z[0], 0.0f);
}

// Blocks: y_b = sqrt(w_b / W) x_b / |x_b|; the cosine of two stacked vectors
// is the weighted mean of the blocks' cosines.
TEST(StackedFeatures, BlocksNormalisedAndCosineIsTheWeightedMean) {
  RegisterTestMethods();
  auto e = Stack(R"({"methods": "test-a,test-b", "weights": [1, 3]})");
  ASSERT_EQ(e->dim(), 6);
  EXPECT_EQ(e->method(), "stack");
  const cv::Mat f1(8, 8, CV_8UC1, cv::Scalar(3));
  const cv::Mat f2(8, 8, CV_8UC1, cv::Scalar(20));
  const Eigen::RowVectorXf y1 = e->Push(f1);
  const Eigen::RowVectorXf y2 = e->Push(f2);
  // Frame 1: a = (3, 7), |a| = sqrt(58); b = (1, 3, 0.09, 0).
  const double na = std::sqrt(58.0);
  EXPECT_NEAR(y1[0], std::sqrt(0.25) * 3 / na, 1e-6);
  EXPECT_NEAR(y1[1], std::sqrt(0.25) * 7 / na, 1e-6);
  const double nb = std::sqrt(1 + 9 + 0.09 * 0.09);
  EXPECT_NEAR(y1[2], std::sqrt(0.75) * 1 / nb, 1e-6);
  EXPECT_NEAR(y1[3], std::sqrt(0.75) * 3 / nb, 1e-6);
  EXPECT_NEAR(y1.norm(), 1.0, 1e-6);
  const float a1[2] = {3, 7}, a2[2] = {20, 41};
  const float b1[4] = {1, 3, 0.09f, 0}, b2[4] = {1, 20, 4, 0};
  const double expected = 0.25 * Cos(a1, a2, 2) + 0.75 * Cos(b1, b2, 4);
  EXPECT_NEAR(Cos(y1.data(), y2.data(), 6), expected, 1e-6);
  // The layout is in the options (a feature file's "options" attribute).
  const auto j = nlohmann::json::parse(e->OptionsJson());
  ASSERT_EQ(j["blocks"].size(), 2u);
  EXPECT_EQ(j["blocks"][0]["method"], "test-a");
  EXPECT_EQ(j["blocks"][0]["offset"], 0);
  EXPECT_EQ(j["blocks"][0]["dim"], 2);
  EXPECT_DOUBLE_EQ(j["blocks"][0]["weight"].get<double>(), 0.25);
  EXPECT_EQ(j["blocks"][1]["offset"], 2);
  EXPECT_EQ(j["blocks"][1]["dim"], 4);
  EXPECT_DOUBLE_EQ(j["blocks"][1]["weight"].get<double>(), 0.75);
  // Its own options JSON parses back to the same stack.
  EXPECT_EQ(Stack(e->OptionsJson())->OptionsJson(), e->OptionsJson());
}

TEST(StackedFeatures, OptionErrorsNameTheField) {
  RegisterTestMethods();
  auto expect_error = [](const std::string& json, const std::string& what) {
    try {
      Stack(json);
      ADD_FAILURE() << "no throw for " << json;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos)
          << json << ": " << e.what();
    }
  };
  expect_error(R"({"methods": "test-a,test-a"})", "twice");
  expect_error(R"({"methods": "test-a,stack"})", "stack");
  expect_error(R"({"methods": "test-a,test-b", "weights": [1]})", "weights");
  expect_error(R"({"methods": "test-a", "weights": [-1]})", "weight");
  expect_error(R"({"methods": "test-a", "weights": "x"})", "weights");
  expect_error(R"({"methods": "test-a", "colour": {}})", "colour");
  expect_error(R"({"methods": "nope"})", "nope");
  expect_error(R"({"methods": []})", "methods");
  expect_error(R"({"methods": "test-a,hofmbh", "hofmbh": {"bins": 0}})",
               "bins");
}

// Real methods through the streaming pipeline: each block equals its method
// run alone, normalised; FHDOF's first-frame rule is applied per block.
TEST(StackedFeatures, RealBlocksThroughExtractFeatures) {
  const std::string path = test::TempDir() + "/stack_moving.avi";
  {
    cv::VideoWriter w(path,
                      cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                      10,
                      cv::Size(160, 120));
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 6; ++i) {
      cv::Mat f(120, 160, CV_8UC3, cv::Scalar(30, 30, 30));
      cv::rectangle(
          f, cv::Rect(20 + 6 * i, 30, 40, 40), cv::Scalar(250, 200, 90), -1);
      w.write(f);
    }
  }
  const std::string json =
      R"({"methods": ["seqslam", "hofmbh", "fhdof"], "weights": "2,1,1",
          "seqslam": {"width": 32, "height": 16},
          "hofmbh": {"temporal_cells": 1},
          "fhdof": {"detector": "fast", "grid_cols": 8, "grid_rows": 6,
                    "patch_size": 0, "working_width": 160,
                    "working_height": 120, "first_frame": "copy_second"}})";
  auto stack = Stack(json);
  Descriptors got;
  {
    auto source = io::VideoSource::Open(path);
    ExtractFeatures(source.get(), stack.get(), &got);
  }
  ASSERT_EQ(got.rows(), 6);
  const auto layout = nlohmann::json::parse(stack->OptionsJson())["blocks"];
  const double weights[3] = {0.5, 0.25, 0.25};
  const char* methods[3] = {"seqslam", "hofmbh", "fhdof"};
  const auto j = nlohmann::json::parse(json);
  for (int b = 0; b < 3; ++b) {
    ExtractorOptions o;
    o.method = methods[b];
    ApplyOptionsJson(j[methods[b]].dump(), &o);
    auto alone = FrameFeatureExtractor::Create(o);
    Descriptors d;
    auto source = io::VideoSource::Open(path);
    ExtractFeatures(
        source.get(), alone.get(), &d, {}, PipelineOptions{false, 1});
    ASSERT_EQ(layout[b]["dim"].get<int>(), alone->dim());
    const int off = layout[b]["offset"].get<int>();
    for (int r = 0; r < 6; ++r) {
      Eigen::RowVectorXf row = d.row(r);
      NormalizeBlock(weights[b], alone->dim(), row.data());
      for (int i = 0; i < alone->dim(); ++i)
        ASSERT_NEAR(got(r, off + i), row[i], 1e-5)
            << methods[b] << " frame " << r << " value " << i;
    }
  }
  // The hofmbh block of frame 0 is zero (no flow yet), fhdof's copies frame 1.
  const int hof_off = layout[1]["offset"].get<int>();
  EXPECT_EQ(got.row(0).segment(hof_off, layout[1]["dim"].get<int>()).norm(),
            0.0f);
  EXPECT_GT(got.row(2).segment(hof_off, layout[1]["dim"].get<int>()).norm(),
            0.4f);
}

}  // namespace
}  // namespace artis::features
