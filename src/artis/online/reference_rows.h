#pragma once

// Private: the rows an on-line matcher compares every frame with (reference
// frame descriptors, or pooled reference windows), stored as float32 or
// as half floats, and the per-frame products against them (dot_kernels.h)
// on a given number of OpenMP threads.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "artis/util/types.h"

namespace artis::online::internal {

class ReferenceRows {
 public:
  ReferenceRows() = default;
  /// `half`: store the rows as half floats; rows() then holds the same
  /// rounded values, so that norms (and SAD) agree with the products.
  /// `num_threads`: 0 = OpenMP's default.
  ReferenceRows(Descriptors rows, bool half, int num_threads);

  const Descriptors& rows() const { return rows_; }
  int m() const { return static_cast<int>(rows_.rows()); }
  int d() const { return static_cast<int>(rows_.cols()); }

  /// y = rows * x (m values), or with `sad` y_i = |rows_i - x|_1.
  void Products(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                float* y,
                bool sad = false) const;

 private:
  Descriptors rows_;
  std::vector<uint16_t> half_;  // empty unless stored as half floats
  int num_threads_ = 1;
};

}  // namespace artis::online::internal
