// Bindings of the features module. Thin: numpy in/out, GIL released around
// the C++ work.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/features/fast_hessian.h"
#include "artis/features/feature_cache.h"
#include "artis/features/feature_histogram.h"
#include "artis/features/keypoint_detector.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/util/progress.h"
#include "artis/util/version.h"
#include "bindings.h"

namespace artis::python {

namespace {

// ======================================================================
// Keypoint detection and feature histogram (branch `surf`).
// ======================================================================

/// (N, 6) float64 [x, y, size, response, octave, class_id].
py::array_t<double> KeypointsToNumpy(const std::vector<cv::KeyPoint>& kps) {
  py::array_t<double> out(
      {static_cast<py::ssize_t>(kps.size()), py::ssize_t{6}});
  auto r = out.mutable_unchecked<2>();
  for (size_t i = 0; i < kps.size(); ++i) {
    r(i, 0) = kps[i].pt.x;
    r(i, 1) = kps[i].pt.y;
    r(i, 2) = kps[i].size;
    r(i, 3) = kps[i].response;
    r(i, 4) = kps[i].octave;
    r(i, 5) = kps[i].class_id;
  }
  return out;
}

/// (N, >=2) array of x, y -> points (copy).
std::vector<cv::Point2f> PointsFromNumpy(const py::array& array,
                                         const char* name) {
  auto a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          array);
  if (!a || a.ndim() != 2 || a.shape(1) < 2) {
    throw std::invalid_argument(
        std::string(name) +
        " must be an (N, >=2) array whose first columns are x, y");
  }
  std::vector<cv::Point2f> out(a.shape(0));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    out[i] =
        cv::Point2f(static_cast<float>(r(i, 0)), static_cast<float>(r(i, 1)));
  }
  return out;
}

py::array_t<double> DetectSurf(const py::array& image,
                               double hessian_threshold,
                               int n_octaves,
                               int n_octave_layers) {
  const cv::Mat view = ImageView(image, "image");
  features::FastHessianOptions options;
  options.hessian_threshold = hessian_threshold;
  options.n_octaves = n_octaves;
  options.n_octave_layers = n_octave_layers;
  std::vector<cv::KeyPoint> kps;
  {
    py::gil_scoped_release release;
    features::FastHessianDetector detector(options);
    detector.Detect(view, &kps);
  }
  return KeypointsToNumpy(kps);
}

py::array_t<double> DetectKeypoints(const py::array& image,
                                    const std::string& detector,
                                    double hessian_threshold,
                                    int n_octaves,
                                    int n_octave_layers,
                                    int fast_threshold,
                                    int max_keypoints) {
  const cv::Mat view = ImageView(image, "image");
  features::KeypointDetectorOptions options;
  options.type = features::DetectorTypeFromString(detector);
  options.hessian_threshold = hessian_threshold;
  options.n_octaves = n_octaves;
  options.n_octave_layers = n_octave_layers;
  options.fast_threshold = fast_threshold;
  options.max_keypoints = max_keypoints;
  std::vector<cv::KeyPoint> kps;
  {
    py::gil_scoped_release release;
    auto d = features::KeypointDetector::Create(options);
    d->Detect(view, &kps);
  }
  return KeypointsToNumpy(kps);
}

py::array_t<float> FeatureHistogramPy(const py::array& keypoints,
                                      std::pair<int, int> frame_size,
                                      int grid_cols,
                                      int grid_rows,
                                      int working_width,
                                      int working_height,
                                      int patch_size,
                                      bool normalize) {
  const std::vector<cv::Point2f> points =
      PointsFromNumpy(keypoints, "keypoints");
  features::FeatureHistogramOptions options;
  options.grid_cols = grid_cols;
  options.grid_rows = grid_rows;
  options.working_width = working_width;
  options.working_height = working_height;
  options.patch_size = patch_size;
  options.normalize = normalize;
  features::FeatureHistogram h;
  features::ComputeFeatureHistogram(
      points, cv::Size(frame_size.first, frame_size.second), options, &h);
  return ToNumpy(h);
}

