#include "artis/vis/plots.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "artis/util/atomic_file.h"
#include "artis/util/check.h"

namespace artis::vis {
namespace {

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kAxis(60, 60, 60);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;
constexpr double kTitleScale = 0.55;

// Match-plot margins around each panel's plot area.
constexpr int kLeft = 86;
constexpr int kRight = 24;
constexpr int kTop = 34;
constexpr int kBottom = 66;
constexpr int kStrip = 8;  // class strip thickness
constexpr int kLegendRow = 22;

enum class Align { kLeft, kCenter, kRight };

int TextWidth(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline).width;
}

// Draws `text` with its baseline at org.y, aligned horizontally at org.x.
void PutText(cv::Mat* img,
             const std::string& text,
             cv::Point org,
             double scale,
             const cv::Scalar& color,
             Align align = Align::kLeft) {
  const int w = TextWidth(text, scale);
  if (align == Align::kCenter) org.x -= w / 2;
  if (align == Align::kRight) org.x -= w;
  cv::putText(*img, text, org, kFont, scale, color, 1, cv::LINE_AA);
}

// Draws `text` rotated by 90 degrees (reading upwards), centred at `center`.
void PutVerticalText(cv::Mat* img,
                     const std::string& text,
                     cv::Point center,
                     double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::Mat patch(size.height + baseline + 4, size.width + 4, CV_8UC3, kWhite);
  cv::putText(patch,
              text,
              cv::Point(2, size.height + 2),
              kFont,
              scale,
              kBlack,
              1,
              cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(patch, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect roi(center.x - rotated.cols / 2,
               center.y - rotated.rows / 2,
               rotated.cols,
               rotated.rows);
  roi &= cv::Rect(0, 0, img->cols, img->rows);
  if (roi.area() == 0) return;
  cv::Mat dst = (*img)(roi);
  cv::min(dst, rotated(cv::Rect(0, 0, roi.width, roi.height)), dst);
}

// A "nice" tick step (1, 2, 5 x 10^k, >= 1) giving at most ~6 ticks over n.
int TickStep(int n) {
  const double raw = std::max(1.0, n / 6.0);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    if (f * mag >= raw) return static_cast<int>(std::lround(f * mag));
  }
  return static_cast<int>(std::lround(10 * mag));
}

std::string FormatDouble(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

// Blends `color` into img where mask != 0: img = (1 - a) img + a color.
void BlendMask(cv::Mat* img,
               const cv::Mat& mask,
               const cv::Scalar& color,
               double alpha) {
  cv::Mat solid(img->size(), img->type(), color);
  cv::Mat blended;
  cv::addWeighted(*img, 1.0 - alpha, solid, alpha, 0.0, blended);
  blended.copyTo(*img, mask);
}

cv::Scalar Darker(const cv::Scalar& c) { return c * 0.6; }

// Pixel span [begin, end) of frames [first, last] along an axis of `size`
// pixels holding n frames.
std::pair<int, int> Span(int first, int last, int n, int size) {
  const int b =
      static_cast<int>(std::floor(static_cast<double>(first) * size / n));
  const int e =
      static_cast<int>(std::floor(static_cast<double>(last + 1) * size / n));
  return {b, std::max(e, b + 1)};
}

// Grey-level heat map of `matrix`, alike = dark, ref frame 0 at the bottom.
cv::Mat HeatMap(const MatrixXf& matrix, bool similarity, cv::Size size) {
  float lo = std::numeric_limits<float>::infinity();
  float hi = -std::numeric_limits<float>::infinity();
  for (Eigen::Index i = 0; i < matrix.size(); ++i) {
    const float v = matrix.data()[i];
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  const float range = hi > lo ? hi - lo : 1.0f;
  cv::Mat gray(
      static_cast<int>(matrix.rows()), static_cast<int>(matrix.cols()), CV_8U);
  for (int r = 0; r < gray.rows; ++r) {
    // Row 0 of the image is the last reference frame.
    uint8_t* row = gray.ptr<uint8_t>(gray.rows - 1 - r);
    for (int c = 0; c < gray.cols; ++c) {
      const float v = matrix(r, c);
      double t = 1.0;  // non-finite: light
      if (std::isfinite(v)) {
        t = (v - lo) / range;
        if (similarity) t = 1.0 - t;
      }
      row[c] = cv::saturate_cast<uint8_t>(90.0 + 160.0 * t);
    }
  }
  cv::Mat resized;
  const bool shrink = gray.cols > size.width || gray.rows > size.height;
  cv::resize(
      gray, resized, size, 0, 0, shrink ? cv::INTER_AREA : cv::INTER_NEAREST);
  cv::Mat bgr;
  cv::cvtColor(resized, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

void DrawTicks(cv::Mat* img, const cv::Rect& plot, int n_obs, int n_ref) {
  // x: observation frames, below the class strip.
  const int step_x = TickStep(n_obs);
  for (int f = 0; f < n_obs; f += step_x) {
    const int x =
        plot.x + static_cast<int>(std::lround((f + 0.5) * plot.width / n_obs));
    const int y = plot.y + plot.height + kStrip + 3;
    cv::line(*img, {x, y}, {x, y + 5}, kAxis, 1);
    PutText(
        img, std::to_string(f), {x, y + 19}, kFontScale, kAxis, Align::kCenter);
  }
  const int step_y = TickStep(n_ref);
  for (int f = 0; f < n_ref; f += step_y) {
    const int y =
        plot.y + plot.height -
        static_cast<int>(std::lround((f + 0.5) * plot.height / n_ref));
    const int x = plot.x - kStrip - 3;
    cv::line(*img, {x - 5, y}, {x, y}, kAxis, 1);
    PutText(img,
            std::to_string(f),
            {x - 8, y + 5},
            kFontScale,
            kAxis,
            Align::kRight);
  }
  PutText(img,
          "observation frame",
          {plot.x + plot.width / 2, plot.y + plot.height + kStrip + 46},
          kFontScale,
          kBlack,
          Align::kCenter);
  PutVerticalText(img,
                  "reference frame",
                  {plot.x - kLeft + 12, plot.y + plot.height / 2},
                  kFontScale);
}

}  // namespace

bool MatchPlotOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(panel_size, 64);
  ARTIS_CHECK_OPTION_LE(panel_size, 8192);
  ARTIS_CHECK_OPTION(
      area_alpha >= 0.0 && area_alpha <= 1.0, area_alpha, "must be in [0, 1]");
  ARTIS_CHECK_OPTION_GE(match_radius, 0);
  ARTIS_CHECK_OPTION_LE(match_radius, 50);
  return true;
}

cv::Point MatchPlotLayout::PixelOf(int panel,
                                   int obs_frame,
                                   int ref_frame) const {
  ARTIS_THROW_CHECK(
      panel >= 0 && panel < static_cast<int>(panels.size()),
      "MatchPlotLayout::PixelOf: panel " << panel << " of " << panels.size());
  const cv::Rect& p = panels[panel];
  const int x = p.x + static_cast<int>(std::floor((obs_frame + 0.5) * p.width /
                                                  num_obs_frames));
  const int y = p.y + p.height - 1 -
                static_cast<int>(
                    std::floor((ref_frame + 0.5) * p.height / num_ref_frames));
  return {x, y};
}

cv::Scalar PaletteColor(int index) {
  // Tableau 10 (BGR).
  static const cv::Scalar kPalette[] = {{180, 119, 31},
                                        {14, 127, 255},
                                        {44, 160, 44},
                                        {40, 39, 214},
                                        {189, 103, 148},
                                        {75, 86, 140},
                                        {194, 119, 227},
                                        {127, 127, 127},
                                        {34, 189, 188},
                                        {207, 190, 23}};
  const int n = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
  return kPalette[((index % n) + n) % n];
}

cv::Mat RenderMatchPlot(const MatrixXf& matrix,
                        const Matches& matches,
                        const io::RunLabels& ref_labels,
                        const io::RunLabels& obs_labels,
                        const MatchPlotOptions& options,
                        MatchPlotLayout* layout) {
  ThrowIfInvalid(options, "MatchPlotOptions");
  const eval::RunPairClasses classes =
      eval::ClassifySegments(ref_labels, obs_labels);
  const std::vector<eval::CoverageArea> areas =
      eval::CoverageAreas(ref_labels, obs_labels, options.area_mode);

  // Frame counts.
  int n_ref = 0;
  int n_obs = 0;
  if (matrix.size() > 0) {
    n_ref = static_cast<int>(matrix.rows());
    n_obs = static_cast<int>(matrix.cols());
  } else {
    for (const auto& s : ref_labels.segments)
      n_ref = std::max(n_ref, s.end + 1);
    for (const auto& s : obs_labels.segments)
      n_obs = std::max(n_obs, s.end + 1);
  }
  for (size_t i = 0; i < matches.size(); ++i) {
    const Match& m = matches[i];
    ARTIS_THROW_CHECK(m.obs_frame >= 0 && m.ref_frame >= kNoMatch,
                      "matches[" << i << "] = (obs " << m.obs_frame << ", ref "
                                 << m.ref_frame << ") has a negative frame");
    if (m.ref_frame == kNoMatch) continue;
    if (matrix.size() > 0) {
      ARTIS_THROW_CHECK(m.obs_frame < n_obs && m.ref_frame < n_ref,
                        "matches[" << i << "] = (obs " << m.obs_frame
                                   << ", ref " << m.ref_frame
                                   << ") lies outside the " << n_ref << " x "
                                   << n_obs << " matrix");
    } else {
      n_obs = std::max(n_obs, m.obs_frame + 1);
      n_ref = std::max(n_ref, m.ref_frame + 1);
    }
  }
  n_ref = std::max(n_ref, 1);
  n_obs = std::max(n_obs, 1);

  const bool split = options.panels == MatchPlotPanels::kSplit;
  const int num_panels = split ? 2 : 1;
  const int ps = options.panel_size;
  const int title_h = options.title.empty() ? 0 : 26;
  const int cell_w = kLeft + ps + kRight;
  const int width = num_panels * cell_w;

  // Legend entries: the three marks, then one per class.
  struct Entry {
    std::string text;
    cv::Scalar color;
    int kind;  // 0 area swatch, 1 dot, 2 class strip
  };
  std::vector<Entry> entries;
  entries.push_back(
      {"within-class area (TP candidate)", options.within_color, 0});
  entries.push_back(
      {"between-class area (FP candidate)", options.between_color, 0});
  entries.push_back({"match", options.match_color, 1});
  const size_t num_mark_entries = entries.size();
  for (size_t c = 0; c < classes.names.size(); ++c) {
    const int cls = static_cast<int>(c);
    const bool used =
        std::count(classes.ref_segments.begin(),
                   classes.ref_segments.end(),
                   cls) > 0 ||
        std::count(
            classes.obs_segments.begin(), classes.obs_segments.end(), cls) > 0;
    if (!used) continue;
    const std::string name =
        classes.names[c].empty() ? "#" + std::to_string(c) : classes.names[c];
    entries.push_back({name, PaletteColor(static_cast<int>(c)), 2});
  }
  // Lay the legend out in rows.
  std::vector<cv::Point> entry_pos(entries.size());
  int rows = 1;
  {
    int x = 16;
    for (size_t i = 0; i < entries.size(); ++i) {
      const int w = 26 + TextWidth(entries[i].text, kFontScale) + 18;
      // Classes start a new row; rows wrap at the image width.
      if (x > 16 && (x + w > width - 8 || i == num_mark_entries)) {
        ++rows;
        x = 16;
      }
      entry_pos[i] = {x, (rows - 1) * kLegendRow};
      x += w;
    }
  }
  const int legend_h = rows * kLegendRow + 8;
  const int height = title_h + kTop + ps + kBottom + legend_h;

  cv::Mat img(height, width, CV_8UC3, kWhite);
  MatchPlotLayout lay;
  lay.num_ref_frames = n_ref;
  lay.num_obs_frames = n_obs;
  for (int p = 0; p < num_panels; ++p) {
    lay.panels.emplace_back(p * cell_w + kLeft, title_h + kTop, ps, ps);
  }
  if (!options.title.empty()) {
    PutText(&img,
            options.title,
            {width / 2, 20},
            kTitleScale,
            kBlack,
            Align::kCenter);
  }

  cv::Mat heat;
  if (matrix.size() > 0)
    heat = HeatMap(matrix, options.matrix_is_similarity, {ps, ps});

  for (int p = 0; p < num_panels; ++p) {
    const cv::Rect& plot = lay.panels[p];
    cv::Mat area_img = img(plot);
    if (!heat.empty()) heat.copyTo(area_img);

    // Areas of this panel.
    const bool want_within = !split || p == 0;
    const bool want_between = !split || p == 1;
    int count = 0;
    for (int kind = 0; kind < 2; ++kind) {
      const bool within = kind == 0;
      if ((within && !want_within) || (!within && !want_between)) continue;
      const cv::Scalar& color =
          within ? options.within_color : options.between_color;
      cv::Mat mask(plot.size(), CV_8U, cv::Scalar(0));
      std::vector<cv::Rect> rects;
      for (const auto& a : areas) {
        if (a.within_class != within) continue;
        ++count;
        for (const auto& r : a.rects) {
          const auto [x0, x1] = Span(r.obs_start, r.obs_end, n_obs, ps);
          const auto [yb0, yb1] = Span(r.ref_start, r.ref_end, n_ref, ps);
          const cv::Rect rect(x0, ps - yb1, x1 - x0, yb1 - yb0);
          rects.push_back(rect & cv::Rect(0, 0, ps, ps));
          mask(rects.back()).setTo(255);
        }
      }
      BlendMask(&area_img, mask, color, options.area_alpha);
      for (const auto& r : rects)
        cv::rectangle(area_img, r, Darker(color), 1, cv::LINE_8);
    }

    // Matches, clipped to the plot area (drawn into its view).
    for (const auto& m : matches) {
      if (m.ref_frame == kNoMatch) continue;
      const cv::Point c = lay.PixelOf(p, m.obs_frame, m.ref_frame) - plot.tl();
      cv::circle(area_img,
                 c,
                 options.match_radius,
                 options.match_color,
                 cv::FILLED,
                 cv::LINE_8);
    }
    cv::rectangle(img, plot, kAxis, 1, cv::LINE_8);

    // Class strips: observation below, reference left.
    for (size_t s = 0; s < obs_labels.segments.size(); ++s) {
      const auto& seg = obs_labels.segments[s];
      const auto [x0, x1] = Span(seg.start, seg.end, n_obs, ps);
      cv::Rect r(plot.x + x0, plot.y + plot.height + 2, x1 - x0, kStrip);
      cv::rectangle(img,
                    r & cv::Rect(plot.x, 0, plot.width, img.rows),
                    PaletteColor(classes.obs_segments[s]),
                    cv::FILLED);
    }
    for (size_t s = 0; s < ref_labels.segments.size(); ++s) {
      const auto& seg = ref_labels.segments[s];
      const auto [y0, y1] = Span(seg.start, seg.end, n_ref, ps);
      cv::Rect r(plot.x - kStrip - 2, plot.y + ps - y1, kStrip, y1 - y0);
      cv::rectangle(img,
                    r & cv::Rect(0, plot.y, img.cols, plot.height),
                    PaletteColor(classes.ref_segments[s]),
                    cv::FILLED);
    }
    DrawTicks(&img, plot, n_obs, n_ref);

    std::string panel_title;
    if (split) {
      panel_title = p == 0 ? "within-class areas: " + std::to_string(count) +
                                 " (TP candidates)"
                           : "between-class areas: " + std::to_string(count) +
                                 " (FP candidates)";
    } else {
      panel_title = "ground-truth areas";
    }
    PutText(&img,
            panel_title,
            {plot.x + plot.width / 2, plot.y - 10},
            kFontScale,
            kBlack,
            Align::kCenter);
  }

  // Legend.
  const int legend_y = title_h + kTop + ps + kBottom;
  for (size_t i = 0; i < entries.size(); ++i) {
    const cv::Point at(entry_pos[i].x, legend_y + entry_pos[i].y);
    const cv::Rect swatch(at.x, at.y + 4, 18, 12);
    if (entries[i].kind == 0) {
      cv::Mat roi = img(swatch);
      BlendMask(&roi,
                cv::Mat(swatch.size(), CV_8U, cv::Scalar(255)),
                entries[i].color,
                options.area_alpha);
      cv::rectangle(img, swatch, Darker(entries[i].color), 1);
    } else if (entries[i].kind == 1) {
      cv::circle(img,
                 {at.x + 9, at.y + 10},
                 std::max(options.match_radius, 2),
                 entries[i].color,
                 cv::FILLED);
    } else {
      cv::rectangle(img,
                    cv::Rect(at.x, at.y + 6, 18, kStrip),
                    entries[i].color,
                    cv::FILLED);
    }
    PutText(&img, entries[i].text, {at.x + 24, at.y + 15}, kFontScale, kBlack);
  }

  if (layout != nullptr) *layout = lay;
  return img;
}

PrCurve PrCurveFromSweep(const std::string& name,
                         const std::vector<eval::CoverageCounts>& sweep,
                         const eval::CoverageCounts& at_fixed) {
  PrCurve c;
  c.name = name;
  for (const auto& s : sweep) {
    if (s.tp + s.fp == 0) continue;  // no hit: precision undefined
    c.recall.push_back(s.recall);
    c.precision.push_back(s.precision);
  }
  if (at_fixed.tp + at_fixed.fp > 0) {
    c.marker_recall = at_fixed.recall;
    c.marker_precision = at_fixed.precision;
  }
  return c;
}

bool PrPlotOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(plot_width, 100);
  ARTIS_CHECK_OPTION_LE(plot_width, 8192);
  ARTIS_CHECK_OPTION_GE(plot_height, 100);
  ARTIS_CHECK_OPTION_LE(plot_height, 8192);
  return true;
}

cv::Point PrPlotLayout::PixelOf(double recall, double precision) const {
  return {plot.x + static_cast<int>(std::lround(recall * (plot.width - 1))),
          plot.y + plot.height - 1 -
              static_cast<int>(std::lround(precision * (plot.height - 1)))};
}

cv::Mat RenderPrCurves(const std::vector<PrCurve>& curves,
                       const PrPlotOptions& options,
                       PrPlotLayout* layout) {
  ThrowIfInvalid(options, "PrPlotOptions");
  auto in_unit = [](double v) {
    return std::isfinite(v) && v >= 0.0 && v <= 1.0;
  };
  for (size_t i = 0; i < curves.size(); ++i) {
    const PrCurve& c = curves[i];
    ARTIS_THROW_CHECK(c.recall.size() == c.precision.size(),
                      "curves[" << i << "] ('" << c.name << "') has "
                                << c.recall.size() << " recall but "
                                << c.precision.size() << " precision values");
    for (size_t j = 0; j < c.recall.size(); ++j) {
      ARTIS_THROW_CHECK(in_unit(c.recall[j]) && in_unit(c.precision[j]),
                        "curves[" << i << "] ('" << c.name << "') point " << j
                                  << " = (" << c.recall[j] << ", "
                                  << c.precision[j] << ") is outside [0, 1]");
    }
    const bool has_marker =
        !std::isnan(c.marker_recall) || !std::isnan(c.marker_precision);
    ARTIS_THROW_CHECK(
        !has_marker ||
            (in_unit(c.marker_recall) && in_unit(c.marker_precision)),
        "curves[" << i << "] ('" << c.name << "') marker is outside [0, 1]");
  }

  constexpr int left = 70;
  constexpr int right = 24;
  constexpr int top = 40;
  constexpr int bottom = 56;
  const int legend_h = static_cast<int>(curves.size() + 1) * kLegendRow;
  const int width = left + options.plot_width + right;
  const int height = top + options.plot_height + bottom + legend_h;
  cv::Mat img(height, width, CV_8UC3, kWhite);
  PrPlotLayout lay;
  lay.plot = cv::Rect(left, top, options.plot_width, options.plot_height);

  PutText(&img,
          options.title,
          {width / 2, 24},
          kTitleScale,
          kBlack,
          Align::kCenter);
  // Grid and ticks every 0.1 / 0.2.
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    const cv::Point px = lay.PixelOf(v, 0.0);
    const cv::Point py = lay.PixelOf(0.0, v);
    cv::line(img,
             {px.x, lay.plot.y},
             {px.x, lay.plot.y + lay.plot.height - 1},
             kGrid,
             1);
    cv::line(img,
             {lay.plot.x, py.y},
             {lay.plot.x + lay.plot.width - 1, py.y},
             kGrid,
             1);
    if (k % 2 == 0) {
      const int y = lay.plot.y + lay.plot.height;
      cv::line(img, {px.x, y}, {px.x, y + 5}, kAxis, 1);
      PutText(&img,
              FormatDouble(v, 1),
              {px.x, y + 20},
              kFontScale,
              kAxis,
              Align::kCenter);
      cv::line(img, {lay.plot.x - 5, py.y}, {lay.plot.x, py.y}, kAxis, 1);
      PutText(&img,
              FormatDouble(v, 1),
              {lay.plot.x - 8, py.y + 5},
              kFontScale,
              kAxis,
              Align::kRight);
    }
  }
  cv::rectangle(img, lay.plot, kAxis, 1);
  PutText(&img,
          "recall",
          {lay.plot.x + lay.plot.width / 2, lay.plot.y + lay.plot.height + 42},
          kFontScale,
          kBlack,
          Align::kCenter);
  PutVerticalText(
      &img, "precision", {18, lay.plot.y + lay.plot.height / 2}, kFontScale);

  for (size_t i = 0; i < curves.size(); ++i) {
    const PrCurve& c = curves[i];
    const cv::Scalar color = PaletteColor(static_cast<int>(i));
    std::vector<cv::Point> pts;
    for (size_t j = 0; j < c.recall.size(); ++j)
      pts.push_back(lay.PixelOf(c.recall[j], c.precision[j]));
    if (pts.size() > 1) cv::polylines(img, pts, false, color, 2, cv::LINE_AA);
    for (const auto& p : pts)
      cv::circle(img, p, 3, color, cv::FILLED, cv::LINE_AA);
    if (!std::isnan(c.marker_recall)) {
      const cv::Point m = lay.PixelOf(c.marker_recall, c.marker_precision);
      cv::circle(img, m, 7, color, cv::FILLED, cv::LINE_AA);
      cv::circle(img, m, 7, kBlack, 1, cv::LINE_AA);
    }
    // Legend row.
    const int y =
        top + options.plot_height + bottom + static_cast<int>(i) * kLegendRow;
    cv::line(img, {left, y + 10}, {left + 28, y + 10}, color, 2, cv::LINE_AA);
    cv::circle(img, {left + 14, y + 10}, 3, color, cv::FILLED, cv::LINE_AA);
    PutText(&img, c.name, {left + 38, y + 15}, kFontScale, kBlack);
  }
  if (!curves.empty()) {
    const int y = top + options.plot_height + bottom +
                  static_cast<int>(curves.size()) * kLegendRow;
    cv::circle(img, {left + 14, y + 10}, 6, kGrid, cv::FILLED, cv::LINE_AA);
    cv::circle(img, {left + 14, y + 10}, 6, kBlack, 1, cv::LINE_AA);
    PutText(&img,
            "large marker: fixed threshold",
            {left + 38, y + 15},
            kFontScale,
            kBlack);
  }
  if (layout != nullptr) *layout = lay;
  return img;
}

void WritePng(const std::string& path, const cv::Mat& image) {
  ARTIS_THROW_CHECK(!image.empty(), "WritePng(" << path << "): empty image");
  ARTIS_THROW_CHECK(
      image.depth() == CV_8U &&
          (image.channels() == 1 || image.channels() == 3 ||
           image.channels() == 4),
      "WritePng(" << path << "): need an 8-bit image with 1, 3 or 4 channels");
  std::vector<uint8_t> buffer;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, buffer);
  } catch (const cv::Exception& e) {
    throw IoError("Cannot encode " + path + " as PNG: " + e.what());
  }
  if (!ok) throw IoError("Cannot encode " + path + " as PNG");
  WriteStringAtomically(path, std::string(buffer.begin(), buffer.end()));
}

}  // namespace artis::vis
