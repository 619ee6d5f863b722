#include "artis/eval/class_coverage.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>
#include <utility>

#include "artis/eval/label_index.h"
#include "artis/util/check.h"

namespace artis::eval {
namespace {

double Ratio(int num, int den) {
  return den == 0 ? 0.0 : static_cast<double>(num) / den;
}

std::string ClassLabel(const std::vector<std::string>& names, int cls) {
  if (cls >= 0 && cls < static_cast<int>(names.size()) && !names[cls].empty())
    return names[cls];
  return "#" + std::to_string(cls);
}

CoverageCounts BestOf(const std::vector<CoverageCounts>& sweep) {
  CoverageCounts best;
  bool first = true;
  for (const auto& c : sweep) {
    if (first || c.f1 > best.f1) best = c;
    first = false;
  }
  return best;
}

std::string CountsLine(const CoverageCounts& c) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "threshold " << c.threshold
      << ": TP " << c.tp << " FP " << c.fp << " FN " << c.fn << "  precision "
      << c.precision << " recall " << c.recall << " F1 " << c.f1;
  return out.str();
}

// Builds the areas and a lookup (ref key, obs key) -> area index, where the
// keys are classes (kClassUnion) or segment indices (kSegmentPairs).
struct AreaTable {
  std::vector<CoverageArea> areas;
  int num_within = 0;
  int num_between = 0;
  int num_ref_keys = 0;
  int num_obs_keys = 0;
  std::vector<int> lookup;  // num_ref_keys x num_obs_keys, -1 = none
  std::vector<int> only_ref;
  std::vector<int> only_obs;

  int At(int ref_key, int obs_key) const {
    return lookup[ref_key * num_obs_keys + obs_key];
  }
};

AreaTable BuildAreas(const internal::PairLabels& labels, AreaMode mode) {
  AreaTable t;
  const int k = labels.NumClasses();
  std::vector<int> ref_len(k, 0);
  std::vector<int> obs_len(k, 0);
  for (const auto& s : labels.ref) ref_len[s.cls] += s.length();
  for (const auto& s : labels.obs) obs_len[s.cls] += s.length();
  for (int c = 0; c < k; ++c) {
    if (ref_len[c] > 0 && obs_len[c] == 0) t.only_ref.push_back(c);
    if (obs_len[c] > 0 && ref_len[c] == 0) t.only_obs.push_back(c);
  }

  auto new_area = [&](int ref_class, int obs_class, int rl, int ol) {
    CoverageArea a;
    a.ref_class = ref_class;
    a.obs_class = obs_class;
    a.ref_action = ClassLabel(labels.class_names, ref_class);
    a.obs_action = ClassLabel(labels.class_names, obs_class);
    a.within_class = ref_class == obs_class;
    a.ref_length = rl;
    a.obs_length = ol;
    return a;
  };

  std::vector<std::pair<int, int>> keys;  // in area order
  if (mode == AreaMode::kClassUnion) {
    t.num_ref_keys = k;
    t.num_obs_keys = k;
    for (int c = 0; c < k; ++c) {
      if (ref_len[c] > 0 && obs_len[c] > 0) keys.emplace_back(c, c);
    }
    for (int cr = 0; cr < k; ++cr) {
      for (int co = 0; co < k; ++co) {
        if (cr != co && ref_len[cr] > 0 && obs_len[co] > 0)
          keys.emplace_back(cr, co);
      }
    }
    for (const auto& [cr, co] : keys) {
      CoverageArea a = new_area(cr, co, ref_len[cr], obs_len[co]);
      for (const auto& r : labels.ref) {
        if (r.cls != cr) continue;
        for (const auto& o : labels.obs) {
          if (o.cls == co) a.rects.push_back({r.start, r.end, o.start, o.end});
        }
      }
      t.areas.push_back(std::move(a));
    }
  } else {
    const int nr = static_cast<int>(labels.ref.size());
    const int no = static_cast<int>(labels.obs.size());
    t.num_ref_keys = nr;
    t.num_obs_keys = no;
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < nr; ++i) {
        for (int j = 0; j < no; ++j) {
          const bool within = labels.ref[i].cls == labels.obs[j].cls;
          if (within == (pass == 0)) keys.emplace_back(i, j);
        }
      }
    }
    for (const auto& [i, j] : keys) {
      const auto& r = labels.ref[i];
      const auto& o = labels.obs[j];
      CoverageArea a = new_area(r.cls, o.cls, r.length(), o.length());
      a.rects.push_back({r.start, r.end, o.start, o.end});
      t.areas.push_back(std::move(a));
    }
  }
  t.lookup.assign(static_cast<size_t>(t.num_ref_keys) * t.num_obs_keys, -1);
  for (size_t a = 0; a < keys.size(); ++a) {
    t.lookup[keys[a].first * t.num_obs_keys + keys[a].second] =
        static_cast<int>(a);
    if (t.areas[a].within_class) {
      ++t.num_within;
    } else {
      ++t.num_between;
    }
  }
  return t;
}

}  // namespace

