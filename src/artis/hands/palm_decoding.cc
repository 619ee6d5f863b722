#include "artis/hands/palm_decoding.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "artis/util/check.h"

namespace artis::hands {

bool SsdAnchorOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GT(input_size_width, 0);
  ARTIS_CHECK_OPTION_GT(input_size_height, 0);
  ARTIS_CHECK_OPTION_GT(min_scale, 0.0);
  ARTIS_CHECK_OPTION_GE(max_scale, min_scale);
  ARTIS_CHECK_OPTION(!strides.empty(), strides.size(), "must not be empty");
  for (int s : strides) {
    ARTIS_CHECK_OPTION(s > 0, s, "every stride must be > 0");
  }
  return true;
}

bool PalmDecodingOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(num_keypoints, 0);
  ARTIS_CHECK_OPTION_GE(num_coords, 4 + 2 * num_keypoints);
  ARTIS_CHECK_OPTION_GT(x_scale, 0.0f);
  ARTIS_CHECK_OPTION_GT(y_scale, 0.0f);
  ARTIS_CHECK_OPTION_GT(w_scale, 0.0f);
  ARTIS_CHECK_OPTION_GT(h_scale, 0.0f);
  ARTIS_CHECK_OPTION_GT(score_clipping_thresh, 0.0f);
  ARTIS_CHECK_OPTION_GE(min_score_thresh, 0.0f);
  ARTIS_CHECK_OPTION_LE(min_score_thresh, 1.0f);
  ARTIS_CHECK_OPTION_GE(min_suppression_threshold, 0.0f);
  ARTIS_CHECK_OPTION_LE(min_suppression_threshold, 1.0f);
  return true;
}

std::vector<Anchor> GenerateSsdAnchors(const SsdAnchorOptions& options) {
  ThrowIfInvalid(options, "SsdAnchorOptions");
  const int num_layers = static_cast<int>(options.strides.size());
  std::vector<Anchor> anchors;
  int layer_id = 0;
  while (layer_id < num_layers) {
    int anchors_per_cell = 0;
    int last_same_stride_layer = layer_id;
    while (last_same_stride_layer < num_layers &&
           options.strides[last_same_stride_layer] ==
               options.strides[layer_id]) {
      ++anchors_per_cell;  // aspect ratio 1.0
      if (options.interpolated_scale_aspect_ratio > 0.0) ++anchors_per_cell;
      ++last_same_stride_layer;
    }
    const int stride = options.strides[layer_id];
    const int fm_h =
        static_cast<int>(std::ceil(1.0 * options.input_size_height / stride));
    const int fm_w =
        static_cast<int>(std::ceil(1.0 * options.input_size_width / stride));
    for (int y = 0; y < fm_h; ++y) {
      for (int x = 0; x < fm_w; ++x) {
        for (int a = 0; a < anchors_per_cell; ++a) {
          Anchor anchor;
          anchor.x_center =
              static_cast<float>((x + options.anchor_offset_x) / fm_w);
          anchor.y_center =
              static_cast<float>((y + options.anchor_offset_y) / fm_h);
          anchors.push_back(anchor);
        }
      }
    }
    layer_id = last_same_stride_layer;
  }
  return anchors;
}

std::vector<PalmDetection> DecodePalmDetections(
    const float* regressors,
    const float* logits,
    const std::vector<Anchor>& anchors,
    const PalmDecodingOptions& options) {
  ThrowIfInvalid(options, "PalmDecodingOptions");
  std::vector<PalmDetection> out;
  for (size_t i = 0; i < anchors.size(); ++i) {
    float logit = logits[i];
    logit = std::clamp(
        logit, -options.score_clipping_thresh, options.score_clipping_thresh);
    const float score = 1.0f / (1.0f + std::exp(-logit));
    if (score < options.min_score_thresh) continue;
    const float* raw = regressors + i * options.num_coords;
    const Anchor& a = anchors[i];
    // reverse_output_order: x, y, w, h.
    const float xc = raw[0] / options.x_scale * a.w + a.x_center;
    const float yc = raw[1] / options.y_scale * a.h + a.y_center;
    const float w = raw[2] / options.w_scale * a.w;
    const float h = raw[3] / options.h_scale * a.h;
    PalmDetection d;
    d.xmin = xc - w / 2;
    d.ymin = yc - h / 2;
    d.width = w;
    d.height = h;
    for (int k = 0; k < options.num_keypoints && k < 7; ++k) {
      d.keypoints[2 * k] = raw[4 + 2 * k] / options.x_scale * a.w + a.x_center;
      d.keypoints[2 * k + 1] =
          raw[4 + 2 * k + 1] / options.y_scale * a.h + a.y_center;
    }
    d.score = score;
    out.push_back(d);
  }
  return out;
}

float BoxIou(const PalmDetection& a, const PalmDetection& b) {
  const float ix0 = std::max(a.xmin, b.xmin);
  const float iy0 = std::max(a.ymin, b.ymin);
  const float ix1 = std::min(a.xmin + a.width, b.xmin + b.width);
  const float iy1 = std::min(a.ymin + a.height, b.ymin + b.height);
  if (ix1 <= ix0 || iy1 <= iy0) return 0.0f;
  const float inter = (ix1 - ix0) * (iy1 - iy0);
  const float uni = a.width * a.height + b.width * b.height - inter;
  return uni > 0.0f ? inter / uni : 0.0f;
}

std::vector<PalmDetection> WeightedNonMaxSuppression(
    std::vector<PalmDetection> detections,
    float min_suppression_threshold,
    int max_detections) {
  std::vector<int> remained(detections.size());
  std::iota(remained.begin(), remained.end(), 0);
  std::stable_sort(remained.begin(), remained.end(), [&](int a, int b) {
    return detections[a].score > detections[b].score;
  });
  std::vector<PalmDetection> out;
  while (!remained.empty()) {
    const PalmDetection& top = detections[remained[0]];
    std::vector<int> candidates, rest;
    for (int i : remained) {
      if (BoxIou(top, detections[i]) > min_suppression_threshold) {
        candidates.push_back(i);
      } else {
        rest.push_back(i);
      }
    }
    PalmDetection weighted = top;
    if (!candidates.empty()) {
      double total = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      std::array<double, 14> kp{};
      for (int i : candidates) {
        const PalmDetection& c = detections[i];
        total += c.score;
        x0 += c.xmin * c.score;
        y0 += c.ymin * c.score;
        x1 += (c.xmin + c.width) * c.score;
        y1 += (c.ymin + c.height) * c.score;
        for (size_t k = 0; k < kp.size(); ++k)
          kp[k] += c.keypoints[k] * c.score;
      }
      weighted.xmin = static_cast<float>(x0 / total);
      weighted.ymin = static_cast<float>(y0 / total);
      weighted.width = static_cast<float>(x1 / total) - weighted.xmin;
      weighted.height = static_cast<float>(y1 / total) - weighted.ymin;
      for (size_t k = 0; k < kp.size(); ++k) {
        weighted.keypoints[k] = static_cast<float>(kp[k] / total);
      }
    }
    out.push_back(weighted);
    if (max_detections > 0 && static_cast<int>(out.size()) >= max_detections) {
      break;
    }
    remained = std::move(rest);
  }
  return out;
}

}  // namespace artis::hands
