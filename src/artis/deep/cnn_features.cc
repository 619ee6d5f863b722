#include "artis/deep/cnn_features.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "artis/deep/feature_map_pooling.h"
#include "artis/io/video_source.h"
#include "artis/util/blas.h"
#include "artis/util/check.h"
#include "artis/util/nearest.h"
#include "artis/util/progress.h"
#include "blas_convolution.h"

#ifndef ARTIS_MODEL_DIR_DEFAULT
#define ARTIS_MODEL_DIR_DEFAULT "models"
#endif

namespace artis::deep {
namespace {

namespace fs = std::filesystem;

constexpr const char* kDefaultModel = "efficientnet_lite0.onnx";

const std::vector<std::pair<std::string, int>>& Backends() {
  static const std::vector<std::pair<std::string, int>> kBackends = {
      {"opencv", cv::dnn::DNN_BACKEND_OPENCV},
      {"default", cv::dnn::DNN_BACKEND_DEFAULT},
      {"openvino", cv::dnn::DNN_BACKEND_INFERENCE_ENGINE},
      {"cuda", cv::dnn::DNN_BACKEND_CUDA},
      {"vkcom", cv::dnn::DNN_BACKEND_VKCOM},
  };
  return kBackends;
}

const std::vector<std::pair<std::string, int>>& Targets() {
  static const std::vector<std::pair<std::string, int>> kTargets = {
      {"cpu", cv::dnn::DNN_TARGET_CPU},
      {"opencl", cv::dnn::DNN_TARGET_OPENCL},
      {"opencl_fp16", cv::dnn::DNN_TARGET_OPENCL_FP16},
      {"cuda", cv::dnn::DNN_TARGET_CUDA},
      {"cuda_fp16", cv::dnn::DNN_TARGET_CUDA_FP16},
  };
  return kTargets;
}

const std::vector<std::string>& Frameworks() {
  static const std::vector<std::string> kFrameworks = {
      "onnx", "caffe", "tensorflow", "darknet", "torch"};
  return kFrameworks;
}

int Lookup(const std::vector<std::pair<std::string, int>>& table,
           const std::string& name) {
  for (const auto& [key, value] : table) {
    if (key == name) return value;
  }
  return -1;
}

std::string Keys(const std::vector<std::pair<std::string, int>>& table) {
  std::string out;
  for (const auto& entry : table)
    out += (out.empty() ? "" : ", ") + entry.first;
  return out;
}

std::string Join(const std::vector<std::string>& items,
                 const std::string& sep = ", ") {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : sep) + item;
  return out;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
    return std::tolower(c);
  });
  return s;
}

// The framework of a model file from its extension ("" when unknown).
std::string FrameworkFromExtension(const std::string& path) {
  const std::string ext = Lower(fs::path(path).extension().string());
  if (ext == ".onnx") return "onnx";
  if (ext == ".caffemodel" || ext == ".prototxt") return "caffe";
  if (ext == ".pb" || ext == ".pbtxt") return "tensorflow";
  if (ext == ".weights" || ext == ".cfg") return "darknet";
  if (ext == ".t7" || ext == ".net") return "torch";
  return "";
}

// "N layers; nearest: ...; last: ..." for error messages.
std::string SummariseLayers(const std::vector<std::string>& names,
                            const std::string& asked) {
  std::ostringstream out;
  out << names.size() << " layers";
  if (!asked.empty() && !names.empty()) {
    std::vector<std::pair<int, std::string>> scored;
    for (const auto& n : names) {
      // Compare without OpenCV's "onnx_node!" / "onnx_node_output_0!" prefix.
      const size_t bang =
          n.rfind("onnx_node", 0) == 0 ? n.find('!') : std::string::npos;
      const std::string bare =
          bang == std::string::npos ? n : n.substr(bang + 1);
      scored.emplace_back(static_cast<int>(util::EditDistance(asked, bare)), n);
    }
    std::stable_sort(
        scored.begin(), scored.end(), [](const auto& x, const auto& y) {
          return x.first < y.first;
        });
    std::vector<std::string> nearest;
    for (size_t i = 0; i < std::min<size_t>(5, scored.size()); ++i) {
      nearest.push_back("\"" + scored[i].second + "\"");
    }
    out << "; nearest: " << Join(nearest);
  }
  std::vector<std::string> last;
  for (size_t i = names.size() > 6 ? names.size() - 6 : 0; i < names.size();
       ++i) {
    last.push_back("\"" + names[i] + "\"");
  }
  out << "; last: " << Join(last);
  return out.str();
}

