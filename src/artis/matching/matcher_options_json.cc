#include "artis/matching/matcher_options_json.h"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "artis/util/check.h"

namespace artis::matching {
namespace {

using nlohmann::json;

// ---- Enum names
// ----------------------------------------------------------------
template <typename E>
using EnumNames = std::vector<std::pair<E, const char*>>;

const EnumNames<deep::RankPoolingNonlinearity> kNonlinearity = {
    {deep::RankPoolingNonlinearity::kSsr, "ssr"},
    {deep::RankPoolingNonlinearity::kNone, "none"},
    {deep::RankPoolingNonlinearity::kTanh, "tanh"},
    {deep::RankPoolingNonlinearity::kRootExpand, "root_expand"}};
const EnumNames<deep::RankPoolingSolver> kSolver = {
    {deep::RankPoolingSolver::kCeres, "ceres"},
    {deep::RankPoolingSolver::kApproximate, "approximate"}};
const EnumNames<deep::ApproximateRankPoolingInput> kApproxInput = {
    {deep::ApproximateRankPoolingInput::kRawFrames, "raw_frames"},
    {deep::ApproximateRankPoolingInput::kPreprocessed, "preprocessed"}};
const EnumNames<deep::CeresInterface> kCeresInterface = {
    {deep::CeresInterface::kTinySolver, "tiny_solver"},
    {deep::CeresInterface::kSolve, "solve"}};
const EnumNames<similarity::ThresholdScope> kScope = {
    {similarity::ThresholdScope::kGlobal, "global"},
    {similarity::ThresholdScope::kPerRow, "per_row"},
    {similarity::ThresholdScope::kPerColumn, "per_column"}};
const EnumNames<PooledFrameAnchor> kAnchor = {
    {PooledFrameAnchor::kCentre, "centre"}, {PooledFrameAnchor::kEnd, "end"}};
const EnumNames<MatchMethod> kMethod = {{MatchMethod::kFhdof, "fhdof"},
                                        {MatchMethod::kSeqslam, "seqslam"},
                                        {MatchMethod::kTpdf, "tpdf"},
                                        {MatchMethod::kTrack, "track"}};
const EnumNames<tracking::ZScore> kZScore = {
    {tracking::ZScore::kColumn, "column"},
    {tracking::ZScore::kRow, "row"},
    {tracking::ZScore::kNone, "none"}};
const EnumNames<tracking::OfflinePath> kOfflinePath = {
    {tracking::OfflinePath::kViterbi, "viterbi"},
    {tracking::OfflinePath::kPosterior, "posterior"},
    {tracking::OfflinePath::kFiltered, "filtered"}};
const EnumNames<similarity::DifferenceMetric> kMetric = {
    {similarity::DifferenceMetric::kSsd, "ssd"},
    {similarity::DifferenceMetric::kSad, "sad"}};
const EnumNames<similarity::DifferenceNormalisation> kNormalisation = {
    {similarity::DifferenceNormalisation::kDimension, "dimension"},
    {similarity::DifferenceNormalisation::kReferenceCount, "reference_count"},
    {similarity::DifferenceNormalisation::kNone, "none"}};
const EnumNames<similarity::GemmBackend> kGemm = {
    {similarity::GemmBackend::kAuto, "auto"},
    {similarity::GemmBackend::kEigen, "eigen"},
    {similarity::GemmBackend::kBlas, "blas"}};
const EnumNames<similarity::ContrastMode> kContrast = {
    {similarity::ContrastMode::kSquare, "square"},
    {similarity::ContrastMode::kSquareCausal, "square_causal"},
    {similarity::ContrastMode::kReference1d, "reference_1d"}};
const EnumNames<TrajectoryPlacement> kPlacement = {
    {TrajectoryPlacement::kCentred, "centred"},
    {TrajectoryPlacement::kTrailing, "trailing"}};

template <typename E>
std::string NameList(const EnumNames<E>& names) {
  std::string s;
  for (const auto& [v, n] : names) s += (s.empty() ? "" : "|") + std::string(n);
  return s;
}

// ---- Leaf handlers
// ------------------------------------------------------------- A leaf knows
// how to write itself to JSON and to read itself from JSON or text; the
// visitors below list every field once.
struct Leaf {
  std::string help;
  std::function<json()> get;
  std::function<void(const json&, const std::string& path)> set;
};

[[noreturn]] void BadValue(const std::string& path,
                           const json& value,
                           const std::string& expected) {
  throw std::invalid_argument("Option " + path + " = " + value.dump() +
                              ": expected " + expected);
}

double ReadNumber(const json& v, const std::string& path) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "inf" || s == "+inf")
      return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  BadValue(path, v, "a number");
}

