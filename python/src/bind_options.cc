// Python classes of the options structs (options_class.h): one py::class_
// per struct, generated from its Visit description.
#include <cmath>
#include <limits>

#include "artis/deep/cnn_features.h"
#include "artis/features/extractor.h"
#include "artis/features/fhdof.h"
#include "artis/features/motion_histograms.h"
#include "artis/features/seqslam_descriptor.h"
#include "artis/features/stacked_features.h"
#include "artis/hands/hand_crop_features.h"
#include "artis/hands/hand_motion_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/matching/matcher.h"
#include "artis/online/online_recognizer.h"
#include "artis/tracking/step_tracker.h"
#include "bindings.h"
#include "options_class.h"

namespace artis::python {

py::object JsonToPy(const nlohmann::json& j) {
  if (j.is_object()) {
    py::dict d;
    for (auto it = j.begin(); it != j.end(); ++it)
      d[py::str(it.key())] = JsonToPy(*it);
    return py::object(d);
  }
  if (j.is_array()) {
    py::list l;
    for (const auto& x : j) l.append(JsonToPy(x));
    return py::object(l);
  }
  if (j.is_boolean()) return py::bool_(j.get<bool>());
  if (j.is_number_integer()) return py::int_(j.get<long long>());
  if (j.is_number()) return py::float_(j.get<double>());
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "inf") return py::float_(std::numeric_limits<double>::infinity());
    if (s == "-inf")
      return py::float_(-std::numeric_limits<double>::infinity());
    if (s == "nan") return py::float_(std::numeric_limits<double>::quiet_NaN());
    return py::str(s);
  }
  return py::none();
}

nlohmann::json PyToJson(const py::handle& o) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) return o.cast<long long>();
  if (py::isinstance<py::float_>(o)) {
    const double x = o.cast<double>();
    return util::FloatToJson(x);
  }
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : o.cast<py::dict>())
      j[py::str(kv.first).cast<std::string>()] = PyToJson(kv.second);
    return j;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& x : o) j.push_back(PyToJson(x));
    return j;
  }
  throw py::type_error("options: cannot convert " +
                       py::repr(o).cast<std::string>() + " to an option value");
}

void BindOptions(py::module_& m) {
  // Leaves first: a nested attribute returns an object of its own class.
  BindOptionsClass<similarity::DifferenceMatrixOptions>(
      m, "DifferenceMatrixOptions", "Difference matrix (SSD / SAD).");
  BindOptionsClass<similarity::ContrastEnhancementOptions>(
      m, "ContrastEnhancementOptions", "Contrast enhancement of a matrix.");
  BindOptionsClass<matching::SeqslamSearchOptions>(
      m, "SeqslamSearchOptions", "SeqSLAM trajectory search.");
  BindOptionsClass<deep::RankPoolingOptions>(
      m, "RankPoolingOptions", "Temporal rank pooling (VideoDarwin).");
  BindOptionsClass<similarity::CosineSimilarityOptions>(
      m, "CosineSimilarityOptions", "Cosine similarity and its threshold.");
  BindOptionsClass<matching::TemporalConsistencyOptions>(
      m, "TemporalConsistencyOptions", "TPDF temporal-consistency search.");
  BindOptionsClass<tracking::FrameEmissionOptions>(
      m, "FrameEmissionOptions", "Step tracker: emission model.");
  BindOptionsClass<tracking::TransitionParams>(
      m, "TransitionParams", "Step tracker: transition model.");
  BindOptionsClass<tracking::StepTrackerOptions>(
      m, "StepTrackerOptions", "The step tracker (docs/TRACKER.md).");
  BindOptionsClass<matching::FhdofMatchOptions>(
      m, "FhdofMatchOptions", "FHDOF matching (paper III-A).");
  BindOptionsClass<matching::SeqslamBaselineOptions>(
      m, "SeqslamBaselineOptions", "SeqSLAM baseline matching stages.");
  BindOptionsClass<matching::TpdfMatchOptions>(
      m, "TpdfMatchOptions", "TPDF matching (paper III-B).");
  BindOptionsClass<matching::MatcherOptions>(
      m,
      "MatcherOptions",
      "Every matcher option (the --fhdof.*, --seqslam.*, --tpdf.*, --track.* "
      "flags).");
  BindOptionsClass<features::FhdofOptions>(
      m,
      "FhdofOptions",
      "FHDOF frame features (the --features.fhdof.* flags; the keys of a "
      "feature file's options).");
  BindOptionsClass<features::HofMbhOptions>(
      m, "HofMbhOptions", "HOF/MBH frame features (--features.hofmbh.*).");
  BindOptionsClass<features::SeqslamDescriptorOptions>(
      m,
      "SeqslamDescriptorOptions",
      "SeqSLAM baseline descriptor (--features.seqslam.*).");
  BindOptionsClass<hands::HandFeatureOptions>(
      m,
      "HandFeatureOptions",
      "MediaPipe Hands pose features, method 'hands' (--features.hands.*).");
  BindOptionsClass<features::StackOptions>(
      m,
      "StackOptions",
      "The stack method's blocks and weights (--features.stack.*).");
  BindOptionsClass<hands::HandCropOptions>(
      m,
      "HandCropOptions",
      "CNN features of the hands' crop, method 'cnn_hands' (keys of its "
      "options JSON; the CNN's under 'cnn').");
  BindOptionsClass<hands::HandMotionOptions>(
      m,
      "HandMotionOptions",
      "HOF/MBH in the hand regions, method 'hofmbh_hands' (keys of its "
      "options JSON).");
  // CnnFeatureOptions: bound with its presets in bind_deep.cc.
  BindOptionsClass<features::ExtractorOptions>(
      m, "ExtractorOptions", "A frame-feature method and its options.");
  BindOptionsClass<online::OnlineRecognizerOptions>(
      m,
      "OnlineRecognizerOptions",
      "The on-line recognizer (--online.*; the tracker: --track.*).");
}

}  // namespace artis::python
