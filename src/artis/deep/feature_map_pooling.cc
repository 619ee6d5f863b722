#include "artis/deep/feature_map_pooling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "artis/util/check.h"

namespace artis::deep {

bool FeatureMapPooling::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(!grids.empty(), grids.size(), "grids must not be empty");
  for (const int g : grids) {
    ARTIS_CHECK_OPTION(
        g >= 1 && g <= 64, g, "(a grid size) must be in [1, 64]");
  }
  ARTIS_CHECK_OPTION(
      std::isfinite(p) && p >= 1.0, p, "must be finite and >= 1");
  ARTIS_CHECK_OPTION(
      std::isfinite(power) && power > 0.0, power, "must be finite and > 0");
  return true;
}

int PoolingCells(const std::vector<int>& grids) {
  int cells = 0;
  for (const int g : grids) cells += g * g;
  return cells;
}

void PoolFeatureMap(const float* map,
                    int channels,
                    int height,
                    int width,
                    const FeatureMapPooling& pooling,
                    float* out) {
  ThrowIfInvalid(pooling, "FeatureMapPooling");
  ARTIS_THROW_CHECK(map != nullptr && out != nullptr,
                    "PoolFeatureMap: map or out is null");
  ARTIS_THROW_CHECK(channels >= 1 && height >= 1 && width >= 1,
                    "PoolFeatureMap: map of " << channels << " x " << height
                                              << " x " << width << " is empty");
  for (const int g : pooling.grids) {
    ARTIS_THROW_CHECK(g <= height && g <= width,
                      "PoolFeatureMap: a "
                          << g << " x " << g << " grid needs a map of at least "
                          << g << " x " << g << ", got " << height << " x "
                          << width);
  }
  const size_t plane = static_cast<size_t>(height) * width;
  const bool gem = pooling.p != 1.0;
  float* o = out;
  for (const int g : pooling.grids) {
    for (int r = 0; r < g; ++r) {
      const int r0 = (r * height) / g;
      const int r1 = ((r + 1) * height + g - 1) / g;
      for (int c = 0; c < g; ++c) {
        const int c0 = (c * width) / g;
        const int c1 = ((c + 1) * width + g - 1) / g;
        const double n = static_cast<double>(r1 - r0) * (c1 - c0);
        double norm2 = 0.0;
        for (int k = 0; k < channels; ++k) {
          const float* ch = map + k * plane;
          double s = 0.0;
          for (int y = r0; y < r1; ++y) {
            for (int x = c0; x < c1; ++x) {
              const double v = ch[static_cast<size_t>(y) * width + x];
              s += gem ? std::pow(std::max(v, 0.0), pooling.p) : v;
            }
          }
          double v = s / n;
          if (gem) v = std::pow(v, 1.0 / pooling.p);
          if (pooling.power != 1.0)
            v = std::copysign(std::pow(std::abs(v), pooling.power), v);
          o[k] = static_cast<float>(v);
          norm2 += v * v;
        }
        if (pooling.cell_l2 && norm2 > 0.0) {
          const double scale = 1.0 / std::sqrt(norm2);
          for (int k = 0; k < channels; ++k)
            o[k] = static_cast<float>(o[k] * scale);
        }
        o += channels;
      }
    }
  }
  if (pooling.cell_l2) {
    const float scale =
        static_cast<float>(1.0 / std::sqrt(PoolingCells(pooling.grids)));
    for (float* q = out; q != o; ++q) *q *= scale;
  }
}

}  // namespace artis::deep