json WriteNumber(double x) {
  if (std::isinf(x)) return x > 0 ? json("inf") : json("-inf");
  return json(x);
}

class Builder {
 public:
  explicit Builder(std::map<std::string, Leaf>* leaves, std::string prefix = "")
      : leaves_(leaves), prefix_(std::move(prefix)) {}

  Builder Child(const std::string& name) const {
    return Builder(leaves_, prefix_ + name + ".");
  }

  void operator()(const std::string& name,
                  int* value,
                  const std::string& help) {
    Add(
        name,
        help,
        [value] { return json(*value); },
        [value](const json& v, const std::string& path) {
          if (!v.is_number_integer()) BadValue(path, v, "an integer");
          *value = v.get<int>();
        });
  }
  void operator()(const std::string& name,
                  double* value,
                  const std::string& help) {
    Add(
        name,
        help,
        [value] { return WriteNumber(*value); },
        [value](const json& v, const std::string& path) {
          *value = ReadNumber(v, path);
        });
  }
  void operator()(const std::string& name,
                  float* value,
                  const std::string& help) {
    Add(
        name,
        help,
        [value] { return WriteNumber(*value); },
        [value](const json& v, const std::string& path) {
          *value = static_cast<float>(ReadNumber(v, path));
        });
  }
  void operator()(const std::string& name,
                  bool* value,
                  const std::string& help) {
    Add(
        name,
        help,
        [value] { return json(*value); },
        [value](const json& v, const std::string& path) {
          if (!v.is_boolean()) BadValue(path, v, "true or false");
          *value = v.get<bool>();
        });
  }
  // A list of integers: a JSON array, or text "512,2304" / "[512, 2304]".
  void operator()(const std::string& name,
                  std::vector<int>* value,
                  const std::string& help) {
    Add(
        name,
        help,
        [value] { return json(*value); },
        [value](const json& v, const std::string& path) {
          json a = v;
          if (v.is_string()) {
            std::string text = v.get<std::string>();
            if (text.empty() || text.front() != '[') text = "[" + text + "]";
            try {
              a = json::parse(text);
            } catch (const json::parse_error&) {
              BadValue(path, v, "a list of integers");
            }
          }
          if (!a.is_array()) BadValue(path, v, "a list of integers");
          std::vector<int> out;
          for (const auto& x : a) {
            if (!x.is_number_integer()) BadValue(path, v, "a list of integers");
            out.push_back(x.get<int>());
          }
          *value = out;
        });
  }
  template <typename E>
  void Enum(const std::string& name,
            E* value,
            const EnumNames<E>& names,
            const std::string& help) {
    const std::string list = NameList(names);
    Add(
        name,
        help + " (" + list + ")",
        [value, &names] {
          for (const auto& [v, n] : names)
            if (v == *value) return json(n);
          return json("?");
        },
        [value, &names, list](const json& v, const std::string& path) {
          if (v.is_string()) {
            for (const auto& [e, n] : names) {
              if (v.get<std::string>() == n) {
                *value = e;
                return;
              }
            }
          }
          BadValue(path, v, "one of " + list);
        });
  }

 private:
  void Add(const std::string& name,
           const std::string& help,
           std::function<json()> get,
           std::function<void(const json&, const std::string&)> set) {
    (*leaves_)[prefix_ + name] = Leaf{help, std::move(get), std::move(set)};
  }

  std::map<std::string, Leaf>* leaves_;
  std::string prefix_;
};

