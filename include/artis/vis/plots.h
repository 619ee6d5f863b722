#pragma once

// PNG figures for the apps (artis_match --plot, artis_eval), drawn with
// OpenCV (no matplotlib from C++):
//  * RenderMatchPlot: matches as dots over the class-coverage ground-truth
//    areas, like the paper's Fig. 3 / Fig. 4: left panel the within-class
//    areas (TP candidates), right panel the between-class areas (FP
//    candidates); optionally over the (difference or similarity) matrix as a
//    grey-level heat map. x = observation frame, y = reference frame
//    (frame 0 bottom left). Coloured strips along the axes show the classes.
//  * RenderPrCurves: precision over recall for several methods.
//  * WritePng: writes an image atomically as PNG.
// Colours are BGR (OpenCV order).

#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/eval/class_coverage.h"
#include "artis/io/labels.h"
#include "artis/util/types.h"

namespace artis::vis {

/// Which panels a match plot has.
enum class MatchPlotPanels {
  /// Two panels: within-class areas left, between-class areas right (Fig. 3).
  kSplit,
  /// One panel with both kinds of area.
  kCombined,
};

struct MatchPlotOptions {
  MatchPlotPanels panels = MatchPlotPanels::kSplit;
  /// Width and height of each panel's plot area in pixels.
  int panel_size = 480;
  /// How areas are formed (see eval/class_coverage.h).
  eval::AreaMode area_mode = eval::AreaMode::kClassUnion;
  /// Whether `matrix` holds similarities (high = alike) rather than
  /// differences (low = alike); alike is drawn dark either way.
  bool matrix_is_similarity = false;
  /// Fill colours (BGR) of within-class and between-class areas.
  cv::Scalar within_color = cv::Scalar(90, 170, 60);
  cv::Scalar between_color = cv::Scalar(70, 70, 220);
  /// Opacity of the area fill in [0, 1].
  double area_alpha = 0.35;
  /// Colour (BGR) and radius (pixels, >= 0; 0 = one pixel) of the match dots.
  cv::Scalar match_color = cv::Scalar(150, 40, 0);
  int match_radius = 2;
  /// Figure title (above the panels); empty for none.
  std::string title;

  bool Check(std::string* why = nullptr) const;
};

/// Where a plot put things (for tests and callers that annotate).
struct MatchPlotLayout {
  /// Plot-area rectangle of each panel in image pixels.
  std::vector<cv::Rect> panels;
  int num_ref_frames = 0;
  int num_obs_frames = 0;
  /// Pixel centre of frame pair (obs_frame, ref_frame) in panel `panel`.
  cv::Point PixelOf(int panel, int obs_frame, int ref_frame) const;
};

/// Renders a match plot (8-bit BGR). `matrix` (reference rows x observation
/// columns, may be empty: white background) gives the frame counts; without
/// it they are the larger of the labels' extent and the matches' extent.
/// Matches with kNoMatch are not drawn. Throws std::invalid_argument on
/// invalid options, invalid labels, or matches outside a given matrix.
cv::Mat RenderMatchPlot(const MatrixXf& matrix,
                        const Matches& matches,
                        const io::RunLabels& ref_labels,
                        const io::RunLabels& obs_labels,
                        const MatchPlotOptions& options = {},
                        MatchPlotLayout* layout = nullptr);

/// One method's precision/recall curve.
struct PrCurve {
  std::string name;
  /// Points in sweep order (e.g. increasing threshold); same lengths.
  std::vector<double> recall;
  std::vector<double> precision;
  /// An operating point drawn as a larger marker (e.g. the fixed
  /// threshold); NaN for none.
  double marker_recall = std::numeric_limits<double>::quiet_NaN();
  double marker_precision = std::numeric_limits<double>::quiet_NaN();
};

/// A curve from a class-coverage sweep, with the marker at `at_fixed`.
/// Thresholds without any hit (TP + FP = 0: precision undefined, reported as
/// 0) are left out, so curves do not fall to the origin.
PrCurve PrCurveFromSweep(const std::string& name,
                         const std::vector<eval::CoverageCounts>& sweep,
                         const eval::CoverageCounts& at_fixed);

struct PrPlotOptions {
  /// Size of the plot area in pixels (the image adds margins and a legend).
  int plot_width = 480;
  int plot_height = 480;
  std::string title = "Precision / recall";

  bool Check(std::string* why = nullptr) const;
};

/// Where a P/R plot put its axes.
struct PrPlotLayout {
  cv::Rect plot;
  /// Pixel of (recall, precision).
  cv::Point PixelOf(double recall, double precision) const;
};

/// Distinct colour (BGR) of the i-th curve / class.
cv::Scalar PaletteColor(int index);

/// Renders P/R curves (8-bit BGR), axes 0..1. Throws std::invalid_argument
/// on invalid options, curves of unequal lengths or values outside [0, 1].
cv::Mat RenderPrCurves(const std::vector<PrCurve>& curves,
                       const PrPlotOptions& options = {},
                       PrPlotLayout* layout = nullptr);

/// Writes `image` (8-bit, 1/3/4 channels) as PNG atomically: the file
/// appears complete or not at all. Throws IoError naming the file.
void WritePng(const std::string& path, const cv::Mat& image);

}  // namespace artis::vis