std::string ShapeString(const cv::Mat& m) {
  std::string out;
  for (int i = 0; i < m.dims; ++i)
    out += (i ? " x " : "") + std::to_string(m.size[i]);
  return out;
}

// The pooling of a map on `grids` with the options' GeM / power / cell
// normalisation (the output layer's and extra_layer's share them).
FeatureMapPooling PoolingOf(const CnnFeatureOptions& options,
                            const std::vector<int>& grids) {
  FeatureMapPooling pooling;
  pooling.grids = grids;
  pooling.p = options.pool_p;
  pooling.power = options.pool_power;
  pooling.cell_l2 = options.pool_cell_l2;
  return pooling;
}

// Every g x g grid of `field` fits the C x H x W map `map` of `layer`.
void CheckGridsFit(const char* field,
                   const std::vector<int>& grids,
                   const cv::Mat& map,
                   const std::string& layer) {
  for (const int g : grids) {
    ARTIS_THROW_CHECK(g <= map.size[2] && g <= map.size[3],
                      "CnnFeatureOptions." << field << ": a " << g << " x " << g
                                           << " grid needs a map of at "
                                           << "least " << g << " x " << g
                                           << ", but layer \"" << layer
                                           << "\" gives " << ShapeString(map));
  }
}

// 8-bit gray/BGR/BGRA -> 8-bit BGR (no copy for BGR input).
cv::Mat ToBgr(const cv::Mat& frame, size_t index) {
  ARTIS_THROW_CHECK(!frame.empty(),
                    "CnnFeatureExtractor: frame " << index << " is empty");
  ARTIS_THROW_CHECK(frame.depth() == CV_8U,
                    "CnnFeatureExtractor: frame "
                        << index << " must be 8-bit (CV_8U), got depth "
                        << frame.depth());
  switch (frame.channels()) {
    case 3:
      return frame;
    case 1: {
      cv::Mat bgr;
      cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
      return bgr;
    }
    case 4: {
      cv::Mat bgr;
      cv::cvtColor(frame, bgr, cv::COLOR_BGRA2BGR);
      return bgr;
    }
    default:
      ARTIS_THROW_CHECK(false,
                        "CnnFeatureExtractor: frame "
                            << index << " has " << frame.channels()
                            << " channels; expected 1, 3 or 4");
  }
  return {};
}

}  // namespace

// ---------------------------------------------------------------------------
CnnFeatureOptions CnnFeatureOptions::Lite0() { return CnnFeatureOptions(); }

CnnFeatureOptions CnnFeatureOptions::ResNet152Torchvision(
    const std::string& model_path) {
  CnnFeatureOptions o;
  o.model_path = model_path;
  o.output_layer = "pool5";
  o.mean = cv::Scalar(0.485 * 255, 0.456 * 255, 0.406 * 255);
  o.std = cv::Scalar(0.229 * 255, 0.224 * 255, 0.225 * 255);
  o.swap_rb = true;
  return o;
}

CnnFeatureOptions CnnFeatureOptions::ResNet152Caffe(
    const std::string& caffemodel, const std::string& prototxt) {
  CnnFeatureOptions o;
  o.model_path = caffemodel;
  o.config_path = prototxt;
  o.framework = "caffe";
  o.output_layer = "pool5";
  o.mean = cv::Scalar(103.0626, 115.9029, 123.1516);
  o.std = cv::Scalar(1.0, 1.0, 1.0);
  o.swap_rb = false;
  return o;
}