void Visit(Builder b, similarity::DifferenceMatrixOptions* o) {
  b.Enum("metric",
         &o->metric,
         kMetric,
         "ssd = sum of squared differences, sad = absolute");
  b.Enum("normalisation",
         &o->normalisation,
         kNormalisation,
         "divisor of the sums: descriptor dimension, number of reference "
         "frames, none");
  b("block_columns", &o->block_columns, "observation columns per GEMM block");
  b("num_threads", &o->num_threads, "threads (0 = all)");
  b.Enum("gemm",
         &o->gemm,
         kGemm,
         "SSD GEMM: OpenBLAS where built with it (auto), eigen, blas");
}

void Visit(Builder b, similarity::ContrastEnhancementOptions* o) {
  b.Enum(
      "mode",
      &o->mode,
      kContrast,
      "square window (paper), its causal variant, or OpenSeqSLAM's 1-D window");
  b("window", &o->window, "window size w (paper/OpenSeqSLAM: 10)");
  b("min_relative_std",
    &o->min_relative_std,
    "windows with std below this x the matrix std give 0");
  b("subtract_min",
    &o->subtract_min,
    "shift the result to be >= 0 (OpenSeqSLAM)");
  b("num_threads", &o->num_threads, "threads (0 = all)");
}

void Visit(Builder b, SeqslamSearchOptions* o) {
  b("ds", &o->ds, "trajectory length in observation frames (OpenSeqSLAM: 10)");
  b("vmin", &o->vmin, "slowest trajectory velocity (0.8)");
  b("vmax", &o->vmax, "fastest trajectory velocity (1.2)");
  b("vstep", &o->vstep, "velocity step (0.1)");
  b("rwindow",
    &o->rwindow,
    "uniqueness exclusion window around the best match (10)");
  b("exclusion_end_inclusive",
    &o->exclusion_end_inclusive,
    "exclusion window [m-R/2, m+R/2] inclusive (Matlab) or [m-R/2, m+R/2)");
  b("max_ratio", &o->max_ratio, "accept a match when best/second-best <= this");
  b.Enum(
      "placement",
      &o->placement,
      kPlacement,
      "trajectory centred on the frame (needs future frames) or ending at it");
  b("velocity_aware_index",
    &o->velocity_aware_index,
    "report the trajectory's row at the frame instead of start + ds/2");
  b("num_threads", &o->num_threads, "threads (0 = all)");
}

void Visit(Builder b, deep::RankPoolingOptions* o) {
  b("C", &o->C, "SVR cost C (VideoDarwin: 1)");
  b("epsilon", &o->epsilon, "epsilon-insensitive tube (0.1)");
  b.Enum("nonlinearity",
         &o->nonlinearity,
         kNonlinearity,
         "on the time-varying means");
  b("reverse", &o->reverse, "also pool the reversed window and concatenate");
  b.Enum("solver",
         &o->solver,
         kSolver,
         "exact SVR with Ceres or Bilen's approximation");
  b.Enum("approximate_input",
         &o->approximate_input,
         kApproxInput,
         "input of the approximate pooling");
  b("solve_in_span",
    &o->solve_in_span,
    "solve in the span of the window (exact, fast)");
  b.Enum("ceres_interface",
         &o->ceres_interface,
         kCeresInterface,
         "Ceres entry point");
  b("window", &o->window, "pooling window W in frames");
  b("stride", &o->stride, "step between window starts");
  b("include_last_window",
    &o->include_last_window,
    "n-W+1 windows instead of n-W");
  b("warm_start",
    &o->warm_start,
    "start each solve from the previous window's");
  b("num_threads", &o->num_threads, "threads (0 = all)");
  b("tolerance", &o->tolerance, "solver gradient tolerance");
  b("max_iterations", &o->max_iterations, "solver iteration limit");
}

void Visit(Builder b, similarity::CosineSimilarityOptions* o) {
  b("normalize", &o->normalize, "L2-normalise features first (paper)");
  b("k", &o->k, "threshold T = mean + k std (paper: 0.5)");
  b.Enum("scope",
         &o->scope,
         kScope,
         "one threshold for the matrix (paper), per row or column");
  b("population_std", &o->population_std, "std with N instead of N-1");
  b("below_threshold_value",
    &o->below_threshold_value,
    "value of cells below T");
  b("keep_similarity",
    &o->keep_similarity,
    "also keep the unthresholded matrix");
}

