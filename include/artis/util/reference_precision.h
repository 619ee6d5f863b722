#pragma once

// How a reference that is read in full every frame is stored (the on-line
// matchers' reference rows, online::OnlineRecognizerOptions::
// reference_precision; the step tracker's, tracking::FrameEmissionOptions::
// reference_precision). The per-frame products over the whole reference are
// bound by memory bandwidth, so half floats halve their time.

#include <string>

#include "artis/util/enum_names.h"

namespace artis {

enum class ReferencePrecision {
  kFloat32,  ///< Exact: the same values as the off-line matcher.
  kFloat16,  ///< IEEE half floats: half the traffic; every reference value
             ///< is rounded (relative error <= 2^-11). A departure for speed.
};
/// The one name table of ReferencePrecision (util/enum_names.h).
inline constexpr util::EnumName<ReferencePrecision> kReferencePrecisionNames[] =
    {{ReferencePrecision::kFloat32, "float32"},
     {ReferencePrecision::kFloat16, "float16"}};
constexpr util::EnumNameTable<ReferencePrecision> EnumNames(
    ReferencePrecision) {
  return kReferencePrecisionNames;
}
/// "float32" / "float16".
inline ReferencePrecision ReferencePrecisionFromString(
    const std::string& name) {
  return util::EnumFromString<ReferencePrecision>(name, "reference precision");
}
inline std::string ReferencePrecisionToString(ReferencePrecision precision) {
  return util::EnumToString(precision);
}

}  // namespace artis