bool CnnFeatureOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(
      framework.empty() ||
          std::find(Frameworks().begin(), Frameworks().end(), framework) !=
              Frameworks().end(),
      framework,
      "must be empty (infer from the extension) or one of " +
          Join(Frameworks()));
  ARTIS_CHECK_OPTION_GT(input_width, 0);
  ARTIS_CHECK_OPTION_LE(input_width, 8192);
  ARTIS_CHECK_OPTION_GT(input_height, 0);
  ARTIS_CHECK_OPTION_LE(input_height, 8192);
  ARTIS_CHECK_OPTION(
      std::isfinite(scale) && scale > 0, scale, "must be finite and > 0");
  for (int c = 0; c < 3; ++c) {
    ARTIS_CHECK_OPTION(std::isfinite(mean[c]), mean[c], "must be finite");
    ARTIS_CHECK_OPTION(
        std::isfinite(std[c]) && std[c] > 0, std[c], "must be finite and > 0");
  }
  ARTIS_CHECK_OPTION_GE(batch_size, 1);
  ARTIS_CHECK_OPTION_LE(batch_size, 1024);
  ARTIS_CHECK_OPTION(Lookup(Backends(), backend) >= 0,
                     backend,
                     "must be one of " + Keys(Backends()));
  ARTIS_CHECK_OPTION(Lookup(Targets(), target) >= 0,
                     target,
                     "must be one of " + Keys(Targets()));
  ARTIS_CHECK_OPTION_GE(threads, 0);
  ARTIS_CHECK_OPTION_GE(frame_stride, 1);
  for (const int g : pool_grids) {
    ARTIS_CHECK_OPTION(
        g >= 1 && g <= 64, g, "(in pool_grids) must be in [1, 64]");
  }
  if (!extra_layer.empty()) {
    ARTIS_CHECK_OPTION(!extra_pool_grids.empty(),
                       extra_pool_grids.size(),
                       "must be >= 1 (extra_pool_grids may not be empty "
                       "when extra_layer is set)");
  }
  for (const int g : extra_pool_grids) {
    ARTIS_CHECK_OPTION(
        g >= 1 && g <= 64, g, "(in extra_pool_grids) must be in [1, 64]");
  }
  ARTIS_CHECK_OPTION(std::isfinite(pool_p) && pool_p >= 1.0,
                     pool_p,
                     "must be finite and >= 1");
  ARTIS_CHECK_OPTION(std::isfinite(pool_power) && pool_power > 0.0,
                     pool_power,
                     "must be finite and > 0");
  ARTIS_CHECK_OPTION(
      convolution == "auto" || convolution == "opencv" || convolution == "blas",
      convolution,
      "must be \"auto\", \"opencv\" or \"blas\"");
  return true;
}

namespace {
std::mutex& ModelDirMutex() {
  static std::mutex mutex;
  return mutex;
}
std::vector<std::string>& RegisteredModelDirs() {
  static std::vector<std::string> dirs;
  return dirs;
}
}  // namespace

bool RegisterModelDir(const std::string& dir) {
  std::lock_guard<std::mutex> lock(ModelDirMutex());
  auto& dirs = RegisteredModelDirs();
  if (std::find(dirs.begin(), dirs.end(), dir) == dirs.end())
    dirs.push_back(dir);
  return true;
}

std::vector<std::string> ModelDirs() {
  std::vector<std::string> dirs;
  const char* env = std::getenv("ARTIS_MODEL_DIR");
  if (env != nullptr && *env != '\0') dirs.push_back(env);
  {
    std::lock_guard<std::mutex> lock(ModelDirMutex());
    for (const auto& d : RegisteredModelDirs()) dirs.push_back(d);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(
        (exe.parent_path().parent_path() / "share" / "artis" / "models")
            .string());
  }
#ifdef ARTIS_MODEL_DIR_INSTALLED
  dirs.push_back(ARTIS_MODEL_DIR_INSTALLED);
#endif
  dirs.push_back(ARTIS_MODEL_DIR_DEFAULT);
  return dirs;
}

std::string ModelDir() {
  const std::vector<std::string> dirs = ModelDirs();
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::is_directory(d, ec)) return d;
  }
  return dirs.front();
}

std::string ResolveModelPath(const std::string& path) {
  const std::string name = path.empty() ? kDefaultModel : path;
  std::vector<std::string> tried;
  if (!path.empty()) {
    if (fs::exists(path)) return fs::absolute(path).string();
    tried.push_back(path);
  }
  const fs::path p(name);
  if (p.is_relative()) {
    for (const auto& dir : ModelDirs()) {
      const fs::path candidate = fs::path(dir) / p;
      if (fs::exists(candidate)) return fs::absolute(candidate).string();
      tried.push_back(candidate.string());
    }
  }
  std::string hint = path.empty() || path == kDefaultModel
                         ? "; run scripts/export_models.py to create it"
                         : "";
  throw IoError("model file \"" + name + "\" not found (tried: " + Join(tried) +
                "; model folders: ARTIS_MODEL_DIR, the installed tree's "
                "share/artis/models, the build's models/)" +
                hint);
}

