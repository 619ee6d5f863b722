#include "artis/deep/cnn_features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "artis/io/video_source.h"
#include "artis/util/blas.h"
#include "artis/util/check.h"
#include "artis/util/finite.h"
#include "test_util/test_util.h"

namespace artis::deep {
namespace {
namespace fs = std::filesystem;

// Skips the test when an exported model is absent (scripts/export_models.py
// writes them into models/; a fresh clone has none).
#define ARTIS_REQUIRE_MODEL(var, name)                                         \
  std::string var;                                                             \
  try {                                                                        \
    var = ResolveModelPath(name);                                              \
  } catch (const IoError& e) {                                                 \
    GTEST_SKIP() << name                                                       \
                 << " is absent (run scripts/export_models.py): " << e.what(); \
  }

// A textured colour test picture, different for every `seed`.
cv::Mat Picture(int seed, cv::Size size = {320, 240}) {
  cv::Mat img(size, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(seed) + 1);
  img.setTo(cv::Scalar(
      rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)));
  for (int k = 0; k < 12; ++k) {
    const cv::Point c(rng.uniform(0, size.width), rng.uniform(0, size.height));
    cv::circle(
        img,
        c,
        rng.uniform(10, 80),
        cv::Scalar(
            rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)),
        cv::FILLED);
  }
  return img;
}

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A Caffe network without weights: the global average pool of the input, so
// its output is the per-channel mean of the preprocessed input (a known
// answer for the preprocessing conventions).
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

// A Caffe network that only runs at 3 x 224 x 224 (a Reshape to a fixed size).
std::string WriteFixedSizeNet(const std::string& dir) {
  const std::string path = (fs::path(dir) / "fixed.prototxt").string();
  std::ofstream(path) << R"(name: "fixed"
input: "data"
input_shape { dim: 1 dim: 3 dim: 224 dim: 224 }
layer { name: "flat" type: "Reshape" bottom: "data" top: "flat"
        reshape_param { shape { dim: -1 dim: 150528 } } }
)";
  return path;
}

// ---- Preprocessing, on a weightless Caffe net (no exported model needed) ----

TEST(CnnFeatures, PreprocessingMeanStdSwapKnownAnswer) {
  CnnFeatureOptions o;
  o.model_path = WriteMeanNet(test::TempDir());
  o.mean = cv::Scalar(10, 20, 30);
  o.std = cv::Scalar(2, 4, 5);
  o.scale = 0.5;
  o.swap_rb = false;
  CnnFeatureExtractor net(o);
  EXPECT_EQ(net.output_layer(), "gap");  // found as the global pool
  EXPECT_EQ(CnnFeatureExtractor::DescribeLayers(o),
            std::vector<std::string>{"gap (Pooling)"});
  ASSERT_EQ(net.dim(), 3);
  const cv::Mat img(100, 100, CV_8UC3, cv::Scalar(50, 100, 200));  // B, G, R
  float f[3];
  net.Extract(img, f);
  EXPECT_NEAR(f[0], 0.5 * (50 - 10) / 2.0, 1e-4);
  EXPECT_NEAR(f[1], 0.5 * (100 - 20) / 4.0, 1e-4);
  EXPECT_NEAR(f[2], 0.5 * (200 - 30) / 5.0, 1e-4);

  cv::Mat input;
  net.MakeInput({img, img}, &input);
  ASSERT_EQ(input.size[0], 2);
  float g[6];
  net.ExtractInput(input, g);
  EXPECT_NEAR(g[3], f[0], 1e-5);
  EXPECT_NEAR(g[5], f[2], 1e-5);
  EXPECT_THROW(net.ExtractInput(cv::Mat(3, 3, CV_32F), g),
               std::invalid_argument);

  // Network channel 0 is now R; mean and std stay in network order.
  o.swap_rb = true;
  CnnFeatureExtractor rgb(o);
  rgb.Extract(img, f);
  EXPECT_NEAR(f[0], 0.5 * (200 - 10) / 2.0, 1e-4);
  EXPECT_NEAR(f[1], 0.5 * (100 - 20) / 4.0, 1e-4);
  EXPECT_NEAR(f[2], 0.5 * (50 - 30) / 5.0, 1e-4);
}

