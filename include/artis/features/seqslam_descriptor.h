#pragma once

// The SeqSLAM baseline descriptor (Milford & Wyeth 2012, as OpenSeqSLAM's
// doPreprocessing.m / patchNormalize.m compute it): gray, down-sampled to
// 64 x 32, every whole 8 x 8 patch P replaced by 127 + round((P - mean P) / std
// P) (std with N - 1), with uint8 semantics: results saturate to 0..255 and a
// constant patch (NaN in Matlab) is stored as 0. The flattened image is the
// descriptor (row-major, height x width values; SAD does not depend on the
// order).
//
// Departures from OpenSeqSLAM, all options:
//  * Gray: cv::cvtColor BGR2GRAY (weights 0.299/0.587/0.114) instead of
//  Matlab's
//    rgb2gray (0.2989/0.5870/0.1140); with `round_gray` (default, = Matlab's
//    uint8 result) an integer value can differ by one where the weighted sum
//    falls next to .5. `round_gray = false` keeps float gray (the Python port
//    behind ../shared/reference/seqslam/openseqslam_nordland_every12.txt).
//  * Resize: OpenSeqSLAM's default is DO_RESIZE = 0 (Nordland frames are 64 x
//  32
//    already); here frames of another size are resized with cv::INTER_AREA
//    (default; down-sampling) or Lanczos-4 (Matlab: imresize 'lanczos3'), and
//    frames already at the target size are left alone.
//  * `round_output = false` gives float patch normalisation 127 + (P -
//  mean)/std
//    without rounding or saturation (pySeqSLAM-like); a constant patch still
//    gives 0.
// Pixels outside whole patches (when width or height is not a multiple of
// patch_size) keep their gray value, as in patchNormalize.m.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "artis/util/enum_names.h"

namespace artis::features {

/// Interpolation used when a frame must be resized to width x height.
enum class SeqslamResize {
  kArea,     ///< cv::INTER_AREA (good for down-sampling video frames).
  kLanczos,  ///< cv::INTER_LANCZOS4 (closest to Matlab's imresize 'lanczos3').
};
/// The one name table of SeqslamResize (util/enum_names.h).
inline constexpr util::EnumName<SeqslamResize> kSeqslamResizeNames[] = {
    {SeqslamResize::kArea, "area"}, {SeqslamResize::kLanczos, "lanczos"}};
constexpr util::EnumNameTable<SeqslamResize> EnumNames(SeqslamResize) {
  return kSeqslamResizeNames;
}

/// Weights of the colour-to-gray conversion.
enum class SeqslamGrayWeights {
  kMatlab,  ///< 0.2989 R + 0.5870 G + 0.1140 B in double (Matlab rgb2gray).
  kOpenCv,  ///< cv::cvtColor BGR2GRAY: 0.299 R + 0.587 G + 0.114 B.
};
/// The one name table of SeqslamGrayWeights (util/enum_names.h).
inline constexpr util::EnumName<SeqslamGrayWeights> kSeqslamGrayWeightsNames[] =
    {{SeqslamGrayWeights::kMatlab, "matlab"},
     {SeqslamGrayWeights::kOpenCv, "opencv"}};
constexpr util::EnumNameTable<SeqslamGrayWeights> EnumNames(
    SeqslamGrayWeights) {
  return kSeqslamGrayWeightsNames;
}

struct SeqslamDescriptorOptions {
  /// Width of the down-sampled image (OpenSeqSLAM: 64).
  int width = 64;
  /// Height of the down-sampled image (OpenSeqSLAM: 32).
  int height = 32;
  /// Side of the square normalisation patches (OpenSeqSLAM sideLength: 8).
  int patch_size = 8;
  /// Colour-to-gray weights (Matlab's rgb2gray by default).
  SeqslamGrayWeights gray_weights = SeqslamGrayWeights::kMatlab;
  /// Interpolation when the frame is not width x height already.
  SeqslamResize resize = SeqslamResize::kArea;
  /// Round the gray image to integers before normalising (Matlab's uint8
  /// rgb2gray). false: float gray (the reference Python port).
  bool round_gray = true;
  /// uint8 semantics of the normalised patch: round, saturate to 0..255
  /// (OpenSeqSLAM). false: float values without rounding or saturation.
  bool round_output = true;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("width",
            &SeqslamDescriptorOptions::width,
            "down-sampled width (OpenSeqSLAM: 64)");
    v.Field("height",
            &SeqslamDescriptorOptions::height,
            "down-sampled height (OpenSeqSLAM: 32)");
    v.Field("patch_size",
            &SeqslamDescriptorOptions::patch_size,
            "patch normalisation side (OpenSeqSLAM: 8)");
    v.Field("gray_weights",
            &SeqslamDescriptorOptions::gray_weights,
            "colour to gray: Matlab rgb2gray or OpenCV weights");
    v.Field("resize",
            &SeqslamDescriptorOptions::resize,
            "down-sampling interpolation");
    v.Field("round_gray",
            &SeqslamDescriptorOptions::round_gray,
            "round the gray image to 8 bits (Matlab uint8)");
    v.Field("round_output",
            &SeqslamDescriptorOptions::round_output,
            "round the normalised patches to 8 bits (OpenSeqSLAM)");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Number of values of one descriptor: width * height (2048 by default).
int SeqslamDescriptorDimension(const SeqslamDescriptorOptions& options);

/// Computes the descriptor of one 8-bit frame (1 channel gray, 3 channels BGR
/// or 4 channels BGRA) into `descriptor` (resized to 1 x dimension). Throws
/// std::invalid_argument for an empty image, another depth or channel count, or
/// bad options.
void ComputeSeqslamDescriptor(const cv::Mat& image,
                              const SeqslamDescriptorOptions& options,
                              Eigen::RowVectorXf* descriptor);

/// The same, writing `SeqslamDescriptorDimension(options)` floats to `out`
/// (e.g. one row of a Descriptors matrix).
void ComputeSeqslamDescriptor(const cv::Mat& image,
                              const SeqslamDescriptorOptions& options,
                              float* out);

}  // namespace artis::features
