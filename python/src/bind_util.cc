#include <cmath>

#include "artis/util/version.h"
#include "bindings.h"

namespace artis::python {

Descriptors ToDescriptors(const py::array& array, const char* name) {
  if (array.ndim() != 2) {
    throw std::invalid_argument(std::string(name) +
                                " must be a 2-D array (frames x dims), got " +
                                std::to_string(array.ndim()) + " dimensions");
  }
  if (!py::dtype::of<float>().is(array.dtype()) &&
      !py::dtype::of<double>().is(array.dtype())) {
    throw std::invalid_argument(std::string(name) +
                                " must be float32 or float64, got " +
                                std::string(py::str(array.dtype())));
  }
  auto f =
      py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(
          array);
  Descriptors d(f.shape(0), f.shape(1));
  std::copy(f.data(), f.data() + f.size(), d.data());
  return d;
}

MatrixXf ToMatrix(const py::array& array, const char* name) {
  if (array.ndim() != 2) {
    throw std::invalid_argument(std::string(name) +
                                " must be a 2-D array, got " +
                                std::to_string(array.ndim()) + " dimensions");
  }
  auto f =
      py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(
          array);
  if (!f)
    throw std::invalid_argument(std::string(name) + " must be a numeric array");
  const Eigen::Map<const Descriptors> rows(f.data(), f.shape(0), f.shape(1));
  return rows;
}

py::array_t<float> ToNumpy(const Descriptors& d) {
  py::array_t<float> out({d.rows(), d.cols()});
  std::copy(d.data(), d.data() + d.size(), out.mutable_data());
  return out;
}

py::array_t<float> ToNumpy(const MatrixXf& m) {
  py::array_t<float> out({m.rows(), m.cols()});
  auto r = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return out;
}

cv::Mat ImageView(const py::array& array, const char* name) {
  if (!py::dtype::of<uint8_t>().is(array.dtype())) {
    throw std::invalid_argument(std::string(name) +
                                " must be a uint8 image, got dtype " +
                                std::string(py::str(array.dtype())));
  }
  if (array.ndim() != 2 && array.ndim() != 3) {
    throw std::invalid_argument(std::string(name) +
                                " must be H x W or H x W x C, got " +
                                std::to_string(array.ndim()) + " dimensions");
  }
  const int channels = array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 1;
  if (channels != 1 && channels != 3 && channels != 4) {
    throw std::invalid_argument(std::string(name) +
                                " must have 1, 3 or 4 channels, got " +
                                std::to_string(channels));
  }
  if (!(array.flags() & py::array::c_style)) {
    throw std::invalid_argument(std::string(name) + " must be C-contiguous");
  }
  return cv::Mat(static_cast<int>(array.shape(0)),
                 static_cast<int>(array.shape(1)),
                 CV_8UC(channels),
                 const_cast<void*>(array.data()));
}

py::array MatToNumpy(const cv::Mat& mat) {
  const cv::Mat m = mat.isContinuous() ? mat : mat.clone();
  std::vector<py::ssize_t> shape = {m.rows, m.cols};
  if (m.channels() > 1) shape.push_back(m.channels());
  if (m.depth() == CV_8U) {
    py::array_t<uint8_t> out(shape);
    std::memcpy(out.mutable_data(), m.data, m.total() * m.elemSize());
    return std::move(out);
  }
  if (m.depth() == CV_32F) {
    py::array_t<float> out(shape);
    std::memcpy(out.mutable_data(), m.data, m.total() * m.elemSize());
    return std::move(out);
  }
  throw std::invalid_argument("MatToNumpy: unsupported cv::Mat depth " +
                              std::to_string(m.depth()));
}

py::array_t<double> MatchesToNumpy(const Matches& matches) {
  py::array_t<double> out(
      {static_cast<py::ssize_t>(matches.size()), py::ssize_t{4}});
  auto r = out.mutable_unchecked<2>();
  for (size_t i = 0; i < matches.size(); ++i) {
    r(i, 0) = matches[i].obs_frame;
    r(i, 1) = matches[i].ref_frame;
    r(i, 2) = matches[i].score;
    r(i, 3) = matches[i].ratio;
  }
  return out;
}

Matches MatchesFromNumpy(const py::array& array, const char* name) {
  auto a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          array);
  if (!a || a.ndim() != 2 || a.shape(1) < 2 || a.shape(1) > 4) {
    throw std::invalid_argument(
        std::string(name) +
        " must be an (N, 2..4) array [obs_frame, ref_frame, score, ratio]");
  }
  Matches out(a.shape(0));
  auto r = a.unchecked<2>();
  // Frame indices must be whole numbers in int range: a NaN or 1e20 cast to
  // int is undefined (it read back as -2147483648).
  auto index = [&](py::ssize_t i, int col) {
    const double v = r(i, col);
    if (!std::isfinite(v) || v != std::floor(v) || v < -2147483648.0 ||
        v > 2147483647.0) {
      throw py::value_error(std::string(name) + "[" + std::to_string(i) + ", " +
                            std::to_string(col) + "] (" +
                            (col == 0 ? "obs_frame" : "ref_frame") +
                            ") must be a whole frame index, got " +
                            py::str(py::float_(v)).cast<std::string>());
    }
    return static_cast<int>(v);
  };
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    out[i].obs_frame = index(i, 0);
    out[i].ref_frame = index(i, 1);
    if (a.shape(1) > 2) out[i].score = static_cast<float>(r(i, 2));
    if (a.shape(1) > 3) out[i].ratio = static_cast<float>(r(i, 3));
  }
  return out;
}

void BindUtil(py::module_& m) {
  py::register_exception<IoError>(m, "IoError", PyExc_OSError);
  m.def("library_version", &Version, "Version of the C++ library.");
  m.attr("NO_MATCH") = kNoMatch;
}

}  // namespace artis::python
