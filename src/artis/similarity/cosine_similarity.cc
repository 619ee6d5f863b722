#include "artis/similarity/cosine_similarity.h"

#include <cmath>

#include "artis/similarity/gemm.h"
#include "artis/util/check.h"
#include "artis/util/finite.h"

namespace artis::similarity {
namespace {

Descriptors NormalizedRows(const Descriptors& X) {
  Descriptors out = X;
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    const float norm = out.row(i).norm();
    if (norm > 0.0f) out.row(i) /= norm;
  }
  return out;
}

// Mean and std of values[i], accumulated in double.
template <typename Expr>
void MeanStd(const Expr& values,
             bool population,
             double* mean,
             double* stddev) {
  const double count = static_cast<double>(values.size());
  double sum = 0.0;
  for (Eigen::Index i = 0; i < values.size(); ++i) sum += values(i);
  *mean = sum / count;
  double ss = 0.0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double d = values(i) - *mean;
    ss += d * d;
  }
  const double dof = population ? count : count - 1.0;
  *stddev = dof > 0.0 ? std::sqrt(ss / dof) : 0.0;
}

}  // namespace

bool CosineSimilarityOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(std::isfinite(k), k, "must be finite");
  ARTIS_CHECK_OPTION(!std::isnan(below_threshold_value),
                     below_threshold_value,
                     "must not be NaN");
  return true;
}

float CosineSimilarityResult::ThresholdAt(Eigen::Index i,
                                          Eigen::Index j) const {
  switch (scope) {
    case ThresholdScope::kPerRow:
      return thresholds[i];
    case ThresholdScope::kPerColumn:
      return thresholds[j];
    case ThresholdScope::kGlobal:
    default:
      return thresholds[0];
  }
}

MatrixXf CosineSimilarityMatrix(const Descriptors& reference,
                                const Descriptors& observation,
                                bool normalize) {
  ARTIS_THROW_CHECK(reference.rows() >= 1 && observation.rows() >= 1,
                    "CosineSimilarityMatrix: empty input ("
                        << reference.rows() << " reference, "
                        << observation.rows() << " observation rows)");
  ARTIS_THROW_CHECK(reference.cols() == observation.cols(),
                    "CosineSimilarityMatrix: reference has "
                        << reference.cols() << " dimensions, observation "
                        << observation.cols());
  ARTIS_THROW_CHECK(AllFinite(reference) && AllFinite(observation),
                    "CosineSimilarityMatrix: features contain NaN or Inf");
  MatrixXf out(reference.rows(), observation.rows());
  const auto product = [&](const Descriptors& r, const Descriptors& o) {
    MultiplyABt(r.data(),
                r.rows(),
                o.data(),
                o.rows(),
                r.cols(),
                1.0f,
                out.data(),
                out.rows());
  };
  if (normalize) {
    product(NormalizedRows(reference), NormalizedRows(observation));
  } else {
    product(reference, observation);
  }
  return out;
}

void ThresholdSimilarity(const CosineSimilarityOptions& options,
                         MatrixXf* A,
                         CosineSimilarityResult* result) {
  ThrowIfInvalid(options, "CosineSimilarityOptions");
  ARTIS_THROW_CHECK(A != nullptr && result != nullptr,
                    "ThresholdSimilarity: null output");
  ARTIS_THROW_CHECK(A->size() >= 1, "ThresholdSimilarity: empty matrix");
  const Eigen::Map<const Eigen::VectorXf> all(A->data(), A->size());
  MeanStd(all, options.population_std, &result->mean, &result->stddev);
  const Eigen::Index m = A->rows();
  const Eigen::Index n = A->cols();
  result->scope = options.scope;
  switch (options.scope) {
    case ThresholdScope::kGlobal:
      result->thresholds.resize(1);
      result->thresholds[0] =
          static_cast<float>(result->mean + options.k * result->stddev);
      break;
    case ThresholdScope::kPerRow:
      result->thresholds.resize(m);
      for (Eigen::Index i = 0; i < m; ++i) {
        double mean = 0.0, sd = 0.0;
        MeanStd(A->row(i), options.population_std, &mean, &sd);
        result->thresholds[i] = static_cast<float>(mean + options.k * sd);
      }
      break;
    case ThresholdScope::kPerColumn:
      result->thresholds.resize(n);
      for (Eigen::Index j = 0; j < n; ++j) {
        double mean = 0.0, sd = 0.0;
        MeanStd(A->col(j), options.population_std, &mean, &sd);
        result->thresholds[j] = static_cast<float>(mean + options.k * sd);
      }
      break;
  }
  const float fill = options.below_threshold_value;
  const Eigen::VectorXf& th = result->thresholds;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < m; ++i) {
      const float t = options.scope == ThresholdScope::kGlobal   ? th[0]
                      : options.scope == ThresholdScope::kPerRow ? th[i]
                                                                 : th[j];
      float& a = (*A)(i, j);
      if (a < t) a = fill;
    }
  }
}

void CosineSimilarity(const Descriptors& reference,
                      const Descriptors& observation,
                      const CosineSimilarityOptions& options,
                      CosineSimilarityResult* result) {
  ThrowIfInvalid(options, "CosineSimilarityOptions");
  ARTIS_THROW_CHECK(result != nullptr, "CosineSimilarity: null result");
  result->thresholded =
      CosineSimilarityMatrix(reference, observation, options.normalize);
  if (options.keep_similarity) {
    result->similarity = result->thresholded;
  } else {
    result->similarity.resize(0, 0);
  }
  ThresholdSimilarity(options, &result->thresholded, result);
}

}  // namespace artis::similarity
