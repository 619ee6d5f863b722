#include "artis/deep/cnn_frame_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/io/video_source.h"
#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::deep {
namespace {
namespace fs = std::filesystem;

// A weightless Caffe net: the global average pool of the preprocessed input.
std::string WriteMeanNet(const std::string& dir) {
  const std::string path = (fs::path(dir) / "mean.prototxt").string();
  std::ofstream(path) << R"(name: "mean"
input: "data"
input_shape { dim: 1 dim: 3 dim: 224 dim: 224 }
layer { name: "gap" type: "Pooling" bottom: "data" top: "gap"
        pooling_param { pool: AVE global_pooling: true } }
)";
  return path;
}

TEST(CnnFrameFeatures, OptionsJsonRoundTrip) {
  CnnFeatureOptions a =
      CnnFeatureOptions::ResNet152Caffe("m.caffemodel", "d.prototxt");
  a.batch_size = 3;
  a.input_width = 192;
  CnnFeatureOptions b;
  ApplyCnnOptionsJson(CnnOptionsToJson(a), &b);
  EXPECT_EQ(CnnOptionsToJson(a), CnnOptionsToJson(b));
  EXPECT_EQ(b.model_path, "m.caffemodel");
  EXPECT_EQ(b.mean, a.mean);
  EXPECT_FALSE(b.swap_rb);
  ApplyCnnOptionsJson(R"({"mean": 5, "std": [1, 2, 3]})", &b);
  EXPECT_EQ(b.mean, cv::Scalar::all(5));
  EXPECT_EQ(b.std, cv::Scalar(1, 2, 3));
}

TEST(CnnFrameFeatures, BadJsonNamesTheKey) {
  CnnFeatureOptions o;
  try {
    ApplyCnnOptionsJson(R"({"output_layr": "pool5"})", &o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'output_layr'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'output_layer'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ApplyCnnOptionsJson(R"({"input_width": "wide"})", &o),
               std::invalid_argument);
  EXPECT_THROW(ApplyCnnOptionsJson(R"({"mean": [1, 2]})", &o),
               std::invalid_argument);
  EXPECT_THROW(ApplyCnnOptionsJson("{not json", &o), std::invalid_argument);
}

TEST(CnnFrameFeatures, RegisteredAsCnnMethod) {
  RegisterCnnFrameFeatures();
  RegisterCnnFrameFeatures();  // idempotent
  const auto methods = features::RegisteredExtractors();
  EXPECT_NE(std::find(methods.begin(), methods.end(), "cnn"), methods.end());
  features::ExtractorOptions options;
  options.method = "cnn";
  options.method_options_json = R"({"model_path": ")" +
                                WriteMeanNet(test::TempDir()) +
                                R"(", "mean": 0, "std": 1})";
  auto extractor = features::FrameFeatureExtractor::Create(options);
  EXPECT_EQ(extractor->method(), "cnn");
  ASSERT_EQ(extractor->dim(), 3);
  const Eigen::RowVectorXf f =
      extractor->Push(cv::Mat(40, 50, CV_8UC3, cv::Scalar(10, 20, 30)));
  EXPECT_NEAR(f[0], 30, 1e-4);  // RGB order by default
  EXPECT_NEAR(f[2], 10, 1e-4);
  EXPECT_NE(extractor->OptionsJson().find(R"("output_layer":"gap")"),
            std::string::npos)
      << extractor->OptionsJson();
}

// A weightless Caffe net whose global pool reads an identity map of the
// input: pooling the map on a grid gives each cell's mean colour exactly.
std::string WriteIdentityMapNet(const std::string& dir) {
  const std::string path = (fs::path(dir) / "identity_map.prototxt").string();
  std::ofstream(path) << R"(name: "identity_map"
input: "data"
input_shape { dim: 1 dim: 3 dim: 224 dim: 224 }
layer { name: "map" type: "Power" bottom: "data" top: "map"
        power_param { power: 1 scale: 1 shift: 0 } }
layer { name: "gap" type: "Pooling" bottom: "map" top: "gap"
        pooling_param { pool: AVE global_pooling: true } }
)";
  return path;
}

