#pragma once

// Declarations of the per-module binding functions and shared helpers for
// numpy <-> Eigen/OpenCV conversion. Only conversion code lives here.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core.hpp>
#include <string>

#include "artis/util/check.h"
#include "artis/util/types.h"

namespace artis::python {

namespace py = pybind11;

void BindUtil(py::module_& m);
void BindIo(py::module_& m);
void BindTracking(py::module_& m);
void BindSynth(py::module_& m);
void BindFeatures(py::module_& m);
void BindDeep(py::module_& m);
void BindSimilarity(py::module_& m);
void BindOptions(py::module_& m);
void BindMatching(py::module_& m);
void BindEval(py::module_& m);
void BindVis(py::module_& m);
void BindOnline(py::module_& m);
void BindPipeline(py::module_& m);

/// A C-contiguous float32 2-D array -> Descriptors (copy). Rejects other
/// dtypes and ranks with ValueError naming `name`.
Descriptors ToDescriptors(const py::array& array, const char* name);
/// A 2-D numeric array (m x n, any float/int dtype) -> column-major MatrixXf
/// (copy); ValueError naming `name` otherwise.
MatrixXf ToMatrix(const py::array& array, const char* name);
/// Descriptors / matrices -> new numpy arrays.
py::array_t<float> ToNumpy(const Descriptors& d);
py::array_t<float> ToNumpy(const MatrixXf& m);
/// A uint8 image array (H x W, H x W x 1|3|4) -> cv::Mat view (no copy; the
/// array must outlive the Mat).
cv::Mat ImageView(const py::array& array, const char* name);
/// cv::Mat (8U or 32F, 1 or 3 channels) -> numpy (copy).
py::array MatToNumpy(const cv::Mat& mat);
/// Matches -> (N, 4) float64 array [obs_frame, ref_frame, score, ratio].
py::array_t<double> MatchesToNumpy(const Matches& matches);
/// (N, 2..4) array -> Matches.
Matches MatchesFromNumpy(const py::array& array, const char* name);

/// `value` cast to T; a value of the wrong type raises TypeError naming
/// `what` and the value (instead of pybind11's "Unable to cast Python
/// instance to C++ type").
template <typename T>
T CastArg(const py::handle& value, const std::string& what) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(what + " has the wrong type: got " +
                         py::repr(value).cast<std::string>() + " (" +
                         py::str(py::type::handle_of(value).attr("__name__"))
                             .cast<std::string>() +
                         ")");
  }
}

}  // namespace artis::python
