#pragma once

// Pooling a CNN layer's feature map (C x H x W, cv::dnn's NCHW order) into
// one frame vector that keeps where in the frame things are: a spatial
// pyramid of g x g grids (Lazebnik, Schmid & Ponce, CVPR 2006; on CNN maps:
// He et al.'s SPP, ECCV 2014), generalised-mean pooling per cell (GeM:
// Radenovic, Tolias & Chum, TPAMI 2018; p = 1 is the average, large p tends
// to the maximum), a signed power per value (the power normalisation of
// Perronnin, Sanchez & Mensink, ECCV 2010) and L2 per cell (so that every
// cell counts equally, as the blocks of features::StackedFeatures).
//
// The "cnn" method uses it when CnnFeatureOptions::pool_grids is not empty
// (docs/FEATURES.md, "Spatial pooling of the CNN's feature map"); the default
// (empty) keeps the network's own global average pool.

#include <string>
#include <vector>

namespace artis::deep {

/// How a C x H x W map becomes C * sum(g^2) floats.
struct FeatureMapPooling {
  /// Grid sizes, each g >= 1: a g x g grid of cells per entry, in order
  /// (e.g. {1, 2}: the whole map, then 2 x 2 cells). Cell (r, c) of grid g
  /// spans rows [floor(r H / g), ceil((r + 1) H / g)) and the same for
  /// columns (PyTorch's adaptive pooling bounds: cells overlap by one row
  /// when g does not divide H).
  std::vector<int> grids = {1};
  /// GeM exponent p >= 1 per cell and channel: (mean of max(x, 0)^p)^(1/p);
  /// p = 1 is the plain average (negative values kept).
  double p = 1.0;
  /// Signed power per pooled value, sign(v) |v|^power (1 = none; 0.5 = the
  /// signed square root). Must be > 0.
  double power = 1.0;
  /// L2-normalise each cell's C values, then scale the whole vector by
  /// 1/sqrt(cells) (unit norm when no cell is zero).
  bool cell_l2 = false;

  bool Check(std::string* why = nullptr) const;
};

/// Number of cells of `grids` (sum of g^2).
int PoolingCells(const std::vector<int>& grids);

/// Pools one map of `channels` x `height` x `width` floats (`map`, channel
/// major) into PoolingCells(pooling.grids) * channels floats at `out`: per
/// grid, per cell in row-major order, the cell's C pooled values. Throws
/// std::invalid_argument on bad sizes or options (a grid finer than
/// the map included).
void PoolFeatureMap(const float* map,
                    int channels,
                    int height,
                    int width,
                    const FeatureMapPooling& pooling,
                    float* out);

}  // namespace artis::deep