namespace {

// Preprocesses frames[begin, end) into an N x 3 x H x W float32 blob:
// value = scale * (pixel - mean[c]) / std[c]. No shared state.
cv::Mat MakeInputBlob(const CnnFeatureOptions& options,
                      const std::vector<cv::Mat>& frames,
                      size_t begin,
                      size_t end) {
  std::vector<cv::Mat> bgr;
  bgr.reserve(end - begin);
  for (size_t i = begin; i < end; ++i) bgr.push_back(ToBgr(frames[i], i));
  cv::Mat blob = cv::dnn::blobFromImages(
      bgr,
      1.0,
      cv::Size(options.input_width, options.input_height),
      cv::Scalar(),
      options.swap_rb,
      options.center_crop,
      CV_32F);
  const int n = blob.size[0];
  const int channels = blob.size[1];
  const size_t plane = static_cast<size_t>(blob.size[2]) * blob.size[3];
  float* data = blob.ptr<float>();
  for (int c = 0; c < channels; ++c) {
    const float alpha = static_cast<float>(options.scale / options.std[c]);
    const float beta =
        static_cast<float>(-options.mean[c] * options.scale / options.std[c]);
    for (int i = 0; i < n; ++i) {
      float* p = data + (static_cast<size_t>(i) * channels + c) * plane;
      for (size_t k = 0; k < plane; ++k) p[k] = p[k] * alpha + beta;
    }
  }
  return blob;
}

// Resolves the files of `options` and reads the network; throws IoError /
// invalid_argument naming the files.
cv::dnn::Net LoadNet(const CnnFeatureOptions& options,
                     std::string* model_path,
                     std::string* config_path) {
  *model_path = ResolveModelPath(options.model_path);
  config_path->clear();
  if (!options.config_path.empty())
    *config_path = ResolveModelPath(options.config_path);
  std::string framework = options.framework;
  if (framework.empty()) framework = FrameworkFromExtension(*model_path);
  if (framework.empty() && !config_path->empty()) {
    framework = FrameworkFromExtension(*config_path);
  }
  if (framework.empty()) {
    throw std::invalid_argument(
        "CnnFeatureOptions.framework: cannot infer the framework of \"" +
        *model_path +
        "\" from its extension (known: .onnx, .caffemodel/.prototxt, "
        ".pb/.pbtxt, "
        ".weights/.cfg, .t7/.net); set framework to one of " +
        Join(Frameworks()));
  }
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNet(*model_path, *config_path, framework);
  } catch (const cv::Exception& e) {
    throw IoError(
        "cannot read model \"" + *model_path + "\"" +
        (config_path->empty() ? "" : " with config \"" + *config_path + "\"") +
        " as " + framework + ": " + e.what());
  }
  if (net.empty()) {
    throw IoError("cannot read model \"" + *model_path + "\" as " + framework +
                  ": OpenCV returned an empty network");
  }
  return net;
}

// The cv::dnn name of the layer `requested` (option `field`) of the network
// with layer `names` (OpenCV's ONNX importer prefixes named nodes with
// "onnx_node!"); throws std::invalid_argument listing layers that exist.
std::string ResolveLayer(const std::vector<std::string>& names,
                         const std::string& requested,
                         const char* field,
                         const std::string& model_path) {
  auto has = [&](const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  std::string layer = requested;
  for (const char* prefix : {"onnx_node!", "onnx_node_output_0!"}) {
    if (!has(layer) && has(prefix + layer)) layer = prefix + layer;
  }
  if (!has(layer)) {
    throw std::invalid_argument(std::string("CnnFeatureOptions.") + field +
                                " = \"" + requested + "\" is not a layer of " +
                                model_path + "; it has " +
                                SummariseLayers(names, requested));
  }
  return layer;
}

}  // namespace

// ---------------------------------------------------------------------------
struct CnnFeatureExtractor::Impl {
  CnnFeatureOptions options;
  cv::dnn::Net net;
  std::string model_path;
  std::string config_path;
  std::string layer;
  int dim = 0;
  int blas_layers = 0;  // convolution layers on the BLAS path
  cv::Mat blob;         // the current network input
  // Spatial pooling of the layer's C x H x W map (pool_grids non-empty).
  bool pooled = false;
  FeatureMapPooling pooling;
  int map_channels = 0, map_height = 0, map_width = 0;
  // The extra layer (extra_layer non-empty): its resolved name, its map's
  // shape and pooling, and the floats of the output layer's part.
  std::string extra;
  FeatureMapPooling extra_pooling;
  int extra_channels = 0, extra_height = 0, extra_width = 0;
  int main_dim = 0;

  void MakeBlob(const std::vector<cv::Mat>& frames, size_t begin, size_t end) {
    blob = MakeInputBlob(options, frames, begin, end);
  }