void Visit(Builder b, TemporalConsistencyOptions* o) {
  b("max_obs_step",
    &o->max_obs_step,
    "largest observation step inside a chain");
  b("min_ref_step",
    &o->min_ref_step,
    "smallest reference step (0 = the paper's literal rule)");
  b("max_ref_step", &o->max_ref_step, "largest reference step inside a chain");
  b("min_chain_length", &o->min_chain_length, "shorter chains are dropped");
  b("node_reward",
    &o->node_reward,
    "score of each chain node beyond its similarity");
  b("min_similarity",
    &o->min_similarity,
    "extra floor on the similarity of chain nodes");
  b("fill_gaps",
    &o->fill_gaps,
    "interpolate the reference frame over bridged gaps");
}

void Visit(Builder b, tracking::StepTrackerOptions* o) {
  Builder e = b.Child("emission");
  tracking::FrameEmissionOptions* eo = &o->emission;
  e("blocks",
    &eo->blocks,
    "sizes of concatenated descriptor blocks, L2-normalised each (empty: one)");
  e("centre", &eo->centre, "subtract the reference mean");
  e("obs_mean_frames",
    &eo->obs_mean_frames,
    "centre the observation on its own causal running mean (0 = off)");
  e("obs_mean_prior",
    &eo->obs_mean_prior,
    "running observation mean: the reference mean counts as this many frames");
  e("hub_k", &eo->hub_k, "CSLS hub removal: neighbours (0 = off)");
  e("hub_exclusion",
    &eo->hub_exclusion,
    "hub removal: reference frames |i - j| <= this are not neighbours");
  e("hub_weight", &eo->hub_weight, "hub removal weight");
  e.Enum("zscore",
         &eo->zscore,
         kZScore,
         "z-scoring: over the frame's column, per reference row, none");
  e("smooth_window",
    &eo->smooth_window,
    "causal mean of the z of the last frames (1 = off)");
  e("beta", &eo->beta, "log-likelihood = beta * z (inverse temperature)");
  e("none_z", &eo->none_z, "constant z of the none state (drop cost)");
  Builder t = b.Child("transition");
  tracking::TransitionParams* tp = &o->transition;
  t("stay", &tp->local[0], "weight of staying on the reference frame");
  t("advance1", &tp->local[1], "weight of advancing 1 reference frame");
  t("advance2", &tp->local[2], "weight of advancing 2 reference frames");
  t("advance3", &tp->local[3], "weight of advancing 3 reference frames");
  t("jump", &tp->jump, "probability per frame of a jump");
  t("none_enter", &tp->none_enter, "probability per frame of entering none");
  t("none_stay", &tp->none_stay, "probability per frame of staying in none");
  b("segment_pool_weight",
    &o->segment_pool_weight,
    "weight of the segment-pooled z added to each frame's (0 = off)");
  b("segment_pool_frame_weight",
    &o->segment_pool_frame_weight,
    "weight of the frame's own z beside the segment-pooled one");
  b("segment_pool_top",
    &o->segment_pool_top,
    "segment pooling: mean of this top fraction of the segment's z");
  b("jump_spread",
    &o->jump_spread,
    "jumps land on the first frames of a segment");
  b("jump_done_weight",
    &o->jump_done_weight,
    "weight of a done segment's start against 1 for a pending one");
  b("jump_uniform",
    &o->jump_uniform,
    "fraction of the jump mass spread over all reference frames");
  b("done_fraction",
    &o->done_fraction,
    "a segment is done once its summed posterior reaches this x its length");
  b("hysteresis", &o->hysteresis, "frames a new action must lead");
  b("hold_on_none", &o->hold_on_none, "keep the last action while none leads");
  b("tempo_rate", &o->tempo_rate, "running-mean rate of the tempo");
  b("min_tempo", &o->min_tempo, "tempo clamp (reference frames per frame)");
  b("max_tempo", &o->max_tempo, "tempo clamp (reference frames per frame)");
  b("fps", &o->fps, "observation frame rate for seconds");
  b.Enum("offline_path",
         &o->offline_path,
         kOfflinePath,
         "off-line path: Viterbi, smoothed posterior mode, or the filter");
}

