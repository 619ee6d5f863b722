// Bindings of the features module. Thin: numpy in/out, GIL released around
// the C++ work.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "artis/features/fast_hessian.h"
#include "artis/features/feature_histogram.h"
#include "artis/features/keypoint_detector.h"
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

void BindFeatures(py::module_& m) { BindKeypointsAndHistogram(m); }

}  // namespace artis::python
