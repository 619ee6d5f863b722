#pragma once

// Local motion descriptors from dense optical flow: histograms of optical-flow
// orientation (HOF) and motion-boundary histograms (MBHx, MBHy), after
//  * Dalal, Triggs & Schmid, "Human detection using oriented histograms of
//    flow and appearance", ECCV 2006 (MBH: orientation histograms of the
//    spatial gradients of the flow's x and y components), and
//  * Wang & Schmid, "Action recognition with improved trajectories", ICCV 2013
//    (IDT; and Wang, Kläser, Schmid & Liu, IJCV 2013), whose released code
//    fixes the constants used here as defaults: 8 orientation bins over the
//    full 360°, HOF with a 9th "zero motion" bin for pixels whose flow
//    magnitude is <= min_flow = 0.4 px (counted with weight 1, not with the
//    magnitude), magnitude-weighted votes shared linearly between the two
//    nearest orientation bins, flow derivatives by the [-1 0 1] kernel
//    (cv::Sobel, ksize 1), nxy = 2 spatial and nt = 3 temporal cells over a
//    trajectory of L = 15 frames (5 frames a temporal cell), and RootSIFT
//    normalisation (L1 then element-wise square root; Arandjelović &
//    Zisserman 2012).
//
// Departure (this is a frame descriptor, not a trajectory descriptor): IDT
// computes the histograms in a 32x32 px tube along each tracked point at 8
// spatial scales and encodes them with a Fisher vector learned on training
// videos. ARTiS is training-free and needs one vector per frame, so the tube
// is the whole frame (or a given rectangle, e.g. a hand box): the region is
// split into grid_cols x grid_rows cells, and the last
// temporal_cells x frames_per_cell frame pairs (trailing, causal) into
// temporal_cells cells. The flow is the one ARTiS already computes
// (features/dense_flow.h, Farnebäck at 320 px width by default: that is about
// the resolution IDT's constants were set for, UCF/HMDB at 320x240).
//
// Layout of a region's descriptor (all floats): for each temporal cell t
// (oldest first), for each spatial cell (row-major), the HOF bins (bins + 1,
// the zero bin last), then MBHx (bins), then MBHy (bins) -- each of HOF, MBHx,
// MBHy present only when enabled. Normalisation is per descriptor kind over
// the whole region (all its cells), as IDT normalises a trajectory's
// descriptor: `kRootL1`: v <- sqrt(v / |v|_1) (the default, RootSIFT); `kL2`:
// v / |v|_2; `kNone`: raw sums (for tests). A region without motion votes
// (all zero, e.g. the first frame) stays all zero.

#include <deque>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/features/dense_flow.h"
#include "artis/util/enum_names.h"