TEST(CnnFeatures, CenterCropVersusResize) {
  // 3:1 frame: black | 200 | white thirds. The centre crop sees only the
  // middle third (no resampling: the height already fits).
  cv::Mat img(224, 672, CV_8UC3, cv::Scalar::all(0));
  img(cv::Rect(224, 0, 224, 224)).setTo(cv::Scalar::all(200));
  img(cv::Rect(448, 0, 224, 224)).setTo(cv::Scalar::all(255));
  CnnFeatureOptions o;
  o.model_path = WriteMeanNet(test::TempDir());
  o.mean = cv::Scalar::all(0);
  o.std = cv::Scalar::all(1);
  o.center_crop = true;
  float f[3];
  CnnFeatureExtractor crop(o);
  crop.Extract(img, f);
  EXPECT_NEAR(f[0], 200.0, 1e-3);
  o.center_crop = false;
  CnnFeatureExtractor resize(o);
  resize.Extract(img, f);
  EXPECT_NEAR(f[0], (0.0 + 200.0 + 255.0) / 3.0, 1.0);
}

TEST(CnnFeatures, GrayAndBgraFramesAreConverted) {
  CnnFeatureOptions o;
  o.model_path = WriteMeanNet(test::TempDir());
  o.mean = cv::Scalar::all(0);
  o.std = cv::Scalar::all(1);
  CnnFeatureExtractor net(o);
  float f[3];
  net.Extract(cv::Mat(50, 60, CV_8UC1, cv::Scalar(77)), f);
  EXPECT_NEAR(f[0], 77, 1e-3);
  EXPECT_NEAR(f[2], 77, 1e-3);
  net.Extract(cv::Mat(50, 60, CV_8UC4, cv::Scalar(1, 2, 3, 4)), f);
  EXPECT_NEAR(f[0], 3, 1e-3);  // swap_rb: R first
  EXPECT_NEAR(f[2], 1, 1e-3);
  EXPECT_THROW(net.Extract(cv::Mat(), f), std::invalid_argument);
  EXPECT_THROW(net.Extract(cv::Mat(5, 5, CV_32FC3), f), std::invalid_argument);
}

TEST(CnnFeatures, BareNamesResolveInArtisModelDir) {
  const std::string dir = test::TempDir() + "/models_env";
  fs::create_directories(dir);
  WriteMeanNet(dir);
  // Restores the caller's ARTIS_MODEL_DIR (later tests find models with it).
  const char* previous = std::getenv("ARTIS_MODEL_DIR");
  const std::optional<std::string> saved =
      previous ? std::optional<std::string>(previous) : std::nullopt;
  ::setenv("ARTIS_MODEL_DIR", dir.c_str(), 1);
  EXPECT_EQ(ModelDir(), dir);
  EXPECT_EQ(ResolveModelPath("mean.prototxt"),
            (fs::path(dir) / "mean.prototxt").string());
  const std::string missing =
      Message([] { ResolveModelPath("nothing_here.onnx"); });
  if (saved) {
    ::setenv("ARTIS_MODEL_DIR", saved->c_str(), 1);
  } else {
    ::unsetenv("ARTIS_MODEL_DIR");
  }
  EXPECT_NE(missing.find("nothing_here.onnx"), std::string::npos) << missing;
  EXPECT_NE(missing.find(dir), std::string::npos) << missing;
}

// ---- Errors -----------------------------------------------------------------

TEST(CnnFeatures, MissingModelIsIoErrorNamingTheFile) {
  CnnFeatureOptions o;
  o.model_path = test::TempDir() + "/no_such_model.onnx";
  try {
    CnnFeatureExtractor net(o);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_model.onnx"),
              std::string::npos)
        << e.what();
  }
}

TEST(CnnFeatures, UnreadableModelIsIoErrorNamingTheFile) {
  const std::string path = test::TempDir() + "/garbage.onnx";
  std::ofstream(path) << "this is not a protobuf";
  CnnFeatureOptions o;
  o.model_path = path;
  try {
    CnnFeatureExtractor net(o);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("onnx"), std::string::npos)
        << e.what();
  }
}

TEST(CnnFeatures, UnknownExtensionAsksForFramework) {
  const std::string path = test::TempDir() + "/model.bin";
  std::ofstream(path) << "x";
  CnnFeatureOptions o;
  o.model_path = path;
  const std::string msg = Message([&] { CnnFeatureExtractor net(o); });
  EXPECT_NE(msg.find("framework"), std::string::npos) << msg;
  EXPECT_NE(msg.find("model.bin"), std::string::npos) << msg;
}

