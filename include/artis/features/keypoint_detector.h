#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/util/enum_names.h"

namespace artis::features {

/// Which keypoint detector gives the feature density of FHDOF.
enum class DetectorType {
  kSurf,  ///< ARTiS's own Fast-Hessian (reproduces OpenCV 4.6 SURF::detect);
          ///< the paper's choice.
  kOpenCvSurf,  ///< OpenCV's xfeatures2d SURF (only where built with non-free
                ///< xfeatures2d).
  kFast,
  kOrb,
  kAgast,
  kGftt,
};
/// The one name table of DetectorType (util/enum_names.h).
inline constexpr util::EnumName<DetectorType> kDetectorTypeNames[] = {
    {DetectorType::kSurf, "surf"},
    {DetectorType::kOpenCvSurf, "opencv-surf"},
    {DetectorType::kFast, "fast"},
    {DetectorType::kOrb, "orb"},
    {DetectorType::kAgast, "agast"},
    {DetectorType::kGftt, "gftt"}};
constexpr util::EnumNameTable<DetectorType> EnumNames(DetectorType) {
  return kDetectorTypeNames;
}

/// Parses "surf", "opencv-surf", "fast", "orb", "agast", "gftt"; throws
/// std::invalid_argument listing the valid names otherwise.
inline DetectorType DetectorTypeFromString(const std::string& name) {
  return util::EnumFromString<DetectorType>(name, "keypoint detector");
}
inline std::string DetectorTypeToString(DetectorType type) {
  return util::EnumToString(type);
}

/// True when this build can create DetectorType::kOpenCvSurf: CMake found
/// xfeatures2d (ARTIS_HAVE_XFEATURES2D) and it was built with non-free SURF.
bool HaveOpenCvSurf();

/// Options of every detector; only the fields of the chosen type are used.
struct KeypointDetectorOptions {
  DetectorType type = DetectorType::kSurf;
  /// SURF: Hessian determinant threshold (OpenCV's default 100).
  double hessian_threshold = 100.0;
  /// SURF: number of octaves (OpenCV's default 4).
  int n_octaves = 4;
  /// SURF: layers per octave (OpenCV's default 3).
  int n_octave_layers = 3;
  /// FAST / AGAST: intensity threshold in [1, 255] (OpenCV's default 10),
  /// with non-maximum suppression.
  int fast_threshold = 10;
  /// ORB / GFTT: maximum number of keypoints (>= 1). OpenCV's other ORB / GFTT
  /// parameters keep their defaults.
  int max_keypoints = 5000;

  bool Check(std::string* why = nullptr) const;
};

/// A keypoint detector. Implementations are stateless apart from scratch
/// buffers, so one instance must not be used from two threads at once.
class KeypointDetector {
 public:
  virtual ~KeypointDetector() = default;
  /// Throws std::invalid_argument on bad options, or when kOpenCvSurf is asked
  /// for but this build has no xfeatures2d.
  static std::unique_ptr<KeypointDetector> Create(
      const KeypointDetectorOptions& options);
  /// Detects keypoints in an 8-bit image (1, 3 or 4 channels; colour is
  /// converted with cvtColor BGR2GRAY as OpenCV's SURF does).
  virtual void Detect(const cv::Mat& image,
                      std::vector<cv::KeyPoint>* keypoints) = 0;
};

}  // namespace artis::features