const char* AreaModeName(AreaMode mode) {
  for (const auto& n : EnumNames(mode))
    if (n.value == mode && !n.alias) return n.name;
  return "unknown";
}

std::vector<double> ClassCoverageOptions::DefaultSweepThresholds() {
  std::vector<double> t;
  for (int i = 0; i <= 20; ++i) t.push_back(i * 0.05);
  return t;
}

bool ClassCoverageOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(
      std::isfinite(fixed_threshold), fixed_threshold, "must be finite");
  ARTIS_CHECK_OPTION_GE(fixed_threshold, 0.0);
  ARTIS_CHECK_OPTION(
      !sweep_thresholds.empty(), sweep_thresholds.size(), "must be non-empty");
  for (size_t i = 0; i < sweep_thresholds.size(); ++i) {
    const double t = sweep_thresholds[i];
    ARTIS_CHECK_OPTION(std::isfinite(t) && t >= 0.0,
                       t,
                       "(sweep_thresholds[" + std::to_string(i) +
                           "]) must be finite and >= 0");
    ARTIS_CHECK_OPTION(i == 0 || t > sweep_thresholds[i - 1],
                       t,
                       "(sweep_thresholds[" + std::to_string(i) +
                           "]) must be greater than the previous threshold");
  }
  return true;
}

void CoverageCounts::UpdateRatios() {
  precision = Ratio(tp, tp + fp);
  recall = Ratio(tp, tp + fn);
  f1 = precision + recall > 0.0
           ? 2.0 * precision * recall / (precision + recall)
           : 0.0;
}

CoverageCounts ClassCoverageResult::CountsAt(double threshold) const {
  CoverageCounts c;
  c.threshold = threshold;
  for (const auto& a : areas) {
    const bool hit = a.IsHit(threshold);
    if (a.within_class) {
      if (hit) {
        ++c.tp;
      } else {
        ++c.fn;
      }
    } else if (hit) {
      ++c.fp;
    }
  }
  c.UpdateRatios();
  return c;
}

std::vector<CoverageArea> CoverageAreas(const io::RunLabels& ref_labels,
                                        const io::RunLabels& obs_labels,
                                        AreaMode mode) {
  return BuildAreas(internal::IndexPairLabels(ref_labels, obs_labels), mode)
      .areas;
}

RunPairClasses ClassifySegments(const io::RunLabels& ref_labels,
                                const io::RunLabels& obs_labels) {
  const internal::PairLabels labels =
      internal::IndexPairLabels(ref_labels, obs_labels);
  RunPairClasses out;
  out.names = labels.class_names;
  for (const auto& s : labels.ref) out.ref_segments.push_back(s.cls);
  for (const auto& s : labels.obs) out.obs_segments.push_back(s.cls);
  return out;
}

ClassCoverageResult EvaluateClassCoverage(const Matches& matches,
                                          const io::RunLabels& ref_labels,
                                          const io::RunLabels& obs_labels,
                                          const ClassCoverageOptions& options) {
  ThrowIfInvalid(options, "ClassCoverageOptions");
  const internal::PairLabels labels =
      internal::IndexPairLabels(ref_labels, obs_labels);
  AreaTable table = BuildAreas(labels, options.area_mode);

  ClassCoverageResult r;
  r.area_mode = options.area_mode;
  r.class_names = labels.class_names;
  r.classes_only_in_reference = table.only_ref;
  r.classes_only_in_observation = table.only_obs;
  r.num_within_areas = table.num_within;
  r.num_between_areas = table.num_between;
  r.num_matches = static_cast<int>(matches.size());

  const std::vector<std::pair<int, int>> points =
      internal::MatchedPoints(matches, &r.num_no_match, &r.num_duplicates);

  const bool by_class = options.area_mode == AreaMode::kClassUnion;
  for (const auto& [obs, ref] : points) {
    const int rk = by_class ? labels.RefClass(ref) : labels.RefSegment(ref);
    const int ok = by_class ? labels.ObsClass(obs) : labels.ObsSegment(obs);
    if (rk < 0 || ok < 0) {
      ++r.num_unlabelled;
      continue;
    }
    const int a = table.At(rk, ok);
    ARTIS_THROW_CHECK(a >= 0, "internal error: labelled point without area");
    CoverageArea& area = table.areas[a];
    ++area.matched_points;
    if (area.within_class) {
      ++r.num_in_within_areas;
    } else {
      ++r.num_in_between_areas;
    }
  }
  for (auto& area : table.areas) {
    area.coverage = static_cast<double>(area.matched_points) /
                    std::min(area.ref_length, area.obs_length);
  }
  r.areas = std::move(table.areas);

  for (double t : options.sweep_thresholds) r.sweep.push_back(r.CountsAt(t));
  r.at_fixed = r.CountsAt(options.fixed_threshold);
  r.best = BestOf(r.sweep);
  return r;
}