  // Runs the network on `blob` and returns the output of `name`.
  cv::Mat Forward(const std::string& name) {
    net.setInput(blob);
    return net.forward(name);
  }

  // Forward on the current blob; copies one row per frame into out.
  void ForwardInto(float* out, int n) {
    std::vector<cv::Mat> results;
    try {
      net.setInput(blob);
      if (extra.empty()) {
        results.push_back(net.forward(layer));
      } else {
        net.forward(results, std::vector<cv::String>{layer, extra});
      }
    } catch (const cv::Exception& e) {
      throw std::invalid_argument(
          "CnnFeatureExtractor: forward of " + model_path + " to layer \"" +
          layer + "\"" + (extra.empty() ? "" : " and \"" + extra + "\"") +
          " failed for input " + ShapeString(blob) + ": " + e.what());
    }
    if (extra.empty()) {
      WritePart(results[0], n, out);
      return;
    }
    WritePart(results[0], n, out);
    const size_t map =
        static_cast<size_t>(extra_channels) * extra_height * extra_width;
    const cv::Mat& r = results[1];
    ARTIS_THROW_CHECK(r.size[0] == n && r.total() == n * map,
                      "CnnFeatureExtractor: extra_layer \""
                          << extra << "\" gave shape " << ShapeString(r)
                          << " for " << n << " frames; expected " << n << " x "
                          << extra_channels << " x " << extra_height << " x "
                          << extra_width);
    cv::Mat flat = r.isContinuous() ? r : r.clone();
    for (int i = 0; i < n; ++i) {
      float* row = out + static_cast<size_t>(i) * dim;
      PoolFeatureMap(flat.ptr<float>() + i * map,
                     extra_channels,
                     extra_height,
                     extra_width,
                     extra_pooling,
                     row + main_dim);
      // Each part L2-normalised, weight 1/2 (a zero part stays zero).
      NormalizePart(row, main_dim);
      NormalizePart(row + main_dim, dim - main_dim);
    }
  }

  static void NormalizePart(float* x, int d) {
    double ss = 0.0;
    for (int k = 0; k < d; ++k) ss += static_cast<double>(x[k]) * x[k];
    if (ss <= 0.0) return;
    const double s = std::sqrt(0.5 / ss);
    for (int k = 0; k < d; ++k) x[k] = static_cast<float>(x[k] * s);
  }

  // The output layer's part of n rows (main_dim floats each, row stride
  // dim) from its forward result.
  void WritePart(const cv::Mat& result, int n, float* out) {
    cv::Mat flat = result.isContinuous() ? result : result.clone();
    if (pooled) {
      const size_t map =
          static_cast<size_t>(map_channels) * map_height * map_width;
      ARTIS_THROW_CHECK(result.size[0] == n && result.total() == n * map,
                        "CnnFeatureExtractor: layer \""
                            << layer << "\" gave shape " << ShapeString(result)
                            << " for " << n << " frames; expected " << n
                            << " x " << map_channels << " x " << map_height
                            << " x " << map_width);
      for (int i = 0; i < n; ++i) {
        PoolFeatureMap(flat.ptr<float>() + i * map,
                       map_channels,
                       map_height,
                       map_width,
                       pooling,
                       out + static_cast<size_t>(i) * dim);
      }
      return;
    }
    ARTIS_THROW_CHECK(
        result.size[0] == n && static_cast<int>(result.total()) == n * main_dim,
        "CnnFeatureExtractor: layer \""
            << layer << "\" gave shape " << ShapeString(result) << " for " << n
            << " frames; expected " << n << " x " << main_dim);
    for (int i = 0; i < n; ++i) {
      std::copy(flat.ptr<float>() + static_cast<size_t>(i) * main_dim,
                flat.ptr<float>() + static_cast<size_t>(i + 1) * main_dim,
                out + static_cast<size_t>(i) * dim);
    }
  }
};

