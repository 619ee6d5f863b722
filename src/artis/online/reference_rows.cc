#include "reference_rows.h"

#include <omp.h>

#include <algorithm>
#include <utility>

#include "artis/util/dot_kernels.h"

namespace artis::online::internal {

ReferenceRows::ReferenceRows(Descriptors rows, bool half, int num_threads)
    : rows_(std::move(rows)), num_threads_(num_threads) {
  if (half) {
    half_.resize(static_cast<size_t>(rows_.size()));
    util::FloatToHalf(rows_.data(), rows_.size(), half_.data());
    util::HalfToFloat(half_.data(), rows_.size(), rows_.data());
  }
}

void ReferenceRows::Products(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                             float* y,
                             bool sad) const {
  const int M = m();
  const int D = d();
  const Eigen::RowVectorXf xc = x;  // contiguous
  const bool half = !half_.empty();
  auto run = [&](int r0, int r1) {
    if (sad && half) {
      util::SadRowsF16(half_.data(), D, xc.data(), r0, r1, y);
    } else if (sad) {
      util::SadRowsF32(rows_.data(), D, xc.data(), r0, r1, y);
    } else if (half) {
      util::DotRowsF16(half_.data(), D, xc.data(), r0, r1, y);
    } else {
      util::DotRowsF32(rows_.data(), D, xc.data(), r0, r1, y);
    }
  };
  const int threads = num_threads_ > 0 ? num_threads_ : omp_get_max_threads();
  if (threads <= 1 || M < 256) {
    run(0, M);
    return;
  }
  const int block = (M + threads - 1) / threads;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int b = 0; b < threads; ++b) {
    const int r0 = b * block;
    const int r1 = std::min(M, r0 + block);
    if (r0 < r1) run(r0, r1);
  }
}

}  // namespace artis::online::internal