std::map<std::string, Leaf> Leaves(MatcherOptions* o) {
  std::map<std::string, Leaf> leaves;
  Builder root(&leaves);
  root.Enum("method", &o->method, kMethod, "matcher");
  Builder f = root.Child("fhdof");
  Visit(f.Child("difference"), &o->fhdof.difference);
  Visit(f.Child("enhancement"), &o->fhdof.enhancement);
  Visit(f.Child("search"), &o->fhdof.search);
  Builder s = root.Child("seqslam");
  Visit(s.Child("difference"), &o->seqslam.difference);
  Visit(s.Child("enhancement"), &o->seqslam.enhancement);
  Visit(s.Child("search"), &o->seqslam.search);
  Builder t = root.Child("tpdf");
  Visit(t.Child("pooling"), &o->tpdf.pooling);
  Visit(t.Child("similarity"), &o->tpdf.similarity);
  Visit(t.Child("consistency"), &o->tpdf.consistency);
  t.Enum(
      "anchor", &o->tpdf.anchor, kAnchor, "frame a pooled window stands for");
  Visit(root.Child("track"), &o->track);
  return leaves;
}

void ApplyObject(const json& j,
                 const std::string& prefix,
                 std::map<std::string, Leaf>* leaves) {
  if (!j.is_object()) {
    throw std::invalid_argument("Matcher options" +
                                (prefix.empty() ? "" : " at " + prefix) +
                                " must be a JSON object, got " + j.dump());
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string path =
        prefix.empty() ? it.key() : prefix + "." + it.key();
    const auto leaf = leaves->find(path);
    if (leaf != leaves->end()) {
      leaf->second.set(*it, path);
      continue;
    }
    const bool is_group =
        leaves->lower_bound(path + ".") != leaves->end() &&
        leaves->lower_bound(path + ".")->first.rfind(path + ".", 0) == 0;
    if (is_group && it->is_object()) {
      ApplyObject(*it, path, leaves);
    } else {
      throw std::invalid_argument("Unknown matcher option '" + path + "'");
    }
  }
}

}  // namespace

std::string MatcherOptionsToJson(const MatcherOptions& options, int indent) {
  MatcherOptions copy = options;
  json j = json::object();
  for (const auto& [path, leaf] : Leaves(&copy)) {
    std::string pointer = "/" + path;
    for (char& c : pointer) c = c == '.' ? '/' : c;
    j[json::json_pointer(pointer)] = leaf.get();
  }
  return j.dump(indent);
}

void ApplyMatcherOptionsJson(const std::string& text, MatcherOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr,
                    "ApplyMatcherOptionsJson: options is null");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, out_of_range (406:
                                        // number overflow; found by fuzzing)
    throw std::invalid_argument(
        std::string("Matcher options are not valid JSON: ") + e.what());
  }
  MatcherOptions updated = *options;
  auto leaves = Leaves(&updated);
  ApplyObject(j, "", &leaves);
  *options = updated;
}

std::vector<OptionInfo> DescribeMatcherOptions(const MatcherOptions& options) {
  MatcherOptions copy = options;
  std::vector<OptionInfo> out;
  for (const auto& [path, leaf] : Leaves(&copy)) {
    const json v = leaf.get();
    out.push_back(
        {path, v.is_string() ? v.get<std::string>() : v.dump(), leaf.help});
  }
  return out;
}

void SetMatcherOption(const std::string& path,
                      const std::string& value,
                      MatcherOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr, "SetMatcherOption: options is null");
  MatcherOptions updated = *options;
  auto leaves = Leaves(&updated);
  const auto leaf = leaves.find(path);
  if (leaf == leaves.end()) {
    throw std::invalid_argument("Unknown matcher option '" + path + "'");
  }
  // Text from a flag: try JSON first (numbers, true/false), else a string.
  json v;
  try {
    v = json::parse(value);
    if (v.is_object() || v.is_array() || v.is_null()) v = json(value);
  } catch (const json::exception&) {  // incl. number overflow
    v = json(value);
  }
  leaf->second.set(v, path);
  *options = updated;
}

}  // namespace artis::matching
