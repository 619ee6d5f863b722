// Bindings of the deep module: frame features and temporal rank pooling.
#include <pybind11/eigen.h>

#include <memory>

#include "artis/deep/cnn_features.h"
#include "artis/deep/cnn_frame_features.h"
#include "artis/deep/rank_pooling.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/io/video_source.h"
#include "bindings.h"
#include "options_class.h"

namespace artis::python {
namespace {

// ---- CNN frame features (artis/deep/cnn_features.h) -------------------------

// Options from an optional CnnFeatureOptions plus keyword overrides (any
// field name; "model" and "layer" as short names).
deep::CnnFeatureOptions MakeOptions(const py::object& options,
                                    const std::string& model,
                                    const std::string& layer,
                                    const py::kwargs& kwargs) {
  deep::CnnFeatureOptions o;
  if (!options.is_none())
    o = CastArg<deep::CnnFeatureOptions>(options,
                                         "options (a CnnFeatureOptions)");
  if (!model.empty()) o.model_path = model;
  if (!layer.empty()) o.output_layer = layer;
  py::object obj = py::cast(o);
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (!py::hasattr(obj, key.c_str()) || key.rfind("_", 0) == 0 ||
        key == "check") {
      throw py::type_error(
          "cnn_features() got an unexpected keyword argument '" + key +
          "' (use a CnnFeatureOptions field name)");
    }
    py::setattr(obj, key.c_str(), item.second);
  }
  return obj.cast<deep::CnnFeatureOptions>();
}

void BindCnnFeatures(py::module_& m) {
  // The class from the options' one description (options_class.h):
  // attributes, to_dict() / from_dict(), check(), keyword construction.
  BindOptionsClass<deep::CnnFeatureOptions>(
      m,
      "CnnFeatureOptions",
      "How frames become CNN features through cv::dnn (defaults: the embedded "
      "EfficientNet-Lite0, its global-average-pool layer, RGB, (x - 127) / "
      "128, centre crop 224 x 224). Input value = scale * (pixel - mean[c]) / "
      "std[c] (the --features.cnn.* flags).")
      .def_static("lite0",
                  &deep::CnnFeatureOptions::Lite0,
                  "Preset of the embedded Lite0.")
      .def_static("resnet152_torchvision",
                  &deep::CnnFeatureOptions::ResNet152Torchvision,
                  py::arg("model_path") = "resnet152.onnx",
                  "Preset of ResNet-152 exported from torchvision weights "
                  "(layer pool5).")
      .def_static("resnet152_caffe",
                  &deep::CnnFeatureOptions::ResNet152Caffe,
                  py::arg("caffemodel") = "ResNet-152-model.caffemodel",
                  py::arg("prototxt") = "ResNet-152-deploy.prototxt",
                  "Preset of the paper's Caffe ResNet-152 (BGR, mean "
                  "subtraction, pool5).");

  m.def("model_dir", &deep::ModelDir, "Folder bare model names resolve in.");
  m.def("resolve_model_path",
        &deep::ResolveModelPath,
        py::arg("path") = "",
        "Absolute path of a model file (bare names looked up in model_dir()); "
        "raises IoError naming the paths tried.");

  m.def(
      "cnn_layers",
      [](const std::string& model,
         const py::object& options,
         const py::kwargs& kwargs) {
        const deep::CnnFeatureOptions o =
            MakeOptions(options, model, "", kwargs);
        py::gil_scoped_release release;
        return deep::CnnFeatureExtractor::DescribeLayers(o);
      },
      py::arg("model") = "",
      py::arg("options") = py::none(),
      "'name (type)' of every layer of a model as cv::dnn names them, to "
      "choose `layer`.");

  m.def(
      "cnn_features",
      [](const py::object& frames,
         const std::string& model,
         const std::string& layer,
         const py::object& options,
         int start_frame,
         int end_frame,
         int stride,
         bool progress,
         const py::kwargs& kwargs) {
        const deep::CnnFeatureOptions o =
            MakeOptions(options, model, layer, kwargs);
        Descriptors features;
        // A video source: a path, a list of paths, or an artis.VideoSource.
        std::unique_ptr<io::VideoSource> owned;
        io::VideoSource* source = nullptr;
        if (py::isinstance<io::VideoSource>(frames)) {
          source = frames.cast<io::VideoSource*>();
        } else if (py::isinstance<py::str>(frames) ||
                   py::hasattr(frames, "__fspath__") ||
                   (py::isinstance<py::list>(frames) && py::len(frames) > 0 &&
                    py::isinstance<py::str>(frames.cast<py::list>()[0]))) {
          io::VideoSourceOptions vo;
          vo.start_frame = start_frame;
          vo.end_frame = end_frame;
          vo.stride = stride;
          if (py::isinstance<py::list>(frames)) {
            owned =
                io::VideoSource::Open(CastArg<std::vector<std::string>>(
                                          frames, "frames (a list of paths)"),
                                      vo);
          } else {
            owned =
                io::VideoSource::Open(py::str(frames).cast<std::string>(), vo);
          }
          source = owned.get();
        }
        if (source != nullptr) {
          py::gil_scoped_release release;
          deep::CnnFeatureExtractor net(o);
          net.ExtractSource(source, &features, progress);
        } else {
          // Images: an (N, H, W, C) or (N, H, W) uint8 array, or a sequence of
          // (H, W[, C]) uint8 arrays. Views stay valid: the arrays are held
          // by `keep` while the GIL is released.
          std::vector<py::array> keep;
          std::vector<cv::Mat> images;
          if (py::isinstance<py::array>(frames)) {
            py::array a = py::array::ensure(frames, py::array::c_style);
            if (!a || (a.ndim() != 3 && a.ndim() != 4)) {
              throw std::invalid_argument(
                  "frames: an image array must be (N, H, W, C) or (N, H, W); "
                  "pass a single "
                  "image as [image]");
            }
            keep.push_back(a);
            for (py::ssize_t i = 0; i < a.shape(0); ++i) {
              py::array one = a[py::int_(i)].cast<py::array>();
              keep.push_back(one);
              images.push_back(ImageView(one, "frames[i]"));
            }
          } else {
            for (const auto& item : frames) {
              py::array one = py::array::ensure(item, py::array::c_style);
              if (!one)
                throw std::invalid_argument(
                    "frames: every item must be an image array");
              keep.push_back(one);
              images.push_back(ImageView(one, "frames[i]"));
            }
          }
          py::gil_scoped_release release;
          deep::CnnFeatureExtractor net(o);
          net.ExtractBatch(images, &features);
        }
        return ToNumpy(features);
      },
      py::arg("frames"),
      py::arg("model") = "",
      py::arg("layer") = "",
      py::arg("options") = py::none(),
      py::arg("start_frame") = 0,
      py::arg("end_frame") = -1,
      py::arg("stride") = 1,
      py::arg("progress") = false,
      R"(CNN features of frames through cv::dnn -> (n, d) float32.

frames: a video source (path, image folder, clip list .txt, list of paths, or
  an artis.VideoSource; start_frame/end_frame/stride apply to paths), or
  images: an (N, H, W, 3|4) / (N, H, W) uint8 array or a list of uint8 images
  (BGR, as OpenCV reads them).
model: model file or bare name in model_dir() ('' = efficientnet_lite0.onnx).
layer: output layer ('' = the global average pool: 'pool' in Lite0, 'pool5'
  in ResNet-152).
options: a CnnFeatureOptions; further keyword arguments set its fields
  (e.g. batch_size=8, swap_rb=False, mean=(103.06, 115.90, 123.15)).
Raises artis.IoError for missing/unreadable models, ValueError for unknown
layers (listing existing ones) and bad options. The GIL is released.)");
}

// ---- Temporal rank pooling (artis/deep/rank_pooling.h) ----------------------

// Enum names: the one table of each enum (rank_pooling.h).
deep::RankPoolingNonlinearity ParseNonlinearity(const std::string& name) {
  return util::EnumFromString<deep::RankPoolingNonlinearity>(name,
                                                             "nonlinearity");
}

deep::RankPoolingSolver ParseSolver(const std::string& name) {
  return util::EnumFromString<deep::RankPoolingSolver>(name, "solver");
}

deep::ApproximateRankPoolingInput ParseApproximateInput(
    const std::string& name) {
  // "raw": this keyword's spelling before the one table ("raw_frames").
  return util::EnumFromString<deep::ApproximateRankPoolingInput>(
      name == "raw" ? "raw_frames" : name, "approximate_input");
}

deep::RankPoolingOptions MakeRankPoolingOptions(
    double C,
    double epsilon,
    const std::string& nonlinearity,
    bool reverse,
    const std::string& solver,
    const std::string& approximate_input,
    bool solve_in_span,
    double tolerance,
    int max_iterations) {
  deep::RankPoolingOptions options;
  options.C = C;
  options.epsilon = epsilon;
  options.nonlinearity = ParseNonlinearity(nonlinearity);
  options.reverse = reverse;
  options.solver = ParseSolver(solver);
  options.approximate_input = ParseApproximateInput(approximate_input);
  options.solve_in_span = solve_in_span;
  options.tolerance = tolerance;
  options.max_iterations = max_iterations;
  return options;
}

Eigen::MatrixXd ToMatrixXd(const py::array& array, const char* name) {
  auto a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          array);
  if (!a || a.ndim() != 2)
    throw std::invalid_argument(std::string(name) + " must be a 2-D array");
  Eigen::MatrixXd out(a.shape(0), a.shape(1));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) out(i, j) = r(i, j);
  return out;
}

