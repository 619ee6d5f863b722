#pragma once

// Descriptor runs with known structure for the on-line tests: every action
// is a path through a few random key descriptors; a run concatenates
// segments of actions (in any order), each time-warped to its own length,
// plus Gaussian noise. Another "person" = other lengths, warps and noise.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/util/types.h"

namespace artis::online::test {

struct ActionModel {
  std::vector<Eigen::RowVectorXf> keys;
};

inline std::vector<ActionModel> MakeActions(int num_actions,
                                            int dim,
                                            int keys_per_action,
                                            unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<ActionModel> models(num_actions);
  for (auto& m : models) {
    for (int k = 0; k < keys_per_action; ++k) {
      Eigen::RowVectorXf v(dim);
      for (int i = 0; i < dim; ++i) v[i] = g(rng);
      m.keys.push_back(v);
    }
  }
  return models;
}

struct RunSpec {
  std::vector<int> order;    // action ids
  std::vector<int> lengths;  // frames per segment
  float noise = 0.1f;
  float warp = 1.0f;  // u = (k / L)^warp inside a segment
  unsigned seed = 1;
};

inline std::vector<std::string> ActionNames(int n) {
  std::vector<std::string> names;
  for (int a = 0; a < n; ++a) names.push_back(std::string(1, char('A' + a)));
  return names;
}

inline Descriptors MakeRun(const std::vector<ActionModel>& models,
                           const RunSpec& spec,
                           io::RunLabels* labels) {
  std::mt19937 rng(spec.seed);
  std::normal_distribution<float> g(0.0f, spec.noise);
  const int dim = static_cast<int>(models[0].keys[0].size());
  int total = 0;
  for (int l : spec.lengths) total += l;
  Descriptors run(total, dim);
  const auto names = ActionNames(static_cast<int>(models.size()));
  labels->segments.clear();
  int f = 0;
  for (size_t s = 0; s < spec.order.size(); ++s) {
    const auto& keys = models[spec.order[s]].keys;
    const int L = spec.lengths[s];
    io::Segment seg;
    seg.action = names[spec.order[s]];
    seg.action_id = spec.order[s];
    seg.start = f;
    seg.end = f + L - 1;
    labels->segments.push_back(seg);
    for (int k = 0; k < L; ++k, ++f) {
      const double u =
          std::pow(static_cast<double>(k) / L, spec.warp) * (keys.size() - 1);
      const int k0 = std::min<int>(static_cast<int>(u), keys.size() - 2);
      const float a = static_cast<float>(u - k0);
      run.row(f) = (1.0f - a) * keys[k0] + a * keys[k0 + 1];
      for (int i = 0; i < dim; ++i) run(f, i) += g(rng);
    }
  }
  return run;
}

}  // namespace artis::online::test
