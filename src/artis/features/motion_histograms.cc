#include "artis/features/motion_histograms.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "artis/util/check.h"

namespace artis::features {

bool MotionHistogramOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(bins, 1);
  ARTIS_CHECK_OPTION_GE(min_flow, 0.0);
  ARTIS_CHECK_OPTION_GE(grid_cols, 1);
  ARTIS_CHECK_OPTION_GE(grid_rows, 1);
  ARTIS_CHECK_OPTION_GE(temporal_cells, 1);
  ARTIS_CHECK_OPTION_GE(frames_per_cell, 1);
  ARTIS_CHECK_OPTION(hof || mbhx || mbhy,
                     hof,
                     "hof, mbhx and mbhy are all off: no descriptor");
  return true;
}

bool HofMbhOptions::Check(std::string* why) const {
  if (!flow.Check(why)) return false;
  if (!histograms.Check(why)) return false;
  ARTIS_CHECK_OPTION_GE(num_regions, 1);
  return true;
}

int MotionCellDimension(const MotionHistogramOptions& o) {
  return (o.hof ? o.bins + 1 : 0) + (o.mbhx ? o.bins : 0) +
         (o.mbhy ? o.bins : 0);
}

int MotionRegionDimension(const MotionHistogramOptions& o) {
  return o.temporal_cells * o.grid_cols * o.grid_rows * MotionCellDimension(o);
}

void ComputeMotionPolar(const cv::Mat& flow,
                        const MotionHistogramOptions& options,
                        MotionPolar* polar) {
  ARTIS_THROW_CHECK(polar != nullptr, "ComputeMotionPolar: polar is null");
  ARTIS_THROW_CHECK(flow.type() == CV_32FC2 && !flow.empty(),
                    "ComputeMotionPolar: flow must be non-empty CV_32FC2");
  polar->fx.create(flow.size(), CV_32FC1);
  polar->fy.create(flow.size(), CV_32FC1);
  cv::Mat channels[2] = {polar->fx, polar->fy};
  cv::split(flow, channels);
  if (options.hof) {
    cv::cartToPolar(polar->fx,
                    polar->fy,
                    polar->hof_magnitude,
                    polar->hof_angle,
                    /*angleInDegrees=*/true);
  }
  // MBH: gradients of each flow component, [-1 0 1] (IDT: Sobel ksize 1).
  auto mbh = [&](const cv::Mat& component, cv::Mat* mag, cv::Mat* ang) {
    cv::Sobel(component, polar->gx, CV_32F, 1, 0, 1);
    cv::Sobel(component, polar->gy, CV_32F, 0, 1, 1);
    cv::cartToPolar(polar->gx, polar->gy, *mag, *ang, true);
  };
  if (options.mbhx) mbh(polar->fx, &polar->mbhx_magnitude, &polar->mbhx_angle);
  if (options.mbhy) mbh(polar->fy, &polar->mbhy_magnitude, &polar->mbhy_angle);
}

namespace {

// Votes magnitude m at angle a (degrees) into `hist` (bins floats), shared
// linearly between the two nearest bins (IDT's BuildDescMat).
inline void Vote(float m, float a, int bins, float bin_scale, float* hist) {
  float f = a * bin_scale;
  if (f >= static_cast<float>(bins)) f -= static_cast<float>(bins);
  if (f < 0.0f) f = 0.0f;
  int b0 = static_cast<int>(f);
  const float w1 = f - static_cast<float>(b0);
  if (b0 >= bins) b0 = bins - 1;
  const int b1 = b0 + 1 == bins ? 0 : b0 + 1;
  hist[b0] += m * (1.0f - w1);
  hist[b1] += m * w1;
}

}  // namespace