void BindKeypointsAndHistogram(py::module_& m) {
  m.def("detect_surf",
        &DetectSurf,
        py::arg("image"),
        py::arg("hessian_threshold") = 100.0,
        py::arg("n_octaves") = 4,
        py::arg("n_octave_layers") = 3,
        R"doc(Fast-Hessian (SURF) keypoints, identical to OpenCV 4.6's
xfeatures2d SURF::detect.

image: uint8 array H x W (gray) or H x W x 3 (BGR) / x 4 (BGRA); colour is
converted with cvtColor BGR2GRAY as OpenCV does.
Returns an (N, 6) float64 array [x, y, size, response, octave, class_id]
sorted like OpenCV (by response, descending); class_id is the sign of the
Hessian trace (-1 for bright blobs, +1 for dark ones).
Raises ValueError on bad options or images.)doc");
  m.def("detect_keypoints",
        &DetectKeypoints,
        py::arg("image"),
        py::arg("detector") = "fast",
        py::arg("hessian_threshold") = 100.0,
        py::arg("n_octaves") = 4,
        py::arg("n_octave_layers") = 3,
        py::arg("fast_threshold") = 10,
        py::arg("max_keypoints") = 5000,
        R"doc(Keypoints of any supported detector as an (N, 6) float64 array
[x, y, size, response, octave, class_id].

detector: "surf" (ARTiS's own Fast-Hessian), "opencv-surf" (only where built
with non-free xfeatures2d), "fast", "orb", "agast", "gftt". SURF uses
hessian_threshold / n_octaves / n_octave_layers, FAST and AGAST
fast_threshold, ORB and GFTT max_keypoints. Colour input is converted to
gray with cvtColor BGR2GRAY first.)doc");
  m.def("have_opencv_surf",
        &features::HaveOpenCvSurf,
        "True when detector=\"opencv-surf\" is available in this build.");
  m.def("feature_histogram",
        &FeatureHistogramPy,
        py::arg("keypoints"),
        py::arg("frame_size"),
        py::arg("grid_cols") = 64,
        py::arg("grid_rows") = 36,
        py::arg("working_width") = 960,
        py::arg("working_height") = 540,
        py::arg("patch_size") = 15,
        py::arg("normalize") = false,
        R"doc(Feature histogram (FH): keypoint counts per grid cell.

keypoints: (N, >=2) array whose first two columns are x, y (e.g. the output
of detect_surf); frame_size: (width, height) of the frame they were found in.
A keypoint at (x, y) counts in cell (floor(x * grid_cols / width),
floor(y * grid_rows / height)); points outside the frame are ignored.
Returns a (grid_rows, grid_cols) float32 array. patch_size > 0 requires
working_width == grid_cols * patch_size and working_height ==
grid_rows * patch_size (the paper's 960 x 540 / 15 px / 64 x 36 reading);
pass patch_size=0 to choose the grid freely.)doc");
}

// ======================================================================
// End of the `surf` block.
// ======================================================================

}  // namespace