CnnFeatureExtractor::CnnFeatureExtractor(const CnnFeatureOptions& options)
    : impl_(std::make_unique<Impl>()) {
  ThrowIfInvalid(options, "CnnFeatureOptions");
  Impl& m = *impl_;
  m.options = options;
  // The BLAS convolution is registered while the net is loaded and set up
  // (cv::dnn creates its layer instances then); see blas_convolution.h.
  internal::ConvolutionMode conv_mode = internal::ConvolutionMode::kOpenCv;
  if (options.convolution == "blas") {
    ARTIS_THROW_CHECK(HasBlas(),
                      "CnnFeatureOptions.convolution = \"blas\", but this "
                      "build of ARTiS has no OpenBLAS (use \"auto\" or "
                      "\"opencv\", or rebuild with libopenblas-dev)");
    conv_mode = internal::ConvolutionMode::kBlas;
  } else if (options.convolution == "auto") {
    conv_mode = internal::ConvolutionMode::kAuto;
  }
  if (options.backend != "opencv" || options.target != "cpu")
    conv_mode = internal::ConvolutionMode::kOpenCv;
  std::optional<internal::ScopedBlasConvolution> blas_conv;
  blas_conv.emplace(conv_mode);
  m.net = LoadNet(options, &m.model_path, &m.config_path);
  if (options.threads > 0) cv::setNumThreads(options.threads);

  const int backend = Lookup(Backends(), options.backend);
  const int target = Lookup(Targets(), options.target);
  const auto available =
      cv::dnn::getAvailableTargets(static_cast<cv::dnn::Backend>(backend));
  if (std::find(available.begin(), available.end(), target) ==
      available.end()) {
    std::vector<std::string> names;
    for (const auto& [name, value] : Targets()) {
      if (std::find(available.begin(), available.end(), value) !=
          available.end()) {
        names.push_back(name);
      }
    }
    throw std::invalid_argument(
        "CnnFeatureOptions.target = \"" + options.target +
        "\" is not available with backend \"" + options.backend +
        "\" in this OpenCV build (available: " +
        (names.empty() ? "none" : Join(names)) + ")");
  }
  m.net.setPreferableBackend(backend);
  m.net.setPreferableTarget(target);

  const std::vector<std::string> names = m.net.getLayerNames();
  // A probe frame: a mid-grey image at the input size.
  const std::vector<cv::Mat> probe = {cv::Mat(options.input_height,
                                              options.input_width,
                                              CV_8UC3,
                                              cv::Scalar::all(128))};
  m.MakeBlob(probe, 0, 1);
  auto input_failure = [&](const cv::Exception& e) {
    return std::invalid_argument(
        "CnnFeatureExtractor: " + m.model_path + " cannot run at input " +
        ShapeString(m.blob) + " (CnnFeatureOptions.input_width = " +
        std::to_string(options.input_width) +
        ", input_height = " + std::to_string(options.input_height) +
        "; ImageNet models expect 224 x 224): " + e.what());
  };

  if (options.output_layer.empty()) {
    // The last pooling layer with a 1 x 1 spatial output.
    std::vector<std::string> pools;
    for (const auto& name : names) {
      if (m.net.getLayer(m.net.getLayerId(name))->type == "Pooling")
        pools.push_back(name);
    }
    if (!pools.empty()) {
      std::vector<cv::Mat> outs;
      try {
        m.net.setInput(m.blob);
        m.net.forward(outs, pools);
      } catch (const cv::Exception& e) {
        throw input_failure(e);
      }
      for (size_t i = pools.size(); i-- > 0;) {
        const cv::Mat& o = outs[i];
        if (o.dims == 4 && o.size[2] == 1 && o.size[3] == 1) {
          m.layer = pools[i];
          break;
        }
      }
    }
    if (m.layer.empty()) {
      throw std::invalid_argument(
          "CnnFeatureExtractor: " + m.model_path +
          " has no global pooling layer (Pooling with a 1 x 1 output); "
          "set CnnFeatureOptions.output_layer. The network has " +
          SummariseLayers(names, ""));
    }
    if (!options.pool_grids.empty()) {
      // Spatial pooling replaces the global pool: its input map.
      const auto inputs = m.net.getLayerInputs(m.net.getLayerId(m.layer));
      ARTIS_THROW_CHECK(inputs.size() == 1 && inputs[0] != nullptr,
                        "CnnFeatureExtractor: the global pool \""
                            << m.layer << "\" of " << m.model_path << " has "
                            << inputs.size()
                            << " inputs; set CnnFeatureOptions.output_layer "
                               "to the map to pool");
      m.layer = inputs[0]->name;
    }
  } else {
    m.layer =
        ResolveLayer(names, options.output_layer, "output_layer", m.model_path);
  }

  // A forward pass to a layer; OpenCV's errors become input_failure's.
  const auto forward = [&](const std::string& layer) {
    try {
      return m.Forward(layer);
    } catch (const cv::Exception& e) {
      throw input_failure(e);
    }
  };
  const cv::Mat out = forward(m.layer);
  ARTIS_THROW_CHECK(out.dims >= 1 && out.size[0] == 1 && out.total() > 0,
                    "CnnFeatureExtractor: layer \""
                        << m.layer << "\" of " << m.model_path
                        << " gave an empty or unbatched output "
                        << ShapeString(out));
  ARTIS_THROW_CHECK(
      out.depth() == CV_32F,
      "CnnFeatureExtractor: layer \"" << m.layer << "\" output is not float32");
  m.dim = static_cast<int>(out.total());
  if (!options.pool_grids.empty()) {
    ARTIS_THROW_CHECK(
        out.dims == 4,
        "CnnFeatureOptions.pool_grids needs a C x H x W map, but layer \""
            << m.layer << "\" of " << m.model_path << " gives "
            << ShapeString(out));
    m.pooled = true;
    m.pooling = PoolingOf(options, options.pool_grids);
    m.map_channels = out.size[1];
    m.map_height = out.size[2];
    m.map_width = out.size[3];
    m.dim = m.map_channels * PoolingCells(m.pooling.grids);
    CheckGridsFit("pool_grids", m.pooling.grids, out, m.layer);
  }
  m.main_dim = m.dim;
  if (!options.extra_layer.empty()) {
    m.extra =
        ResolveLayer(names, options.extra_layer, "extra_layer", m.model_path);
    const cv::Mat e = forward(m.extra);
    ARTIS_THROW_CHECK(e.dims == 4 && e.size[0] == 1 && e.depth() == CV_32F,
                      "CnnFeatureOptions.extra_layer = \""
                          << options.extra_layer << "\" needs a float32 C x H "
                          << "x W map, but layer \"" << m.extra << "\" of "
                          << m.model_path << " gives " << ShapeString(e));
    m.extra_pooling = PoolingOf(options, options.extra_pool_grids);
    m.extra_channels = e.size[1];
    m.extra_height = e.size[2];
    m.extra_width = e.size[3];
    CheckGridsFit("extra_pool_grids", m.extra_pooling.grids, e, m.extra);
    m.dim = m.main_dim + m.extra_channels * PoolingCells(m.extra_pooling.grids);
  }
  blas_conv.reset();
  m.blas_layers = internal::CountBlasConvolutions(m.net);
}

