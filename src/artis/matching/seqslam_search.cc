#include "artis/matching/seqslam_search.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "artis/util/check.h"

namespace artis::matching {

bool SeqslamSearchOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(ds, 1);
  ARTIS_CHECK_OPTION(
      placement != TrajectoryPlacement::kCentred || ds % 2 == 0,
      ds,
      "must be even for centred placement (OpenSeqSLAM forces it even)");
  ARTIS_CHECK_OPTION_GE(vmin, 0.0);
  ARTIS_CHECK_OPTION_GE(vmax, vmin);
  ARTIS_CHECK_OPTION_GT(vstep, 0.0);
  ARTIS_CHECK_OPTION((vmax - vmin) / vstep <= 1000.0,
                     vstep,
                     "gives more than 1000 velocities");
  ARTIS_CHECK_OPTION_GE(rwindow, 0);
  ARTIS_CHECK_OPTION_GE(max_ratio, 0.0);
  ARTIS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

std::vector<double> SeqslamSearchOptions::Velocities() const {
  std::vector<double> v;
  const int count =
      static_cast<int>(std::floor((vmax - vmin) / vstep + 1e-9)) + 1;
  for (int i = 0; i < count; ++i) v.push_back(vmin + i * vstep);
  return v;
}

namespace {

using Index = Eigen::Index;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Precomputed trajectory offsets.
struct Plan {
  int ds = 0;
  int lead = 0;  // columns before N in the window (ds/2 or ds)
  std::vector<std::vector<Index>> offsets;  // [v][k], k = 0..ds
  std::vector<Index> limit;                 // rows s < limit[v] stay inside
};

Plan MakePlan(const SeqslamSearchOptions& options, Index m) {
  Plan plan;
  plan.ds = options.ds;
  plan.lead = options.placement == TrajectoryPlacement::kCentred
                  ? options.ds / 2
                  : options.ds;
  for (double v : options.Velocities()) {
    std::vector<Index> off(options.ds + 1);
    for (int k = 0; k <= options.ds; ++k) {
      off[k] = static_cast<Index>(std::floor(k * v + 1e-9));
    }
    plan.limit.push_back(std::max<Index>(0, m - off[options.ds]));
    plan.offsets.push_back(std::move(off));
  }
  return plan;
}

Match SearchFrame(const MatrixXf& D,
                  const SeqslamSearchOptions& options,
                  const Plan& plan,
                  Index N,
                  float* acc,
                  float* best) {
  const Index m = D.rows();
  const Index n = D.cols();
  Match match;
  match.obs_frame = static_cast<int>(N);
  const Index c0 = N - plan.lead;
  if (c0 < 0 || c0 + plan.ds >= n) return match;
  std::fill(best, best + m, kInf);
  for (size_t v = 0; v < plan.offsets.size(); ++v) {
    const Index limit = plan.limit[v];
    if (limit <= 0) continue;
    const Index* off = plan.offsets[v].data();
    const float* first = D.col(c0).data() + off[0];
    for (Index s = 0; s < limit; ++s) acc[s] = first[s];
    for (int k = 1; k <= plan.ds; ++k) {
      const float* c = D.col(c0 + k).data() + off[k];
#pragma omp simd
      for (Index s = 0; s < limit; ++s) acc[s] += c[s];
    }
#pragma omp simd
    for (Index s = 0; s < limit; ++s)
      best[s] = acc[s] < best[s] ? acc[s] : best[s];
  }
  Index s_best = -1;
  float v_best = kInf;
  for (Index s = 0; s < m; ++s) {
    if (best[s] < v_best) {
      v_best = best[s];
      s_best = s;
    }
  }
  if (s_best < 0) {
    match.score = kInf;
    return match;  // every trajectory leaves the reference
  }
  const Index h = options.rwindow / 2;
  const Index lo = std::max<Index>(0, s_best - h);
  const Index hi = std::min(
      m - 1, options.exclusion_end_inclusive ? s_best + h : s_best + h - 1);
  float second = kInf;
  for (Index s = 0; s < lo; ++s) second = best[s] < second ? best[s] : second;
  for (Index s = hi + 1; s < m; ++s)
    second = best[s] < second ? best[s] : second;
  match.score = v_best;
  match.ratio = std::isinf(second) ? 0.0f : v_best / second;

  Index ref = s_best + plan.lead;
  const bool aware = options.placement == TrajectoryPlacement::kTrailing ||
                     options.velocity_aware_index;
  if (aware) {
    // The best velocity of the winning start row (first on ties).
    float vb = kInf;
    for (size_t v = 0; v < plan.offsets.size(); ++v) {
      if (s_best >= plan.limit[v]) continue;
      float sum = 0.0f;
      for (int k = 0; k <= plan.ds; ++k)
        sum += D(s_best + plan.offsets[v][k], c0 + k);
      if (sum < vb) {
        vb = sum;
        ref = s_best + plan.offsets[v][plan.lead];
      }
    }
  }
  if (match.ratio <= options.max_ratio) match.ref_frame = static_cast<int>(ref);
  return match;
}

void CheckMatrix(const MatrixXf& D) {
  ARTIS_THROW_CHECK(D.rows() > 0 && D.cols() > 0,
                    "SeqslamSearch: empty difference matrix ("
                        << D.rows() << " x " << D.cols() << ")");
}

}  // namespace

void SeqslamSearch(const MatrixXf& difference,
                   const SeqslamSearchOptions& options,
                   Matches* matches) {
  ThrowIfInvalid(options, "SeqslamSearchOptions");
  ARTIS_THROW_CHECK(matches != nullptr, "SeqslamSearch: null output");
  CheckMatrix(difference);
  // An all-NaN matrix (e.g. features of a blank video) has no minimum: every
  // "match" would be noise. (Not checked per frame in SeqslamSearchFrame.)
  ARTIS_THROW_CHECK(!difference.array().isNaN().all(),
                    "SeqslamSearch: the difference matrix ("
                        << difference.rows() << " x " << difference.cols()
                        << ") holds only NaN values");
  const Index m = difference.rows();
  const Index n = difference.cols();
  const Plan plan = MakePlan(options, m);
  matches->assign(n, Match{});
  const int threads =
      options.num_threads > 0 ? options.num_threads : omp_get_max_threads();
#pragma omp parallel num_threads(threads)
  {
    std::vector<float> acc(m), best(m);
#pragma omp for schedule(dynamic, 16)
    for (Index N = 0; N < n; ++N) {
      (*matches)[N] =
          SearchFrame(difference, options, plan, N, acc.data(), best.data());
    }
  }
}

Match SeqslamSearchFrame(const MatrixXf& difference,
                         const SeqslamSearchOptions& options,
                         int obs_frame) {
  ThrowIfInvalid(options, "SeqslamSearchOptions");
  CheckMatrix(difference);
  ARTIS_THROW_CHECK(obs_frame >= 0 && obs_frame < difference.cols(),
                    "SeqslamSearchFrame: obs_frame " << obs_frame
                                                     << " outside 0.."
                                                     << difference.cols() - 1);
  const Plan plan = MakePlan(options, difference.rows());
  std::vector<float> acc(difference.rows()), best(difference.rows());
  return SearchFrame(
      difference, options, plan, obs_frame, acc.data(), best.data());
}

}  // namespace artis::matching