// Frame feature extraction (FHDOF and registered methods).
// Block of the fhdof branch: extract_features, FeatureExtractor.
namespace {

// Python dict <-> JSON text through the json module (GIL held).
std::string DictToJson(const py::dict& d) {
  return py::module_::import("json").attr("dumps")(d).cast<std::string>();
}

py::object JsonToPython(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

features::ExtractorOptions OptionsFromKwargs(const std::string& method,
                                             const py::dict& options) {
  features::ExtractorOptions o;
  o.method = method;
  features::ApplyOptionsJson(DictToJson(options), &o);
  return o;
}

// Pops `key` from `d` (if there) and returns it cast to T, else `fallback`.
template <typename T>
T Pop(py::dict* d, const char* key, T fallback) {
  if (!d->contains(key)) return fallback;
  T value = CastArg<T>((*d)[key], std::string("option '") + key + "'");
  PyDict_DelItemString(d->ptr(), key);
  return value;
}

}  // namespace

// Defined in bind_io.cc (feature files).
py::dict FeatureMetaToDict(const io::FeatureFileMeta& meta);

namespace {

void BindFrameFeatures(py::module_& m) {
  py::class_<features::FrameFeatureExtractor>(
      m,
      "FeatureExtractor",
      "Streaming per-frame features: push(frame) returns one descriptor "
      "(float32, dim) per frame; the first FHDOF frame is all zeros.")
      .def(py::init([](const std::string& method, const py::kwargs& options) {
             return features::FrameFeatureExtractor::Create(
                 OptionsFromKwargs(method, py::dict(options)));
           }),
           py::arg("method") = "fhdof",
           "FeatureExtractor(method='fhdof', **options); options as in "
           "extract_features.")
      .def(
          "push",
          [](features::FrameFeatureExtractor& e, const py::array& frame) {
            const cv::Mat view = ImageView(frame, "frame");
            py::array_t<float> out(std::vector<py::ssize_t>{e.dim()});
            float* data = out.mutable_data();
            {
              py::gil_scoped_release release;
              e.Push(view, data);
            }
            return out;
          },
          py::arg("frame"),
          "Feeds the next frame (uint8 H x W gray or H x W x 3 BGR); returns "
          "its descriptor.")
      .def("reset",
           &features::FrameFeatureExtractor::Reset,
           "Starts a new sequence (the next frame is a first frame).")
      .def_property_readonly(
          "dim", &features::FrameFeatureExtractor::dim, "Descriptor length.")
      .def_property_readonly(
          "method", &features::FrameFeatureExtractor::method, "Method name.")
      .def_property_readonly(
          "options",
          [](const features::FrameFeatureExtractor& e) {
            return JsonToPython(e.OptionsJson());
          },
          "All options in effect (dict).")
      .def_property_readonly(
          "grid",
          [](const features::FrameFeatureExtractor& e) {
            return py::make_tuple(e.grid().width, e.grid().height);
          },
          "(grid_cols, grid_rows); (0, 0) when not grid-shaped.")
      .def("__repr__", [](const features::FrameFeatureExtractor& e) {
        return "FeatureExtractor(method='" + e.method() +
               "', dim=" + std::to_string(e.dim()) + ")";
      });

  m.def("feature_methods",
        &features::RegisteredExtractors,
        "Names of the registered per-frame feature methods.");

  m.def(
      "extract_features",
      [](const py::object& source,
         const std::string& method,
         const py::kwargs& kwargs) {
        py::dict options(kwargs);
        io::VideoSourceOptions so;
        so.start_frame = Pop<int>(&options, "start_frame", so.start_frame);
        so.end_frame = Pop<int>(&options, "end_frame", so.end_frame);
        so.stride = Pop<int>(&options, "stride", so.stride);
        so.allow_truncated =
            Pop<bool>(&options, "allow_truncated", so.allow_truncated);
        features::PipelineOptions pipeline;
        pipeline.threaded = Pop<bool>(&options, "threaded", pipeline.threaded);
        pipeline.queue_size =
            Pop<int>(&options, "queue_size", pipeline.queue_size);
        const bool show_progress = Pop<bool>(&options, "progress", false);
        const std::string cache_dir =
            Pop<std::string>(&options, "cache_dir", std::string());
        const features::ExtractorOptions eo =
            OptionsFromKwargs(method, options);
        std::vector<std::string> specs;
        if (py::isinstance<py::str>(source) ||
            py::hasattr(source, "__fspath__")) {
          specs.push_back(py::str(source).cast<std::string>());
        } else {
          for (const auto& s : source)
            specs.push_back(py::str(s).cast<std::string>());
        }
        Descriptors d;
        io::FeatureFileMeta meta;
        if (specs.size() == 1 &&
            (!cache_dir.empty() || features::IsFeatureFile(specs[0]))) {
          // Cached (or stored) features: see features/feature_cache.h.
          features::FeatureCacheOptions cache;
          cache.cache_dir = cache_dir;
          cache.video = so;
          cache.pipeline = pipeline;
          cache.progress = show_progress;
          {
            py::gil_scoped_release release;
            d = features::LoadOrExtractFeatures(specs[0], eo, cache, &meta);
          }
          return py::make_tuple(ToNumpy(d), FeatureMetaToDict(meta));
        }
        {
          py::gil_scoped_release release;
          auto extractor = features::FrameFeatureExtractor::Create(eo);
          auto src = specs.size() == 1 ? io::VideoSource::Open(specs[0], so)
                                       : io::VideoSource::Open(specs, so);
          Progress progress("extract_features " + method,
                            std::max(src->frame_count(), 0),
                            show_progress);
          features::ExtractFeatures(
              src.get(),
              extractor.get(),
              &d,
              [&](int done, int) { progress.Update(done); },
              pipeline);
          progress.Finish();
          meta = features::MakeFeatureFileMeta(
              *src, *extractor, static_cast<int>(d.rows()));
          meta.artis_version = Version();
        }
        return py::make_tuple(ToNumpy(d), FeatureMetaToDict(meta));
      },
      py::arg("source"),
      py::arg("method") = "fhdof",
      R"doc(Extracts one descriptor per frame of a video in memory.

source: video file, image folder, clip list (.txt), 'cam:N', or a list of
  clips played back to back.
method: 'fhdof' (default) or another registered method (feature_methods()).
options (keywords): the method's options, keys as in the 'options' of the
  returned meta (fhdof: detector, hessian_threshold, grid_cols, grid_rows,
  working_width, working_height, patch_size, flow, flow_width, winsize,
  grid_resize, first_frame, ...);
  source: start_frame, end_frame, stride, allow_truncated; pipeline: threaded,
  queue_size; progress=True prints progress to stderr; cache_dir=DIR stores
  and reuses the features as HDF5 there (features/feature_cache.h). An HDF5
  feature file as source is read as it is (its method must match).
Returns (features n x d float32, meta dict as load_features gives).
Raises ValueError for bad options, artis.IoError for unreadable sources.)doc");
}

}  // namespace

void BindFeatures(py::module_& m) {
  BindKeypointsAndHistogram(m);
  BindFrameFeatures(m);  // fhdof branch block above
}

}  // namespace artis::python