TEST(CnnFeatures, BadOptionsNameTheField) {
  CnnFeatureOptions o;
  std::string why;
  o.input_width = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("input_width"), std::string::npos) << why;
  o = {};
  why.clear();
  o.std = cv::Scalar(1, 0, 1);
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("std[c]"), std::string::npos) << why;
  o = {};
  why.clear();
  o.batch_size = 0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("batch_size"), std::string::npos) << why;
  o = {};
  why.clear();
  o.framework = "keras";
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("keras"), std::string::npos) << why;
  o = {};
  why.clear();
  o.target = "tpu";
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("tpu"), std::string::npos) << why;
  o = {};
  why.clear();
  o.convolution = "winograd";
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("convolution"), std::string::npos) << why;
  EXPECT_NE(why.find("winograd"), std::string::npos) << why;
  EXPECT_TRUE(CnnFeatureOptions().Check());
  EXPECT_TRUE(CnnFeatureOptions::ResNet152Caffe().Check());
  EXPECT_TRUE(CnnFeatureOptions::ResNet152Torchvision().Check());
  o = {};
  o.scale = -1;
  EXPECT_THROW(CnnFeatureExtractor{o}, std::invalid_argument);
}

TEST(CnnFeatures, WrongInputSizeNamesAskedAndModel) {
  CnnFeatureOptions o;
  o.model_path = WriteFixedSizeNet(test::TempDir());
  o.output_layer = "flat";
  {
    CnnFeatureExtractor ok(o);
    EXPECT_EQ(ok.dim(), 3 * 224 * 224);
  }
  o.input_width = 100;
  o.input_height = 80;
  const std::string msg = Message([&] { CnnFeatureExtractor net(o); });
  EXPECT_NE(msg.find("1 x 3 x 80 x 100"), std::string::npos) << msg;
  EXPECT_NE(msg.find("input_width = 100"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fixed.prototxt"), std::string::npos) << msg;
}

TEST(CnnFeatures, NoGlobalPoolAsksForLayer) {
  CnnFeatureOptions o;
  o.model_path = WriteFixedSizeNet(test::TempDir());
  const std::string msg = Message([&] { CnnFeatureExtractor net(o); });
  EXPECT_NE(msg.find("output_layer"), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"flat\""), std::string::npos) << msg;
}

// ---- The exported models
// ------------------------------------------------------

TEST(CnnFeatures, Lite0PoolIs1280dAndInReLU6Range) {
  ARTIS_REQUIRE_MODEL(path, "efficientnet_lite0.onnx");
  CnnFeatureExtractor net;  // the embedded default
  EXPECT_EQ(net.model_path(), path);
  EXPECT_EQ(net.output_layer(), "onnx_node!pool");
  ASSERT_EQ(net.dim(), 1280);
  std::vector<float> f(net.dim());
  net.Extract(Picture(1), f.data());
  EXPECT_TRUE(AllFinite(f.data(), net.dim()));
  // The average of ReLU6 activations lies in [0, 6], and is not all zero.
  EXPECT_GE(*std::min_element(f.begin(), f.end()), 0.0f);
  EXPECT_LE(*std::max_element(f.begin(), f.end()), 6.0f);
  EXPECT_GT(std::accumulate(f.begin(), f.end(), 0.0), 1.0);
}

TEST(CnnFeatures, ResNet152RandomPool5Is2048d) {
  ARTIS_REQUIRE_MODEL(path, "resnet152_random.onnx");
  CnnFeatureOptions o =
      CnnFeatureOptions::ResNet152Torchvision("resnet152_random.onnx");
  o.output_layer = "";  // the automatic choice must be pool5
  CnnFeatureExtractor net(o);
  EXPECT_EQ(net.output_layer(), "onnx_node!pool5");
  ASSERT_EQ(net.dim(), 2048);
  const std::vector<cv::Mat> frames = {Picture(1), Picture(2), Picture(3)};
  Descriptors batched;
  net.ExtractBatch(frames, &batched);
  ASSERT_EQ(batched.rows(), 3);
  ASSERT_EQ(batched.cols(), 2048);
  EXPECT_TRUE(AllFinite(batched.data(), static_cast<int>(batched.size())));
  EXPECT_GE(batched.minCoeff(), 0.0f);  // average of ReLU outputs
  EXPECT_GT(batched.row(0).sum(), 0.0f);
  for (int i = 0; i < 3; ++i) {
    std::vector<float> single(2048);
    net.Extract(frames[i], single.data());
    for (int j = 0; j < 2048; ++j) {
      ASSERT_NEAR(
          batched(i, j), single[j], 1e-4f * (1.0f + std::abs(single[j])))
          << "frame " << i << " dim " << j;
    }
  }
  EXPECT_GT((batched.row(0) - batched.row(1)).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_EQ(CnnFeatureExtractor(CnnFeatureOptions::ResNet152Torchvision(
                                    "resnet152_random.onnx"))
                .dim(),
            2048);
}

// The BLAS convolution (im2col + OpenBLAS sgemm inside cv::dnn) gives OpenCV's
// features to float rounding, on every layer it covers ("blas") and on the
// large ones only ("auto"), for both exported networks, batched and not.
struct ConvolutionCase {
  const char* model;
  int blas_layers;      // non-grouped convolutions of the network
  bool auto_uses_blas;  // whether "auto" takes the BLAS path for most
};

class CnnConvolutionModes : public ::testing::TestWithParam<ConvolutionCase> {};

TEST_P(CnnConvolutionModes, AgreeWithOpenCvsConvolution) {
  const ConvolutionCase c = GetParam();
  ARTIS_REQUIRE_MODEL(path, c.model);
  CnnFeatureOptions o = std::string(c.model) == "resnet152_random.onnx"
                            ? CnnFeatureOptions::ResNet152Torchvision(c.model)
                            : CnnFeatureOptions::Lite0();
  o.batch_size = 2;
  const std::vector<cv::Mat> frames = {Picture(11), Picture(12), Picture(13)};
  o.convolution = "opencv";
  CnnFeatureExtractor reference(o);
  EXPECT_EQ(reference.blas_convolution_layers(), 0);
  Descriptors expected;
  reference.ExtractBatch(frames, &expected);
  const float scale = expected.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0f);
  for (const char* mode : {"blas", "auto"}) {
    o.convolution = mode;
    if (!HasBlas()) {
      if (std::string(mode) == "blas") {
        EXPECT_NE(Message([&] { CnnFeatureExtractor{o}; }).find("no OpenBLAS"),
                  std::string::npos);
      } else {
        EXPECT_EQ(CnnFeatureExtractor(o).blas_convolution_layers(), 0);
      }
      continue;
    }
    CnnFeatureExtractor net(o);
    if (std::string(mode) == "blas") {
      EXPECT_EQ(net.blas_convolution_layers(), c.blas_layers);
    } else if (c.auto_uses_blas) {
      EXPECT_GT(net.blas_convolution_layers(), c.blas_layers * 9 / 10);
    } else {
      EXPECT_LT(net.blas_convolution_layers(), c.blas_layers / 10);
    }
    Descriptors got;
    net.ExtractBatch(frames, &got);
    ASSERT_EQ(got.rows(), 3);
    ASSERT_EQ(got.cols(), expected.cols());
    EXPECT_LE((got - expected).cwiseAbs().maxCoeff(), 1e-4f * scale)
        << c.model << " convolution " << mode;
    std::vector<float> single(net.dim());
    net.Extract(frames[2], single.data());
    for (int j = 0; j < net.dim(); ++j)
      ASSERT_NEAR(single[j], expected(2, j), 1e-4f * scale) << mode << j;
  }
  // The override is scoped to the extractor's construction: a net built
  // afterwards with "opencv" runs none of its layers on the BLAS path.
  o.convolution = "opencv";
  EXPECT_EQ(CnnFeatureExtractor(o).blas_convolution_layers(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Models,
    CnnConvolutionModes,
    ::testing::Values(ConvolutionCase{"efficientnet_lite0.onnx", 33, false},
                      ConvolutionCase{"resnet152_random.onnx", 155, true}));

TEST(CnnFeatures, Lite0BatchEqualsSingleCalls) {
  ARTIS_REQUIRE_MODEL(path, "efficientnet_lite0.onnx");
  const std::vector<cv::Mat> frames = {
      Picture(4), Picture(5, {200, 300}), Picture(6)};
  for (int batch : {3, 2}) {  // 2: a full and a partial batch
    CnnFeatureOptions o;
    o.batch_size = batch;
    CnnFeatureExtractor net(o);
    Descriptors batched;
    net.ExtractBatch(frames, &batched);
    ASSERT_EQ(batched.rows(), 3);
    for (int i = 0; i < 3; ++i) {
      std::vector<float> single(net.dim());
      net.Extract(frames[i], single.data());
      for (int j = 0; j < net.dim(); ++j) {
        ASSERT_NEAR(batched(i, j), single[j], 1e-4f)
            << "batch " << batch << " frame " << i;
      }
    }
  }
}

TEST(CnnFeatures, Lite0SameImageIdenticalDifferentImagesDiffer) {
  ARTIS_REQUIRE_MODEL(path, "efficientnet_lite0.onnx");
  CnnFeatureExtractor net;
  std::vector<float> a(net.dim()), b(net.dim()), c(net.dim());
  net.Extract(Picture(7), a.data());
  net.Extract(Picture(8), c.data());
  net.Extract(Picture(7), b.data());
  EXPECT_EQ(a, b);
  double dot = 0, na = 0, nc = 0;
  for (int j = 0; j < net.dim(); ++j) {
    dot += a[j] * c[j];
    na += a[j] * a[j];
    nc += c[j] * c[j];
  }
  EXPECT_LT(dot / std::sqrt(na * nc), 0.98)
      << "different pictures give near-equal features";
}

TEST(CnnFeatures, WrongLayerNameListsExistingLayers) {
  ARTIS_REQUIRE_MODEL(path, "efficientnet_lite0.onnx");
  CnnFeatureOptions o;
  o.output_layer = "pool6";
  const std::string msg = Message([&] { CnnFeatureExtractor net(o); });
  EXPECT_NE(msg.find("\"pool6\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("nearest: \"onnx_node!pool\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"onnx_node!logits\""), std::string::npos)
      << msg;  // last
  EXPECT_NE(msg.find("efficientnet_lite0.onnx"), std::string::npos) << msg;
}

TEST(CnnFeatures, Lite0LogitsRecogniseABox) {
  ARTIS_REQUIRE_MODEL(path, "efficientnet_lite0.onnx");
  ARTIS_REQUIRE_SHARED(video, "data/video-samples/box.mp4");
  CnnFeatureOptions o;
  o.output_layer = "logits";
  CnnFeatureExtractor net(o);
  ASSERT_EQ(net.dim(), 1000);
  // ImageNet classes of a cardboard box: carton, chest, crate, packet.
  const std::vector<int> box_like = {478, 492, 519, 692};
  io::VideoSourceOptions vo;
  vo.start_frame = 150;  // the box held up, seen whole (t = 5 s)
  vo.end_frame = 151;
  auto source = io::VideoSource::Open(video, vo);
  Descriptors logits;
  net.ExtractSource(source.get(), &logits);
  ASSERT_EQ(logits.rows(), 1);
  std::vector<int> order(1000);
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(
      order.begin(), order.begin() + 5, order.end(), [&](int x, int y) {
        return logits(0, x) > logits(0, y);
      });
  const std::vector<int> top5(order.begin(), order.begin() + 5);
  EXPECT_TRUE(std::any_of(
      top5.begin(),
      top5.end(),
      [&](int k) {
        return std::find(box_like.begin(), box_like.end(), k) != box_like.end();
      }))
      << "top-5 classes " << ::testing::PrintToString(top5);
}

TEST(CnnFeatures, ExtractSourceEqualsBatchOfTheSameFrames) {
  ARTIS_REQUIRE_MODEL(path, "efficientnet_lite0.onnx");
  ARTIS_REQUIRE_SHARED(video, "data/video-samples/cup.mp4");
  io::VideoSourceOptions vo;
  vo.end_frame = 5;
  std::vector<cv::Mat> frames;
  {
    auto source = io::VideoSource::Open(video, vo);
    cv::Mat frame;
    while (source->Read(&frame)) frames.push_back(frame.clone());
  }
  ASSERT_EQ(frames.size(), 5u);
  CnnFeatureOptions o;
  o.batch_size = 2;
  CnnFeatureExtractor net(o);
  Descriptors streamed, batched;
  auto source = io::VideoSource::Open(video, vo);
  net.ExtractSource(source.get(), &streamed);
  net.ExtractBatch(frames, &batched);
  ASSERT_EQ(streamed.rows(), 5);
  EXPECT_LT((streamed - batched).cwiseAbs().maxCoeff(), 1e-5f);
}

}  // namespace
}  // namespace artis::deep