void AccumulateMotionHistograms(const MotionPolar& polar,
                                const cv::Rect& region,
                                const MotionHistogramOptions& options,
                                float* out) {
  ARTIS_THROW_CHECK(out != nullptr, "AccumulateMotionHistograms: out is null");
  const cv::Mat& ref = options.hof    ? polar.hof_magnitude
                       : options.mbhx ? polar.mbhx_magnitude
                                      : polar.mbhy_magnitude;
  ARTIS_THROW_CHECK(!ref.empty(),
                    "AccumulateMotionHistograms: polar images not computed");
  const cv::Rect r = region & cv::Rect(0, 0, ref.cols, ref.rows);
  if (r.width <= 0 || r.height <= 0) return;
  const int bins = options.bins;
  const float bin_scale = static_cast<float>(bins) / 360.0f;
  const float min_flow = static_cast<float>(options.min_flow);
  const int cell_dim = MotionCellDimension(options);
  const int hof_off = 0;
  const int mbhx_off = options.hof ? bins + 1 : 0;
  const int mbhy_off = mbhx_off + (options.mbhx ? bins : 0);
  // Column -> cell column.
  thread_local std::vector<int> col_cell;
  col_cell.resize(static_cast<size_t>(r.width));
  for (int c = 0; c < options.grid_cols; ++c) {
    const int x0 = c * r.width / options.grid_cols;
    const int x1 = (c + 1) * r.width / options.grid_cols;
    for (int x = x0; x < x1; ++x) col_cell[static_cast<size_t>(x)] = c;
  }
  for (int y = 0; y < r.height; ++y) {
    // Row y lies in cell row cr with cr*H/n <= y < (cr+1)*H/n.
    int cr = (y * options.grid_rows) / r.height;
    while (cr + 1 < options.grid_rows &&
           (cr + 1) * r.height / options.grid_rows <= y)
      ++cr;
    while (cr > 0 && cr * r.height / options.grid_rows > y) --cr;
    float* row_out =
        out + static_cast<size_t>(cr) * options.grid_cols * cell_dim;
    const int py = r.y + y;
    if (options.hof) {
      const float* m = polar.hof_magnitude.ptr<float>(py) + r.x;
      const float* a = polar.hof_angle.ptr<float>(py) + r.x;
      for (int x = 0; x < r.width; ++x) {
        float* cell =
            row_out +
            static_cast<size_t>(col_cell[static_cast<size_t>(x)]) * cell_dim +
            hof_off;
        if (m[x] <= min_flow) {
          cell[bins] += 1.0f;  // zero-motion bin, weight 1 (IDT)
        } else {
          Vote(m[x], a[x], bins, bin_scale, cell);
        }
      }
    }
    auto mbh = [&](const cv::Mat& mag, const cv::Mat& ang, int off) {
      const float* m = mag.ptr<float>(py) + r.x;
      const float* a = ang.ptr<float>(py) + r.x;
      for (int x = 0; x < r.width; ++x) {
        if (m[x] == 0.0f) continue;
        float* cell =
            row_out +
            static_cast<size_t>(col_cell[static_cast<size_t>(x)]) * cell_dim +
            off;
        Vote(m[x], a[x], bins, bin_scale, cell);
      }
    };
    if (options.mbhx) mbh(polar.mbhx_magnitude, polar.mbhx_angle, mbhx_off);
    if (options.mbhy) mbh(polar.mbhy_magnitude, polar.mbhy_angle, mbhy_off);
  }
}

void NormalizeMotionDescriptor(const MotionHistogramOptions& options,
                               int cells,
                               float* d) {
  if (options.normalization == MotionNormalization::kNone) return;
  const int bins = options.bins;
  const int cell_dim = MotionCellDimension(options);
  struct Kind {
    bool on;
    int off, len;
  };
  const int mbhx_off = options.hof ? bins + 1 : 0;
  const Kind kinds[3] = {
      {options.hof, 0, bins + 1},
      {options.mbhx, mbhx_off, bins},
      {options.mbhy, mbhx_off + (options.mbhx ? bins : 0), bins}};
  for (const Kind& k : kinds) {
    if (!k.on) continue;
    double norm = 0.0;
    for (int c = 0; c < cells; ++c) {
      const float* v = d + static_cast<size_t>(c) * cell_dim + k.off;
      for (int i = 0; i < k.len; ++i) {
        norm += options.normalization == MotionNormalization::kL2
                    ? static_cast<double>(v[i]) * v[i]
                    : std::abs(static_cast<double>(v[i]));
      }
    }
    if (norm <= 0.0) continue;  // no votes: stays zero
    if (options.normalization == MotionNormalization::kL2)
      norm = std::sqrt(norm);
    const float inv = static_cast<float>(1.0 / norm);
    for (int c = 0; c < cells; ++c) {
      float* v = d + static_cast<size_t>(c) * cell_dim + k.off;
      for (int i = 0; i < k.len; ++i) {
        v[i] *= inv;
        if (options.normalization == MotionNormalization::kRootL1)
          v[i] = std::sqrt(std::max(v[i], 0.0f));
      }
    }
  }
}

void ComputeMotionHistograms(const cv::Mat& flow,
                             const std::vector<cv::Rect>& regions,
                             const MotionHistogramOptions& options,
                             float* out) {
  ThrowIfInvalid(options, "MotionHistogramOptions");
  ARTIS_THROW_CHECK(out != nullptr, "ComputeMotionHistograms: out is null");
  thread_local MotionPolar polar;
  ComputeMotionPolar(flow, options, &polar);
  const int cells = options.grid_cols * options.grid_rows;
  const size_t region_dim =
      static_cast<size_t>(cells) * MotionCellDimension(options);
  for (size_t i = 0; i < regions.size(); ++i) {
    float* d = out + i * region_dim;
    std::fill(d, d + region_dim, 0.0f);
    AccumulateMotionHistograms(polar, regions[i], options, d);
    NormalizeMotionDescriptor(options, cells, d);
  }
}