namespace artis::features {

enum class MotionNormalization {
  kRootL1,  ///< L1 then square root (RootSIFT; IDT 2013). Default.
  kL2,      ///< L2 (DT 2011, Dalal et al. 2006 use L2-based block norms).
  kNone,    ///< Raw magnitude sums.
};
/// The one name table of MotionNormalization (util/enum_names.h).
inline constexpr util::EnumName<MotionNormalization>
    kMotionNormalizationNames[] = {{MotionNormalization::kRootL1, "root_l1"},
                                   {MotionNormalization::kL2, "l2"},
                                   {MotionNormalization::kNone, "none"}};
constexpr util::EnumNameTable<MotionNormalization> EnumNames(
    MotionNormalization) {
  return kMotionNormalizationNames;
}
/// "root_l1" | "l2" | "none"; throws std::invalid_argument otherwise.
inline MotionNormalization MotionNormalizationFromString(
    const std::string& name) {
  return util::EnumFromString<MotionNormalization>(name,
                                                   "motion normalization");
}
inline std::string MotionNormalizationToString(MotionNormalization n) {
  return util::EnumToString(n);
}

struct MotionHistogramOptions {
  /// Orientation bins over 360° for HOF and MBH (IDT: 8).
  int bins = 8;
  /// Flow magnitude (working pixels) at or below which a pixel votes into
  /// HOF's zero bin with weight 1 (IDT: min_flow = 0.4).
  double min_flow = 0.4;
  /// Spatial cells per region (IDT: nxy = 2, i.e. 2 x 2).
  int grid_cols = 2;
  int grid_rows = 2;
  /// Temporal cells (IDT: nt = 3) of `frames_per_cell` frame pairs each (IDT:
  /// L / nt = 15 / 3 = 5); the descriptor of frame i covers frame pairs
  /// i - temporal_cells * frames_per_cell + 1 .. i (missing ones count as
  /// no votes).
  int temporal_cells = 3;
  int frames_per_cell = 5;
  /// Which descriptors (IDT uses all three).
  bool hof = true;
  bool mbhx = true;
  bool mbhy = true;
  /// Normalisation of each descriptor kind over the region (IDT: RootSIFT).
  MotionNormalization normalization = MotionNormalization::kRootL1;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("bins",
            &MotionHistogramOptions::bins,
            "orientation bins over 360 degrees (IDT: 8)");
    v.Field("min_flow",
            &MotionHistogramOptions::min_flow,
            "zero-motion bin threshold in flow pixels (IDT: 0.4)");
    v.Field("grid_cols",
            &MotionHistogramOptions::grid_cols,
            "spatial cells across (IDT: 2)");
    v.Field("grid_rows",
            &MotionHistogramOptions::grid_rows,
            "spatial cells down (IDT: 2)");
    v.Field("temporal_cells",
            &MotionHistogramOptions::temporal_cells,
            "trailing temporal cells (IDT: 3)");
    v.Field("frames_per_cell",
            &MotionHistogramOptions::frames_per_cell,
            "frame pairs per temporal cell (IDT: 15 / 3 = 5)");
    v.Field("hof", &MotionHistogramOptions::hof, "histogram of flow");
    v.Field("mbhx",
            &MotionHistogramOptions::mbhx,
            "motion boundary histogram of the flow's x component");
    v.Field("mbhy",
            &MotionHistogramOptions::mbhy,
            "motion boundary histogram of the flow's y component");
    v.Field("normalization",
            &MotionHistogramOptions::normalization,
            "root_l1 (RootSIFT, IDT), l2 or none");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Floats of one spatio-temporal cell (HOF bins + 1, MBHx, MBHy bins).
int MotionCellDimension(const MotionHistogramOptions& options);
/// Floats of one region's descriptor.
int MotionRegionDimension(const MotionHistogramOptions& options);

/// Per-pixel magnitude and orientation (degrees in [0, 360), measured from
/// +x towards +y, i.e. image rows downwards, as IDT's fastAtan2(dy, dx)) of the
/// flow (HOF) and of the spatial gradients of its x and y components (MBHx,
/// MBHy; [-1 0 1] derivative kernel, cv::Sobel ksize 1, as IDT). Only the
/// kinds enabled in the options are computed. All CV_32FC1 at the flow's
/// size.
struct MotionPolar {
  cv::Mat hof_magnitude, hof_angle;
  cv::Mat mbhx_magnitude, mbhx_angle;
  cv::Mat mbhy_magnitude, mbhy_angle;
  // Scratch.
  cv::Mat fx, fy, gx, gy;
};
/// `flow`: CV_32FC2 (dx, dy).
void ComputeMotionPolar(const cv::Mat& flow,
                        const MotionHistogramOptions& options,
                        MotionPolar* polar);

/// The raw (unnormalised) histograms of one frame pair in one region, added
/// to `out` (grid_rows * grid_cols * MotionCellDimension() floats, cells
/// row-major). `region` is clipped to the flow; an empty intersection adds
/// nothing. Cell c of n over a region of width W starting at x0 spans
/// [x0 + c*W/n, x0 + (c+1)*W/n) (integer division); same for rows. A pixel
/// votes its magnitude m at angle a into bins floor(f) and floor(f) + 1
/// (mod bins) with weights m * (1 - (f - floor f)) and m * (f - floor f),
/// f = a * bins / 360; HOF pixels with m <= min_flow vote 1 into the zero bin
/// instead.
void AccumulateMotionHistograms(const MotionPolar& polar,
                                const cv::Rect& region,
                                const MotionHistogramOptions& options,
                                float* out);

/// Normalises one region's descriptor in place, per descriptor kind over all
/// its cells. `cells` = spatio-temporal cells in it.
void NormalizeMotionDescriptor(const MotionHistogramOptions& options,
                               int cells,
                               float* descriptor);

/// One frame pair's HOF/MBH over `regions` of `flow` (no temporal stack, i.e.
/// as if temporal_cells = frames_per_cell = 1), each region normalised:
/// regions.size() x grid_rows * grid_cols * MotionCellDimension() floats
/// into `out`. The hook for descriptors inside given boxes (e.g. hands);
/// rectangles are in pixels of `flow`.
void ComputeMotionHistograms(const cv::Mat& flow,
                             const std::vector<cv::Rect>& regions,
                             const MotionHistogramOptions& options,
                             float* out);

/// Scales a rectangle given in pixels of a frame of `frame_size` to a flow
/// field of `flow_size` (rounded outward).
cv::Rect ScaleRectToFlow(const cv::Rect& rect,
                         const cv::Size& frame_size,
                         const cv::Size& flow_size);

struct HofMbhOptions {
  /// The dense flow (ARTiS's defaults: Farnebäck at 320 px width).
  DenseFlowOptions flow;
  MotionHistogramOptions histograms;
  /// Region slots when regions are pushed (1 = the whole frame).
  int num_regions = 1;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    // Flat names: the keys of a feature file's `options` attribute.
    v.Nested("", &HofMbhOptions::flow);
    v.Nested("", &HofMbhOptions::histograms);
    v.Field("num_regions",
            &HofMbhOptions::num_regions,
            "region slots when regions are pushed (1 = the whole frame)");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Streaming HOF/MBH frame descriptor: the flow of DenseFlow (options.flow),
/// histograms per frame pair, the trailing temporal stack, normalisation.
/// With no regions given the region is the whole frame; with regions (in
/// pixels of the input frame) the descriptor is their descriptors one after
/// the other, a fixed number `num_regions` of slots (missing regions: zeros).
/// Not thread-safe; Prepare() is.
class HofMbhExtractor {
 public:
  explicit HofMbhExtractor(const HofMbhOptions& options);

  int dim() const;
  const HofMbhOptions& options() const { return options_; }

  /// Gray at the flow's working size (thread-safe).
  void Prepare(const cv::Mat& frame, cv::Mat* gray) const;
  /// Feeds the next prepared gray frame; `input_size` is the decoded frame's
  /// size; `regions` (in its pixels; nullptr = the whole frame, one slot)
  /// at most num_regions boxes. Writes dim() floats.
  void PushPrepared(const cv::Mat& gray,
                    const cv::Size& input_size,
                    const std::vector<cv::Rect>* regions,
                    float* out);
  /// The histogram stage alone on a given flow field (for benchmarks and
  /// tests): what PushPrepared does after the flow. Regions in flow pixels.
  void PushFlow(const cv::Mat& flow,
                const std::vector<cv::Rect>* regions,
                float* out);
  void Reset();

 private:
  HofMbhOptions options_;
  DenseFlow flow_;
  MotionPolar polar_;
  // Raw per-frame-pair histograms of the last temporal_cells *
  // frames_per_cell pairs (newest last), num_regions * region-cells each.
  std::deque<std::vector<float>> history_;
  std::vector<float> scratch_;
  std::vector<cv::Rect> scaled_;
};

}  // namespace artis::features