int CnnFeatureExtractor::blas_convolution_layers() const {
  return impl_->blas_layers;
}

CnnFeatureExtractor::~CnnFeatureExtractor() = default;
CnnFeatureExtractor::CnnFeatureExtractor(CnnFeatureExtractor&&) noexcept =
    default;
CnnFeatureExtractor& CnnFeatureExtractor::operator=(
    CnnFeatureExtractor&&) noexcept = default;

void CnnFeatureExtractor::Extract(const cv::Mat& frame, float* out) {
  ARTIS_THROW_CHECK(out != nullptr,
                    "CnnFeatureExtractor::Extract: out is null");
  const std::vector<cv::Mat> one = {frame};
  impl_->MakeBlob(one, 0, 1);
  impl_->ForwardInto(out, 1);
}

void CnnFeatureExtractor::MakeInput(const std::vector<cv::Mat>& frames,
                                    cv::Mat* input) const {
  ARTIS_THROW_CHECK(input != nullptr,
                    "CnnFeatureExtractor::MakeInput: input is null");
  ARTIS_THROW_CHECK(!frames.empty(),
                    "CnnFeatureExtractor::MakeInput: no frames");
  *input = MakeInputBlob(impl_->options, frames, 0, frames.size());
}

void CnnFeatureExtractor::ExtractInput(const cv::Mat& input, float* out) {
  ARTIS_THROW_CHECK(out != nullptr,
                    "CnnFeatureExtractor::ExtractInput: out is null");
  const Impl& m = *impl_;
  ARTIS_THROW_CHECK(
      input.dims == 4 && input.type() == CV_32F && input.size[1] == 3 &&
          input.size[2] == m.options.input_height &&
          input.size[3] == m.options.input_width,
      "CnnFeatureExtractor::ExtractInput: input must be an N x 3 x "
          << m.options.input_height << " x " << m.options.input_width
          << " float32 blob (from MakeInput), got " << ShapeString(input));
  impl_->blob = input;
  impl_->ForwardInto(out, input.size[0]);
}

namespace {

// Rows of a sequence of `n` frames from the rows computed on frames 0, k,
// 2k, ... (k = stride): row t is computed row t / k.
void HoldRows(const float* computed, int n, int stride, int d, float* out) {
  for (int t = n - 1; t >= 0; --t) {
    const float* src = computed + static_cast<size_t>(t / stride) * d;
    float* dst = out + static_cast<size_t>(t) * d;
    if (src != dst) std::copy(src, src + d, dst);
  }
}

}  // namespace