// pool_grids through the registered method: with output_layer empty the map
// under the global pool is pooled on the grid; a block painted into one
// quadrant shows in that cell only, with its exact colour.
TEST(CnnFrameFeatures, GridPoolingOfTheMapUnderTheGlobalPool) {
  RegisterCnnFrameFeatures();
  features::ExtractorOptions options;
  options.method = "cnn";
  options.method_options_json =
      R"({"model_path": ")" + WriteIdentityMapNet(test::TempDir()) +
      R"(", "mean": 0, "std": 1, "center_crop": false, "pool_grids": [1, 2],
          "pool_cell_l2": false})";
  auto extractor = features::FrameFeatureExtractor::Create(options);
  ASSERT_EQ(extractor->dim(), 3 * 5);  // the whole map, then 2 x 2 cells
  EXPECT_NE(extractor->OptionsJson().find(R"("output_layer":"map")"),
            std::string::npos)
      << extractor->OptionsJson();
  // Grey 224 x 224 (BGR 100) with the top-right quadrant BGR (10, 20, 30):
  // cell 1 in row-major order (cell 2 if the order were column-major).
  cv::Mat frame(224, 224, CV_8UC3, cv::Scalar::all(100));
  frame(cv::Rect(112, 0, 112, 112)).setTo(cv::Scalar(10, 20, 30));
  const Eigen::RowVectorXf f = extractor->Push(frame);
  // Whole map: 3/4 grey + 1/4 block, RGB order.
  EXPECT_NEAR(f[0], 0.75 * 100 + 0.25 * 30, 1e-3);
  EXPECT_NEAR(f[2], 0.75 * 100 + 0.25 * 10, 1e-3);
  for (const int cell : {0, 2, 3}) {  // top-left, bottom-left, bottom-right
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(f[3 + 3 * cell + c], 100, 1e-3) << cell << " " << c;
  }
  EXPECT_NEAR(f[6], 30, 1e-3);  // top-right: R
  EXPECT_NEAR(f[7], 20, 1e-3);  // G
  EXPECT_NEAR(f[8], 10, 1e-3);  // B
}

// extra_layer: a second layer of the same forward pass, pooled and appended,
// each part L2-normalised with weight 1/2. On the identity-map net the output
// layer (the global pool) gives the frame's mean colour and the extra layer
// "map" on a 2 x 2 grid each quadrant's colour, worked by hand below; a
// batch of two frames keeps the rows apart.
TEST(CnnFrameFeatures, ExtraLayerAppendsItsPooledMapAtHalfWeight) {
  RegisterCnnFrameFeatures();
  features::ExtractorOptions options;
  options.method = "cnn";
  options.method_options_json =
      R"({"model_path": ")" + WriteIdentityMapNet(test::TempDir()) +
      R"(", "mean": 0, "std": 1, "center_crop": false, "extra_layer": "map",
          "extra_pool_grids": [2], "pool_cell_l2": false})";
  auto extractor = features::FrameFeatureExtractor::Create(options);
  ASSERT_EQ(extractor->dim(), 3 + 3 * 4);  // the pool, then 2 x 2 cells
  // Grey BGR 100 with the top-right quadrant BGR (10, 20, 30), as above.
  cv::Mat frame(224, 224, CV_8UC3, cv::Scalar::all(100));
  frame(cv::Rect(112, 0, 112, 112)).setTo(cv::Scalar(10, 20, 30));
  const Eigen::RowVectorXf f = extractor->Push(frame);
  // Output layer, RGB: (82.5, 80, 77.5), norm sqrt(19256.5) = 138.768...
  const double main_norm = std::sqrt(82.5 * 82.5 + 80 * 80 + 77.5 * 77.5);
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(f[0], h * 82.5 / main_norm, 1e-5);
  EXPECT_NEAR(f[1], h * 80.0 / main_norm, 1e-5);
  EXPECT_NEAR(f[2], h * 77.5 / main_norm, 1e-5);
  // Extra layer: cells 0, 2, 3 grey (100, 100, 100), cell 1 RGB (30, 20,
  // 10); norm sqrt(9 * 100^2 + 30^2 + 20^2 + 10^2) = sqrt(91400).
  const double extra_norm = std::sqrt(91400.0);
  for (const int cell : {0, 2, 3}) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(f[3 + 3 * cell + c], h * 100 / extra_norm, 1e-5) << cell;
  }
  EXPECT_NEAR(f[6], h * 30 / extra_norm, 1e-5);
  EXPECT_NEAR(f[7], h * 20 / extra_norm, 1e-5);
  EXPECT_NEAR(f[8], h * 10 / extra_norm, 1e-5);
  EXPECT_NEAR(f.head(3).norm(), h, 1e-5);
  EXPECT_NEAR(f.tail(12).norm(), h, 1e-5);

  // The same in one batch of two frames (the second all grey: every value
  // of each part equal).
  CnnFeatureOptions o;
  ApplyCnnOptionsJson(options.method_options_json, &o);
  CnnFeatureExtractor net(o);
  Descriptors rows;
  net.ExtractBatch({frame, cv::Mat(224, 224, CV_8UC3, cv::Scalar::all(100))},
                   &rows);
  ASSERT_EQ(rows.rows(), 2);
  for (int k = 0; k < 15; ++k) EXPECT_NEAR(rows(0, k), f[k], 1e-6) << k;
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(rows(1, k), h / std::sqrt(3.0), 1e-5) << k;
  for (int k = 3; k < 15; ++k)
    EXPECT_NEAR(rows(1, k), h / std::sqrt(12.0), 1e-5) << k;

  // Bad values name the field; an unknown layer names the option.
  std::string why;
  o.extra_pool_grids = {};
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("extra_pool_grids"), std::string::npos) << why;
  o.extra_pool_grids = {2, 0};
  why.clear();
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("extra_pool_grids"), std::string::npos) << why;
  o.extra_pool_grids = {2};
  o.extra_layer = "mapp";
  try {
    CnnFeatureExtractor bad(o);
    FAIL() << "an unknown extra_layer was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("extra_layer = \"mapp\""),
              std::string::npos)
        << e.what();
  }
}