cv::Rect ScaleRectToFlow(const cv::Rect& rect,
                         const cv::Size& frame_size,
                         const cv::Size& flow_size) {
  ARTIS_THROW_CHECK(frame_size.width > 0 && frame_size.height > 0,
                    "ScaleRectToFlow: empty frame size " << frame_size);
  const double sx = static_cast<double>(flow_size.width) / frame_size.width;
  const double sy = static_cast<double>(flow_size.height) / frame_size.height;
  const int x0 = static_cast<int>(std::floor(rect.x * sx));
  const int y0 = static_cast<int>(std::floor(rect.y * sy));
  const int x1 = static_cast<int>(std::ceil((rect.x + rect.width) * sx));
  const int y1 = static_cast<int>(std::ceil((rect.y + rect.height) * sy));
  return {x0, y0, x1 - x0, y1 - y0};
}

// ---- Streaming extractor ---------------------------------------------------

HofMbhExtractor::HofMbhExtractor(const HofMbhOptions& options)
    : options_(options),
      flow_((ThrowIfInvalid(options, "HofMbhOptions"), options.flow)) {}

int HofMbhExtractor::dim() const {
  return options_.num_regions * MotionRegionDimension(options_.histograms);
}

void HofMbhExtractor::Prepare(const cv::Mat& frame, cv::Mat* gray) const {
  flow_.Prepare(frame, gray);
}

void HofMbhExtractor::PushPrepared(const cv::Mat& gray,
                                   const cv::Size& input_size,
                                   const std::vector<cv::Rect>* regions,
                                   float* out) {
  const bool has_flow = flow_.PushPreparedFlow(gray);
  const std::vector<cv::Rect>* scaled = nullptr;
  if (regions != nullptr) {
    scaled_.clear();
    for (const cv::Rect& r : *regions)
      scaled_.push_back(ScaleRectToFlow(r, input_size, gray.size()));
    scaled = &scaled_;
  }
  PushFlow(has_flow ? flow_.flow() : cv::Mat(), scaled, out);
}

void HofMbhExtractor::PushFlow(const cv::Mat& flow,
                               const std::vector<cv::Rect>* regions,
                               float* out) {
  ARTIS_THROW_CHECK(out != nullptr, "HofMbhExtractor: out is null");
  const MotionHistogramOptions& h = options_.histograms;
  ARTIS_THROW_CHECK(regions == nullptr || static_cast<int>(regions->size()) <=
                                              options_.num_regions,
                    "HofMbhExtractor: " << (regions ? regions->size() : 0)
                                        << " regions, but num_regions = "
                                        << options_.num_regions);
  const int cells = h.grid_cols * h.grid_rows;
  const size_t frame_region_dim =
      static_cast<size_t>(cells) * MotionCellDimension(h);
  const size_t frame_dim = frame_region_dim * options_.num_regions;
  const size_t window =
      static_cast<size_t>(h.temporal_cells) * h.frames_per_cell;
  // The raw histograms of this frame pair.
  std::vector<float> current;
  if (history_.size() >= window) {
    current.swap(history_.front());  // reuse the oldest buffer
    history_.pop_front();
  }
  current.assign(frame_dim, 0.0f);
  if (!flow.empty()) {
    ComputeMotionPolar(flow, h, &polar_);
    if (regions == nullptr) {
      AccumulateMotionHistograms(
          polar_, cv::Rect(0, 0, flow.cols, flow.rows), h, current.data());
    } else {
      for (size_t i = 0; i < regions->size(); ++i)
        AccumulateMotionHistograms(
            polar_, (*regions)[i], h, current.data() + i * frame_region_dim);
    }
  }
  history_.push_back(std::move(current));
  // Temporal cells, oldest first: cell t sums pairs
  // [n - (T - t) * F, n - (T - t - 1) * F) of the window (n = window size);
  // pairs before the start of the sequence count as empty.
  const size_t region_dim = frame_region_dim * h.temporal_cells;
  std::fill(out, out + region_dim * options_.num_regions, 0.0f);
  const size_t have = history_.size();
  for (size_t k = 0; k < have; ++k) {
    // Age 0 = newest.
    const size_t age = have - 1 - k;
    const int t =
        h.temporal_cells - 1 - static_cast<int>(age) / h.frames_per_cell;
    if (t < 0) continue;
    const std::vector<float>& pair = history_[k];
    for (int r = 0; r < options_.num_regions; ++r) {
      const float* src = pair.data() + r * frame_region_dim;
      float* dst = out + r * region_dim + t * frame_region_dim;
      for (size_t i = 0; i < frame_region_dim; ++i) dst[i] += src[i];
    }
  }
  for (int r = 0; r < options_.num_regions; ++r)
    NormalizeMotionDescriptor(
        h, cells * h.temporal_cells, out + r * region_dim);
}

void HofMbhExtractor::Reset() {
  flow_.Reset();
  history_.clear();
}

}  // namespace artis::features
