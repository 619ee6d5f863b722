// Frames per second of CNN frame features (TPDF) through cv::dnn, at batch 1
// and batched, for the exported EfficientNet-Lite0 and ResNet-152.
//
//   cnn_bench [--frames N] [--threads T] [--batches 1,4,8] [--sizes
//   224,160]
//                   [--models lite0,resnet] [--backend opencv]
//                   [--convolutions opencv,auto,blas]
//
// Each model runs with each convolution arithmetic (CnnFeatureOptions::
// convolution): OpenCV's own, and im2col + OpenBLAS sgemm ("blas"; "auto" =
// BLAS for the large layers only); "blas layers" is how many convolution
// layers ran on the BLAS path.
//
// Models come from the model folder (ARTIS_MODEL_DIR or the source tree's
// models/); a model that is absent is skipped with a message. Frames are
// 640 x 480 synthetic pictures (the size of the project's videos), so the
// preprocessing (resize + crop) is included in the timing.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "artis/deep/cnn_features.h"
#include "artis/util/check.h"

namespace {

std::vector<int> ParseInts(const std::string& s) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stoi(item));
  return out;
}

std::vector<std::string> ParseStrings(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

cv::Mat Picture(int seed) {
  cv::Mat img(480, 640, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(seed) + 1);
  img.setTo(cv::Scalar(
      rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)));
  for (int k = 0; k < 20; ++k) {
    cv::circle(
        img,
        cv::Point(rng.uniform(0, 640), rng.uniform(0, 480)),
        rng.uniform(10, 120),
        cv::Scalar(
            rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)),
        cv::FILLED);
  }
  return img;
}

// CPU seconds of the whole process (all threads).
double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 16;
  int threads = 0;
  std::vector<int> batches = {1, 4, 8};
  std::vector<int> sizes = {224};
  std::vector<std::string> models = {"lite0", "resnet"};
  std::string backend = "opencv";
  std::vector<std::string> convolutions = {"opencv", "auto", "blas"};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const std::string value = argv[i + 1];
    if (flag == "--frames") {
      frames = std::stoi(value);
    } else if (flag == "--threads") {
      threads = std::stoi(value);
    } else if (flag == "--batches") {
      batches = ParseInts(value);
    } else if (flag == "--sizes") {
      sizes = ParseInts(value);
    } else if (flag == "--models") {
      models = ParseStrings(value);
    } else if (flag == "--backend") {
      backend = value;
    } else if (flag == "--convolutions") {
      convolutions = ParseStrings(value);
    } else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  std::vector<cv::Mat> pictures;
  for (int i = 0; i < frames; ++i) pictures.push_back(Picture(i));
  std::printf(
      "cv::dnn frame features: %d frames of 640x480, OpenCV threads %d (%s)\n",
      frames,
      threads > 0 ? threads : cv::getNumThreads(),
      threads > 0 ? "set" : "OpenCV default");
  // cpu ms/frame: CPU time of all threads per frame. On a shared machine the
  // wall clock is inflated by other processes; threads * 1000 / (cpu ms/frame)
  // estimates the fps with the cores to ourselves (perfect scaling).
  std::printf("%-8s %-7s %5s %5s %10s %8s %14s %12s\n",
              "model",
              "conv",
              "size",
              "batch",
              "ms/frame",
              "fps",
              "cpu ms/frame",
              "blas layers");
  for (const std::string& model : models) {
    artis::deep::CnnFeatureOptions base;
    if (model == "resnet") {
      base = artis::deep::CnnFeatureOptions::ResNet152Torchvision(
          "resnet152_random.onnx");
    } else if (model != "lite0") {
      std::fprintf(stderr, "unknown model %s (lite0, resnet)\n", model.c_str());
      return 2;
    }
    try {
      artis::deep::ResolveModelPath(base.model_path);
    } catch (const artis::IoError& e) {
      std::printf("%-8s skipped: %s\n", model.c_str(), e.what());
      continue;
    }
    for (int size : sizes) {
      for (const std::string& conv : convolutions) {
        for (int batch : batches) {
          artis::deep::CnnFeatureOptions o = base;
          o.convolution = conv;
          o.input_width = o.input_height = size;
          o.batch_size = batch;
          o.threads = threads;
          o.backend = backend;
          std::unique_ptr<artis::deep::CnnFeatureExtractor> owned;
          try {
            owned = std::make_unique<artis::deep::CnnFeatureExtractor>(o);
          } catch (const std::invalid_argument& e) {
            std::printf("%-8s %-7s skipped: %s\n",
                        model.c_str(),
                        conv.c_str(),
                        e.what());
            break;
          }
          artis::deep::CnnFeatureExtractor& net = *owned;
          artis::Descriptors features;
          // Warm-up: one batch (memory allocation, layer fusion).
          net.ExtractBatch(
              std::vector<cv::Mat>(pictures.begin(), pictures.begin() + batch),
              &features);
          const double c0 = CpuSeconds();
          const auto t0 = std::chrono::steady_clock::now();
          net.ExtractBatch(pictures, &features);
          const double s = std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - t0)
                               .count();
          const double cpu = CpuSeconds() - c0;
          std::printf("%-8s %-7s %5d %5d %10.1f %8.2f %14.1f %12d\n",
                      model.c_str(),
                      conv.c_str(),
                      size,
                      batch,
                      1000.0 * s / frames,
                      frames / s,
                      1000.0 * cpu / frames,
                      net.blas_convolution_layers());
          std::fflush(stdout);
        }
      }
    }
  }
  return 0;
}