void BindRankPooling(py::module_& m) {
  m.def(
      "rank_pool",
      [](const py::array& X,
         double C,
         double epsilon,
         const std::string& nonlinearity,
         bool reverse,
         const std::string& solver,
         const std::string& approximate_input,
         bool solve_in_span,
         double tolerance,
         int max_iterations) {
        const deep::RankPoolingOptions options =
            MakeRankPoolingOptions(C,
                                   epsilon,
                                   nonlinearity,
                                   reverse,
                                   solver,
                                   approximate_input,
                                   solve_in_span,
                                   tolerance,
                                   max_iterations);
        const Descriptors d = ToDescriptors(X, "X");
        Eigen::VectorXf u;
        {
          py::gil_scoped_release release;
          u = deep::RankPool(d, options);
        }
        return u;
      },
      py::arg("X"),
      py::arg("C") = 1.0,
      py::arg("epsilon") = 0.1,
      py::arg("nonlinearity") = "ssr",
      py::arg("reverse") = true,
      py::arg("solver") = "ceres",
      py::arg("approximate_input") = "raw",
      py::arg("solve_in_span") = true,
      py::arg("tolerance") = 1e-10,
      py::arg("max_iterations") = 100,
      R"doc(Temporal rank pooling of one clip X (T x D) into a vector.

VideoDarwin (solver="ceres"): time-varying mean, non-linearity ("ssr" signed
square root, "none", "tanh", "root_expand"), row L2 normalisation, then the
L2-regularised L2-loss epsilon-SVR without bias
min_w 1/2 ||w||^2 + C sum_t max(0, |t - w.v_t| - epsilon)^2, solved with Ceres.
reverse=True appends the solution on the reversed clip (2D entries).
solver="approximate": Bilen's closed form sum_t alpha_t x_t on the raw frames
(approximate_input="raw") or beta_t = 2t-T-1 on the preprocessed rows
("preprocessed"). Returns float32 (D or 2D; doubled dims for root_expand).)doc");

  m.def(
      "rank_pool_sequence",
      [](const py::array& X,
         int window,
         int stride,
         bool include_last_window,
         bool warm_start,
         double C,
         double epsilon,
         const std::string& nonlinearity,
         bool reverse,
         const std::string& solver,
         const std::string& approximate_input,
         bool solve_in_span,
         double tolerance,
         int max_iterations) {
        deep::RankPoolingOptions options =
            MakeRankPoolingOptions(C,
                                   epsilon,
                                   nonlinearity,
                                   reverse,
                                   solver,
                                   approximate_input,
                                   solve_in_span,
                                   tolerance,
                                   max_iterations);
        options.window = window;
        options.stride = stride;
        options.include_last_window = include_last_window;
        options.warm_start = warm_start;
        const Descriptors d = ToDescriptors(X, "X");
        Descriptors pooled;
        {
          py::gil_scoped_release release;
          pooled = deep::RankPoolSequence(d, options);
        }
        return ToNumpy(pooled);
      },
      py::arg("X"),
      py::arg("window") = deep::RankPoolingOptions().window,
      py::arg("stride") = 1,
      py::arg("include_last_window") = false,
      py::arg("warm_start") = true,
      py::arg("C") = 1.0,
      py::arg("epsilon") = 0.1,
      py::arg("nonlinearity") = "ssr",
      py::arg("reverse") = true,
      py::arg("solver") = "ceres",
      py::arg("approximate_input") = "raw",
      py::arg("solve_in_span") = true,
      py::arg("tolerance") = 1e-10,
      py::arg("max_iterations") = 100,
      R"doc(Sliding-window rank pooling of X (n x D): row i pools frames
[i*stride, i*stride + window). With stride 1 this is the paper's
p_1 ... p_{n-W} (n - W rows; n - W + 1 with include_last_window). warm_start
starts each window from the previous solution (sequential); without it the
windows run in parallel. Other arguments as in rank_pool.)doc");

  m.def(
      "rank_pool_preprocess",
      [](const py::array& X, const std::string& nonlinearity) {
        deep::RankPoolingOptions options;
        options.nonlinearity = ParseNonlinearity(nonlinearity);
        return deep::RankPoolingPreprocess(ToDescriptors(X, "X"), options);
      },
      py::arg("X"),
      py::arg("nonlinearity") = "ssr",
      "VideoDarwin steps 1-3 on X (T x D): time-varying mean, non-linearity, "
      "row "
      "L2 normalisation. Returns float64 T x D (T x 2D for root_expand).");

  m.def(
      "rank_svr",
      [](const py::array& V,
         double C,
         double epsilon,
         bool solve_in_span,
         double tolerance,
         int max_iterations) {
        deep::RankPoolingOptions options;
        options.C = C;
        options.epsilon = epsilon;
        options.solve_in_span = solve_in_span;
        options.tolerance = tolerance;
        options.max_iterations = max_iterations;
        const Eigen::MatrixXd v = ToMatrixXd(V, "V");
        py::gil_scoped_release release;
        return deep::SolveRankSvr(v, options);
      },
      py::arg("V"),
      py::arg("C") = 1.0,
      py::arg("epsilon") = 0.1,
      py::arg("solve_in_span") = true,
      py::arg("tolerance") = 1e-10,
      py::arg("max_iterations") = 100,
      "Ceres solve of min_w 1/2||w||^2 + C sum_t max(0, |t - w.v_t| - "
      "epsilon)^2 "
      "(t = 1..T) on given rows V (T x K). Returns float64 w (K).");

  m.def("approximate_rank_pooling_weights",
        &deep::ApproximateRankPoolingWeights,
        py::arg("T"),
        "Bilen's alpha_t = 2(T-t+1) - (T+1)(H_T - H_{t-1}), t = 1..T (1 when T "
        "= 1).");
}

}  // namespace

void BindDeep(py::module_& m) {
  // extract_features(..., method="cnn") and FeatureExtractor("cnn").
  deep::RegisterCnnFrameFeatures();
  // extract_features(..., method="hands") and FeatureExtractor("hands").
  hands::RegisterHandFrameFeatures();
  BindCnnFeatures(m);
  BindRankPooling(m);
}

}  // namespace artis::python