TEST(CnnFrameFeatures, PipelineEqualsBatchedExtraction) {
  std::string model;
  try {
    model = ResolveModelPath("efficientnet_lite0.onnx");
  } catch (const IoError& e) {
    GTEST_SKIP()
        << "efficientnet_lite0.onnx is absent (run scripts/export_models.py)";
  }
  ARTIS_REQUIRE_SHARED(video, "data/video-samples/cup.mp4");
  RegisterCnnFrameFeatures();
  io::VideoSourceOptions vo;
  vo.end_frame = 4;
  features::ExtractorOptions options;
  options.method = "cnn";
  auto extractor = features::FrameFeatureExtractor::Create(options);
  ASSERT_EQ(extractor->dim(), 1280);
  Descriptors piped;
  auto source = io::VideoSource::Open(video, vo);
  features::ExtractFeatures(source.get(), extractor.get(), &piped);
  CnnFeatureExtractor net;
  Descriptors batched;
  auto again = io::VideoSource::Open(video, vo);
  net.ExtractSource(again.get(), &batched);
  ASSERT_EQ(piped.rows(), 4);
  EXPECT_LT((piped - batched).cwiseAbs().maxCoeff(), 1e-4f);
}

// frame_stride 3 on frames of constant grey levels 0, 10, ..., 60 through the
// mean net (feature = the frame's grey level): the network runs on frames 0,
// 3, 6 and their value is held on the frames after them, in the frame method
// (also after Reset), ExtractBatch and ExtractSource alike.
TEST(CnnFrameFeatures, FrameStrideHoldsTheLastComputedDescriptor) {
  const std::string dir = test::TempDir();
  CnnFeatureOptions o;
  o.model_path = WriteMeanNet(dir);
  o.mean = cv::Scalar::all(0);
  o.std = cv::Scalar::all(1);
  o.frame_stride = 3;
  o.batch_size = 2;
  std::vector<cv::Mat> frames;
  const fs::path folder = fs::path(dir) / "stride_frames";
  fs::create_directories(folder);
  for (int t = 0; t < 7; ++t) {
    frames.emplace_back(40, 50, CV_8UC3, cv::Scalar::all(10 * t));
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%03d.png", t);
    ASSERT_TRUE(cv::imwrite((folder / name).string(), frames.back()));
  }
  const float expected[7] = {0, 0, 0, 30, 30, 30, 60};

  RegisterCnnFrameFeatures();
  features::ExtractorOptions eo;
  eo.method = "cnn";
  eo.method_options_json = CnnOptionsToJson(o);
  auto extractor = features::FrameFeatureExtractor::Create(eo);
  for (int pass = 0; pass < 2; ++pass) {
    for (int t = 0; t < 7; ++t) {
      const Eigen::RowVectorXf f = extractor->Push(frames[t]);
      EXPECT_NEAR(f[0], expected[t], 1e-4) << "pass " << pass << " frame " << t;
      EXPECT_NEAR(f[2], expected[t], 1e-4) << "pass " << pass << " frame " << t;
    }
    extractor->Reset();  // the next pass starts at a computed frame again
  }

  CnnFeatureExtractor net(o);
  Descriptors batched, streamed;
  net.ExtractBatch(frames, &batched);
  auto source = io::VideoSource::Open(folder.string());
  net.ExtractSource(source.get(), &streamed);
  ASSERT_EQ(batched.rows(), 7);
  ASSERT_EQ(streamed.rows(), 7);
  for (int t = 0; t < 7; ++t) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(batched(t, c), expected[t], 1e-4) << "frame " << t;
      EXPECT_NEAR(streamed(t, c), expected[t], 1e-4) << "frame " << t;
    }
  }

  // Stride 1 computes every frame (the default).
  o.frame_stride = 1;
  CnnFeatureExtractor every(o);
  every.ExtractBatch(frames, &batched);
  for (int t = 0; t < 7; ++t) EXPECT_NEAR(batched(t, 0), 10.0f * t, 1e-4);
  o.frame_stride = 0;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("frame_stride"), std::string::npos) << why;
}

}  // namespace
}  // namespace artis::deep