std::string ClassCoverageResult::Report() const {
  std::ostringstream out;
  out << "Class-coverage evaluation (" << AreaModeName(area_mode)
      << "): " << num_within_areas << " within-class areas, "
      << num_between_areas << " between-class areas\n";
  out << "matches: " << num_matches << " given, " << num_no_match
      << " without match, " << num_duplicates << " duplicates, "
      << num_unlabelled << " with an unlabelled frame, " << num_in_within_areas
      << " in within-class areas, " << num_in_between_areas
      << " in between-class areas\n";
  auto list = [&](const char* what, const std::vector<int>& classes) {
    if (classes.empty()) return;
    out << "classes only in the " << what << ":";
    for (int c : classes) out << " " << ClassLabel(class_names, c);
    out << "\n";
  };
  list("reference", classes_only_in_reference);
  list("observation", classes_only_in_observation);
  out << "areas (ref action x obs action: points / min(ref, obs) = "
         "coverage):\n";
  for (const auto& a : areas) {
    out << "  " << (a.within_class ? "within " : "between") << " "
        << a.ref_action << " x " << a.obs_action << ": " << a.matched_points
        << " / min(" << a.ref_length << ", " << a.obs_length
        << ") = " << std::fixed << std::setprecision(3) << a.coverage << "\n";
    out.unsetf(std::ios::fixed);
  }
  out << "fixed " << CountsLine(at_fixed) << "\n";
  out << "best  " << CountsLine(best) << "\n";
  out << "sweep:\n";
  for (const auto& c : sweep) out << "  " << CountsLine(c) << "\n";
  return out.str();
}

CoverageSummary SummarizeClassCoverage(
    const std::vector<ClassCoverageResult>& results) {
  CoverageSummary s;
  s.pairs = static_cast<int>(results.size());
  if (results.empty()) return s;
  s.sweep = results.front().sweep;
  s.at_fixed = results.front().at_fixed;
  for (auto& c : s.sweep) c.tp = c.fp = c.fn = 0;
  s.at_fixed.tp = s.at_fixed.fp = s.at_fixed.fn = 0;
  for (size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    ARTIS_THROW_CHECK(r.sweep.size() == s.sweep.size(),
                      "SummarizeClassCoverage: results["
                          << i << "] has " << r.sweep.size()
                          << " sweep thresholds, results[0] has "
                          << s.sweep.size());
    ARTIS_THROW_CHECK(r.at_fixed.threshold == s.at_fixed.threshold,
                      "SummarizeClassCoverage: results["
                          << i << "] has fixed threshold "
                          << r.at_fixed.threshold << ", results[0] "
                          << s.at_fixed.threshold);
    for (size_t j = 0; j < s.sweep.size(); ++j) {
      ARTIS_THROW_CHECK(r.sweep[j].threshold == s.sweep[j].threshold,
                        "SummarizeClassCoverage: results["
                            << i << "] sweep threshold " << j << " differs");
      s.sweep[j].tp += r.sweep[j].tp;
      s.sweep[j].fp += r.sweep[j].fp;
      s.sweep[j].fn += r.sweep[j].fn;
    }
    s.at_fixed.tp += r.at_fixed.tp;
    s.at_fixed.fp += r.at_fixed.fp;
    s.at_fixed.fn += r.at_fixed.fn;
  }
  for (auto& c : s.sweep) c.UpdateRatios();
  s.at_fixed.UpdateRatios();
  s.best = BestOf(s.sweep);
  return s;
}

std::string CoverageSummary::Report() const {
  std::ostringstream out;
  out << "Class-coverage summary over " << pairs << " pairs (micro-average)\n";
  out << "fixed " << CountsLine(at_fixed) << "\n";
  out << "best  " << CountsLine(best) << "\n";
  return out.str();
}

}  // namespace artis::eval