void CnnFeatureExtractor::ExtractBatch(const std::vector<cv::Mat>& frames,
                                       Descriptors* features) {
  ARTIS_THROW_CHECK(features != nullptr,
                    "CnnFeatureExtractor::ExtractBatch: features is null");
  const int stride = impl_->options.frame_stride;
  std::vector<cv::Mat> strided;
  const std::vector<cv::Mat>* run = &frames;
  if (stride > 1) {
    for (size_t t = 0; t < frames.size(); t += stride)
      strided.push_back(frames[t]);
    run = &strided;
  }
  features->resize(static_cast<Eigen::Index>(frames.size()), impl_->dim);
  const size_t batch = static_cast<size_t>(impl_->options.batch_size);
  for (size_t begin = 0; begin < run->size(); begin += batch) {
    const size_t end = std::min(run->size(), begin + batch);
    impl_->MakeBlob(*run, begin, end);
    impl_->ForwardInto(features->data() + begin * impl_->dim,
                       static_cast<int>(end - begin));
  }
  // The computed rows are the first ones; spread them (back to front, so
  // that no row is overwritten before it is read).
  if (stride > 1) {
    HoldRows(features->data(),
             static_cast<int>(frames.size()),
             stride,
             impl_->dim,
             features->data());
  }
}

void CnnFeatureExtractor::ExtractSource(io::VideoSource* source,
                                        Descriptors* features,
                                        bool show_progress) {
  ARTIS_THROW_CHECK(source != nullptr,
                    "CnnFeatureExtractor::ExtractSource: source is null");
  ARTIS_THROW_CHECK(features != nullptr,
                    "CnnFeatureExtractor::ExtractSource: features is null");
  const int expected = source->frame_count();
  Progress progress("cnn features", std::max(expected, 0), show_progress);
  const size_t batch = static_cast<size_t>(impl_->options.batch_size);
  const size_t d = static_cast<size_t>(impl_->dim);
  const size_t stride = static_cast<size_t>(impl_->options.frame_stride);
  std::vector<float> rows;  // the computed rows (frames 0, k, 2k, ...)
  if (expected > 0) rows.reserve((expected + stride - 1) / stride * d);
  std::vector<cv::Mat> frames;
  frames.reserve(batch);
  size_t read = 0, computed = 0;
  bool more = true;
  while (more) {
    frames.clear();
    while (frames.size() < batch) {
      cv::Mat frame;
      if (!source->Read(&frame)) {
        more = false;
        break;
      }
      if (read++ % stride == 0) frames.push_back(std::move(frame));
    }
    if (frames.empty()) break;
    impl_->MakeBlob(frames, 0, frames.size());
    rows.resize((computed + frames.size()) * d);
    impl_->ForwardInto(rows.data() + computed * d,
                       static_cast<int>(frames.size()));
    computed += frames.size();
    progress.Update(static_cast<int64_t>(read));
  }
  progress.Finish();
  features->resize(static_cast<Eigen::Index>(read), impl_->dim);
  if (read > 0) {
    HoldRows(rows.data(),
             static_cast<int>(read),
             static_cast<int>(stride),
             impl_->dim,
             features->data());
  }
}

int CnnFeatureExtractor::dim() const { return impl_->dim; }
const std::string& CnnFeatureExtractor::output_layer() const {
  return impl_->layer;
}
const std::string& CnnFeatureExtractor::model_path() const {
  return impl_->model_path;
}
const std::string& CnnFeatureExtractor::config_path() const {
  return impl_->config_path;
}
std::vector<std::string> CnnFeatureExtractor::LayerNames() const {
  return impl_->net.getLayerNames();
}
std::vector<std::string> CnnFeatureExtractor::DescribeLayers(
    const CnnFeatureOptions& options) {
  ThrowIfInvalid(options, "CnnFeatureOptions");
  std::string model_path, config_path;
  const cv::dnn::Net net = LoadNet(options, &model_path, &config_path);
  std::vector<std::string> out;
  for (const auto& name : net.getLayerNames()) {
    out.push_back(name + " (" + net.getLayer(net.getLayerId(name))->type + ")");
  }
  return out;
}

const CnnFeatureOptions& CnnFeatureExtractor::options() const {
  return impl_->options;
}

}  // namespace artis::deep
