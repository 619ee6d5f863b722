#pragma once

// Private: the synthetic renderer's drawing primitives: procedural part
// textures, textured parts warped into the frame, and shadows.

#include <opencv2/core.hpp>
#include <random>

#include "artis/synth/task_spec.h"
#include "geometry.h"

namespace artis::synth::internal {

// Smooth noise in [-1, 1] of the given size (random grid, bicubic upsampling).
cv::Mat SmoothNoise(std::mt19937* rng, cv::Size size, int cells_x, int cells_y);

// A part's texture: `colour` (BGR) modulated by the texture's pattern.
cv::Mat MakeTexture(Texture texture,
                    const float* colour,
                    cv::Size size,
                    std::mt19937* rng,
                    double rings_per_side = 7.0);

// A part's texture and alpha mask (tools are not rectangles).
struct PartImage {
  cv::Mat front, back, mask;
};

inline cv::Scalar Bgr(const float* c, double f = 1.0) {
  return cv::Scalar(c[0] * f, c[1] * f, c[2] * f);
}

// Draws `img` (with `mask`) so that texture pixel centres map through
// `px_from_tex` into the frame.
void DrawImage(const cv::Mat& img,
               const cv::Mat& mask,
               const Affine& px_from_tex,
               cv::Mat* frame);

// Darkens the frame under `mask` (a held part's shadow) by `strength`.
void DrawShadow(const cv::Mat& mask,
                const Affine& px_from_tex,
                double strength,
                cv::Mat* frame);

}  // namespace artis::synth::internal
