#include "artis/online/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "artis/util/check.h"
#include "artis/vis/plots.h"

namespace artis::online {
namespace {

const cv::Scalar kBackground(32, 32, 32);
const cv::Scalar kText(235, 235, 235);
const cv::Scalar kDim(150, 150, 150);

cv::Mat ToBgr(const cv::Mat& image) {
  if (image.empty()) return image;
  cv::Mat bgr;
  if (image.channels() == 1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  } else {
    bgr = image;
  }
  if (bgr.depth() != CV_8U) bgr.convertTo(bgr, CV_8U);
  return bgr;
}

// `image` scaled into `area` of `canvas` (aspect kept, centred).
void Blit(const cv::Mat& image, cv::Mat* canvas, const cv::Rect& area) {
  const cv::Mat bgr = ToBgr(image);
  if (bgr.empty()) return;
  const double s = std::min(static_cast<double>(area.width) / bgr.cols,
                            static_cast<double>(area.height) / bgr.rows);
  const cv::Size size(std::max(1, static_cast<int>(bgr.cols * s)),
                      std::max(1, static_cast<int>(bgr.rows * s)));
  cv::Mat scaled;
  cv::resize(bgr, scaled, size, 0, 0, cv::INTER_AREA);
  const cv::Rect to(area.x + (area.width - size.width) / 2,
                    area.y + (area.height - size.height) / 2,
                    size.width,
                    size.height);
  scaled.copyTo((*canvas)(to));
}

void Label(cv::Mat* canvas,
           const std::string& text,
           cv::Point at,
           double scale,
           const cv::Scalar& color = kText,
           int thickness = 1) {
  // A dark outline keeps the text readable on any frame.
  cv::putText(*canvas,
              text,
              at,
              cv::FONT_HERSHEY_SIMPLEX,
              scale,
              cv::Scalar(0, 0, 0),
              thickness + 2,
              cv::LINE_AA);
  cv::putText(*canvas,
              text,
              at,
              cv::FONT_HERSHEY_SIMPLEX,
              scale,
              color,
              thickness,
              cv::LINE_AA);
}

std::string Seconds(double s) {
  if (!std::isfinite(s)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f s", s);
  return buf;
}

cv::Scalar ActionColor(int action_id) {
  return action_id < 0 ? kDim : vis::PaletteColor(action_id);
}

}  // namespace

bool OverlayOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(panel_height, 32);
  ARTIS_CHECK_OPTION_GE(history, 2);
  ARTIS_CHECK_OPTION_GE(strip_height, 16);
  ARTIS_CHECK_OPTION_GT(font_scale, 0.0);
  return true;
}

OverlayRenderer::OverlayRenderer(std::vector<std::string> actions,
                                 io::RunLabels ref_labels,
                                 int reference_frames,
                                 const OverlayOptions& options)
    : actions_(std::move(actions)),
      ref_labels_(std::move(ref_labels)),
      reference_frames_(std::max(1, reference_frames)),
      options_(options) {
  ThrowIfInvalid(options_, "OverlayOptions");
  action_of_ref_frame_.assign(reference_frames_, -1);
  for (const auto& s : ref_labels_.segments) {
    for (int f = std::max(0, s.start);
         f <= std::min(s.end, reference_frames_ - 1);
         ++f) {
      action_of_ref_frame_[f] = s.action_id;
    }
  }
}

void OverlayRenderer::Reset() { history_.clear(); }

cv::Mat OverlayRenderer::Render(const cv::Mat& frame,
                                const cv::Mat& reference_frame,
                                const Estimate& e) {
  ARTIS_THROW_CHECK(!frame.empty(), "OverlayRenderer::Render: empty frame");
  history_.push_back({e.frame,
                      e.ref_frame,
                      e.action_id,
                      e.ref_frame >= 0 && e.ref_frame < reference_frames_
                          ? action_of_ref_frame_[e.ref_frame]
                          : -1});
  while (static_cast<int>(history_.size()) > options_.history)
    history_.pop_front();

  const int h = options_.panel_height;
  const int w =
      std::max(32,
               static_cast<int>(std::lround(static_cast<double>(frame.cols) *
                                            h / frame.rows)));
  const double fs = options_.font_scale;
  const int line = static_cast<int>(std::lround(40 * fs)) + 4;
  // One more text line for the lagged step (tracker.fixed_lag L > 0).
  const bool lagged = e.fixed_lag > 0;
  const int text_height = (lagged ? 4 : 3) * line + 14;
  const int width = 2 * w;
  const int height = h + text_height + options_.strip_height + 18;
  cv::Mat canvas(height, width, CV_8UC3, kBackground);

  // Camera | matched reference frame.
  Blit(frame, &canvas, cv::Rect(0, 0, w, h));
  const cv::Rect ref_area(w, 0, w, h);
  if (!reference_frame.empty()) {
    Blit(reference_frame, &canvas, ref_area);
  } else {
    canvas(ref_area).setTo(cv::Scalar(64, 64, 64));
    Label(&canvas,
          e.ref_frame >= 0 ? "no reference video" : "warming up",
          cv::Point(w + 10, h / 2),
          fs,
          kDim);
  }
  cv::line(canvas, cv::Point(w, 0), cv::Point(w, h), kBackground, 2);
  char buf[160];
  std::snprintf(buf,
                sizeof(buf),
                "camera  #%d  t=%s",
                e.frame,
                std::isfinite(e.stamp) ? Seconds(e.stamp).c_str() : "-");
  Label(&canvas, buf, cv::Point(6, line - 4), fs);
  if (e.ref_frame >= 0) {
    std::snprintf(buf,
                  sizeof(buf),
                  "reference  #%d  conf %.2f",
                  e.ref_frame,
                  static_cast<double>(e.confidence));
  } else {
    std::snprintf(buf, sizeof(buf), "reference  (no match)");
  }
  Label(&canvas, buf, cv::Point(w + 6, line - 4), fs);

  // Text: current / next action, time to next, progress bar.
  int y = h + line;
  const std::string now = e.action.empty() ? "-" : e.action;
  Label(&canvas, "now:", cv::Point(8, y), fs, kDim);
  Label(&canvas,
        now,
        cv::Point(8 + static_cast<int>(60 * fs / 0.5), y),
        fs,
        ActionColor(e.action_id),
        e.announced ? 2 : 1);
  if (lagged) {
    // The step L frames back, smoothed over the L frames since.
    y += line;
    std::snprintf(buf, sizeof(buf), "step at t-%d:", e.fixed_lag);
    Label(&canvas, buf, cv::Point(8, y), fs, kDim);
    int baseline = 0;
    const int label_width =
        cv::getTextSize(buf, cv::FONT_HERSHEY_SIMPLEX, fs, 1, &baseline).width;
    std::string step = "-";
    if (e.lagged_frame >= 0 && !e.lagged_action.empty()) {
      std::snprintf(buf,
                    sizeof(buf),
                    "   p %.2f  conf %.2f",
                    e.lagged_probability,
                    e.lagged_confidence);
      step = e.lagged_action + buf;
    }
    Label(&canvas,
          step,
          cv::Point(8 + label_width + static_cast<int>(10 * fs / 0.5), y),
          fs,
          ActionColor(e.lagged_action_id));
  }
  y += line;
  const std::string next = e.next_action.empty() ? "-" : e.next_action;
  Label(&canvas, "next:", cv::Point(8, y), fs, kDim);
  Label(&canvas,
        next + "   in " + Seconds(e.seconds_to_next),
        cv::Point(8 + static_cast<int>(60 * fs / 0.5), y),
        fs,
        ActionColor(e.next_action_id));
  y += line - 8;
  const cv::Rect bar(8, y, width - 80, 10);
  cv::rectangle(canvas, bar, kDim, 1);
  const double p = std::clamp(e.progress, 0.0, 1.0);
  cv::rectangle(
      canvas,
      cv::Rect(bar.x, bar.y, static_cast<int>(std::lround(bar.width * p)), 10),
      cv::Scalar(90, 200, 90),
      cv::FILLED);
  std::snprintf(buf, sizeof(buf), "%3.0f %%", 100.0 * p);
  Label(&canvas, buf, cv::Point(bar.x + bar.width + 6, y + 10), fs * 0.9);

  DrawStrip(&canvas,
            cv::Rect(0, h + text_height, width, options_.strip_height + 18));
  return canvas;
}

void OverlayRenderer::DrawStrip(cv::Mat* canvas, const cv::Rect& area) const {
  // Left: the reference's segments along y (reference frame 0 at the top).
  const int axis = 10;
  const int band = 8;
  const cv::Rect plot(area.x + axis + 4,
                      area.y + 2,
                      area.width - axis - 8,
                      area.height - band - 8);
  for (int yy = 0; yy < plot.height; ++yy) {
    const int f = static_cast<int>(static_cast<double>(yy) / plot.height *
                                   reference_frames_);
    const int a = action_of_ref_frame_[std::min(f, reference_frames_ - 1)];
    cv::line(*canvas,
             cv::Point(area.x + 2, plot.y + yy),
             cv::Point(area.x + axis, plot.y + yy),
             a >= 0 ? ActionColor(a) : cv::Scalar(64, 64, 64));
  }
  cv::rectangle(*canvas, plot, cv::Scalar(70, 70, 70), 1);
  const int n = options_.history;
  const double dx = static_cast<double>(plot.width) / n;
  const int first = static_cast<int>(n - history_.size());
  const int radius = std::max(1, static_cast<int>(dx / 2));
  for (size_t k = 0; k < history_.size(); ++k) {
    const Sample& s = history_[k];
    const int x0 = plot.x + static_cast<int>((first + k) * dx);
    const int x1 = plot.x + static_cast<int>((first + k + 1) * dx);
    // Current action band (one-hot posterior).
    cv::rectangle(
        *canvas,
        cv::Rect(x0, plot.y + plot.height + 4, std::max(1, x1 - x0), band),
        ActionColor(s.action_id),
        cv::FILLED);
    if (s.ref_frame < 0) continue;
    const int yy = plot.y + static_cast<int>(static_cast<double>(s.ref_frame) /
                                             reference_frames_ * plot.height);
    cv::circle(*canvas,
               cv::Point((x0 + x1) / 2, yy),
               radius,
               ActionColor(s.ref_action_id),
               cv::FILLED);
  }
}

ReferenceFrames::ReferenceFrames(std::string spec, int cache)
    : spec_(std::move(spec)), cache_size_(std::max(1, cache)) {
  source_ = io::VideoSource::Open(spec_);
}

cv::Mat ReferenceFrames::Get(int index) {
  if (index < 0) return {};
  for (auto it = cache_.begin(); it != cache_.end(); ++it) {
    if (it->first == index) {
      cache_.splice(cache_.begin(), cache_, it);
      return cache_.front().second;
    }
  }
  if (index < next_) {
    // A jump back: reopen at the wanted frame.
    io::VideoSourceOptions o;
    o.start_frame = index;
    source_ = io::VideoSource::Open(spec_, o);
    next_ = index;
    at_end_ = false;
    cache_.clear();
  }
  cv::Mat frame;
  while (!at_end_ && next_ <= index) {
    if (!source_->Read(&frame)) {
      at_end_ = true;
      break;
    }
    if (next_ >= index - cache_size_ + 1) {
      cache_.emplace_front(next_, frame.clone());
      if (static_cast<int>(cache_.size()) > cache_size_) cache_.pop_back();
    }
    ++next_;
  }
  if (!cache_.empty() && cache_.front().first == index)
    return cache_.front().second;
  return {};
}

}  // namespace artis::online
