#pragma once

// Private: running mean / variance of the on-line matchers' values (Chan et
// al.'s merge of Welford accumulators).

namespace artis::online::internal {

struct RunningStats {
  double count = 0.0;
  double mean = 0.0;
  double m2 = 0.0;

  void AddBatch(double n, double batch_mean, double batch_m2) {
    if (n <= 0.0) return;
    const double total = count + n;
    const double delta = batch_mean - mean;
    mean += delta * n / total;
    m2 += batch_m2 + delta * delta * count * n / total;
    count = total;
  }
  template <typename Vec>
  void AddValues(const Vec& v) {
    const double n = static_cast<double>(v.size());
    if (n <= 0.0) return;
    const double bm = v.template cast<double>().mean();
    const double bm2 = (v.template cast<double>().array() - bm).square().sum();
    AddBatch(n, bm, bm2);
  }
  double Variance() const { return count > 1.0 ? m2 / (count - 1.0) : 0.0; }
};

}  // namespace artis::online::internal
