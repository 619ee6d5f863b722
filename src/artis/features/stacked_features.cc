#include "artis/features/stacked_features.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "artis/util/check.h"
#include "artis/util/nearest.h"
#include "artis/util/options_json.h"

namespace artis::features {
namespace {

using Json = nlohmann::json;

class StackFrameExtractor : public FrameFeatureExtractor {
 public:
  explicit StackFrameExtractor(const StackOptions& options)
      : options_(options) {
    double total = 0.0;
    for (size_t b = 0; b < options_.methods.size(); ++b) {
      blocks_.push_back(FrameFeatureExtractor::Create(options_.blocks[b]));
      offsets_.push_back(dim_);
      dim_ += blocks_.back()->dim();
      const double w = options_.weights.empty() ? 1.0 : options_.weights[b];
      weights_.push_back(w);
      total += w;
    }
    for (double& w : weights_) w /= total;
  }

  int dim() const override { return dim_; }
  std::string method() const override { return "stack"; }
  // A block's own missing parts, or the whole block as one part; empty when
  // no block has any.
  std::vector<int> MissingBlocks() const override {
    std::vector<int> out;
    bool any = false;
    for (const auto& b : blocks_) {
      const std::vector<int> parts = b->MissingBlocks();
      any |= !parts.empty();
      if (parts.empty()) {
        out.push_back(b->dim());
      } else {
        out.insert(out.end(), parts.begin(), parts.end());
      }
    }
    return any ? out : std::vector<int>();
  }
  std::string OptionsJson() const override {
    Json j;
    j["methods"] = options_.methods;
    Json weights = Json::array();
    for (size_t b = 0; b < blocks_.size(); ++b)
      weights.push_back(options_.weights.empty() ? 1.0 : options_.weights[b]);
    j["weights"] = weights;
    Json layout = Json::array();
    for (size_t b = 0; b < blocks_.size(); ++b) {
      j[options_.methods[b]] = Json::parse(blocks_[b]->OptionsJson());
      layout.push_back({{"method", options_.methods[b]},
                        {"offset", offsets_[b]},
                        {"dim", blocks_[b]->dim()},
                        {"weight", weights_[b]}});
    }
    j["blocks"] = layout;
    return j.dump();
  }

  // Layout of the prepared frame: the blocks' images one after the other,
  // then a 1 x B CV_32SC1 matrix with each block's image count.
  void Prepare(const cv::Mat& frame, PreparedFrame* prepared) const override {
    const size_t nb = blocks_.size();
    std::vector<cv::Mat> all;
    cv::Mat counts(1, static_cast<int>(nb), CV_32SC1);
    PreparedFrame sub;
    size_t pos = 0;
    for (size_t b = 0; b < nb; ++b) {
      // Hand the block its previous buffers (no reallocation when sizes stay).
      const int prev = PreviousCount(*prepared, b);
      sub.images.clear();
      if (prev >= 0 &&
          pos + static_cast<size_t>(prev) <= prepared->images.size()) {
        sub.images.assign(
            prepared->images.begin() + static_cast<long>(pos),
            prepared->images.begin() + static_cast<long>(pos + prev));
        pos += static_cast<size_t>(prev);
      }
      blocks_[b]->Prepare(frame, &sub);
      counts.at<int>(0, static_cast<int>(b)) =
          static_cast<int>(sub.images.size());
      for (auto& m : sub.images) all.push_back(m);
    }
    all.push_back(counts);
    prepared->images.swap(all);
    prepared->input_size = frame.size();
  }

  void PushPrepared(const PreparedFrame& prepared, float* out) override {
    ARTIS_THROW_CHECK(!prepared.images.empty(), "stack: empty prepared frame");
    const cv::Mat& counts = prepared.images.back();
    ARTIS_THROW_CHECK(counts.type() == CV_32SC1 &&
                          counts.cols == static_cast<int>(blocks_.size()),
                      "stack: prepared frame lacks the block layout");
    size_t pos = 0;
    for (size_t b = 0; b < blocks_.size(); ++b) {
      const int n = counts.at<int>(0, static_cast<int>(b));
      sub_.images.assign(prepared.images.begin() + static_cast<long>(pos),
                         prepared.images.begin() + static_cast<long>(pos + n));
      sub_.input_size = prepared.input_size;
      pos += static_cast<size_t>(n);
      float* y = out + offsets_[b];
      blocks_[b]->PushPrepared(sub_, y);
      NormalizeBlock(weights_[b], blocks_[b]->dim(), y);
    }
  }

  void Reset() override {
    for (auto& b : blocks_) b->Reset();
  }

  void Finalize(Descriptors* d) const override {
    for (size_t b = 0; b < blocks_.size(); ++b) {
      const int dim = blocks_[b]->dim();
      Descriptors block = d->middleCols(offsets_[b], dim);
      blocks_[b]->Finalize(&block);
      for (Eigen::Index r = 0; r < block.rows(); ++r) {
        Eigen::RowVectorXf row = block.row(r);
        NormalizeBlock(weights_[b], dim, row.data());
        block.row(r) = row;
      }
      d->middleCols(offsets_[b], dim) = block;
    }
  }

 private:
  // Image count of block b in a previously prepared frame, -1 if unknown.
  int PreviousCount(const PreparedFrame& p, size_t b) const {
    if (p.images.empty()) return -1;
    const cv::Mat& c = p.images.back();
    if (c.type() != CV_32SC1 || c.cols != static_cast<int>(blocks_.size()))
      return -1;
    return c.at<int>(0, static_cast<int>(b));
  }

  StackOptions options_;
  std::vector<std::unique_ptr<FrameFeatureExtractor>> blocks_;
  std::vector<int> offsets_;
  std::vector<double> weights_;
  int dim_ = 0;
  PreparedFrame sub_;
};

}  // namespace

bool StackOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(!methods.empty(), methods.size(), "must name >= 1 method");
  std::set<std::string> seen;
  for (const auto& m : methods) {
    ARTIS_CHECK_OPTION(m != "stack", m, "a stack cannot hold a stack");
    ARTIS_CHECK_OPTION(seen.insert(m).second, m, "is listed twice");
  }
  ARTIS_CHECK_OPTION(weights.empty() || weights.size() == methods.size(),
                     weights.size(),
                     "must be empty or one weight per method");
  double total = 0.0;
  for (double weight : weights) {
    ARTIS_CHECK_OPTION(
        std::isfinite(weight) && weight >= 0.0, weight, "must be >= 0");
    total += weight;
  }
  ARTIS_CHECK_OPTION(
      weights.empty() || total > 0.0, total, "weights must not all be 0");
  // Empty blocks: not yet read (the apps' typed options, whose blocks take
  // their methods' options: pipeline/evaluate_options.h).
  ARTIS_CHECK_OPTION(blocks.empty() || blocks.size() == methods.size(),
                     blocks.size(),
                     "must be empty (not yet read) or hold one "
                     "ExtractorOptions per method");
  return true;
}

StackOptions StackOptionsFromJson(const std::string& text,
                                  const ExtractorOptions& outer) {
  Json j;
  try {
    j = Json::parse(text.empty() ? std::string("{}") : text);
  } catch (const Json::parse_error& e) {
    throw std::invalid_argument(
        std::string("stack options are not valid JSON: ") + e.what());
  }
  ARTIS_THROW_CHECK(j.is_object(),
                    "stack options must be a JSON object, got " << j.dump());
  // methods and weights by their description (lists, or comma-separated
  // text as a flag gives them).
  StackOptions o;
  Json own = Json::object();
  for (const char* key : {"methods", "weights"}) {
    if (!j.contains(key)) continue;
    const Json& v = j[key];
    own[key] = v.is_string()
                   ? util::OptionTextToJson(
                         util::FindOptionLeaf<StackOptions>(key)->kind,
                         v.get<std::string>())
                   : v;
  }
  util::ApplyOptionsJson(own, &o, "stack options");
  const std::set<std::string> listed(o.methods.begin(), o.methods.end());
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    if (k == "methods" || k == "weights" || k == "blocks") continue;
    if (listed.count(k) == 0) {
      std::vector<std::string> keys = {"methods", "weights", "blocks"};
      keys.insert(keys.end(), o.methods.begin(), o.methods.end());
      throw std::invalid_argument(
          "stack options: unknown key '" + k +
          "' (valid: methods, weights, blocks and a listed method's name)" +
          util::DidYouMean(k, keys));
    }
    ARTIS_THROW_CHECK(it.value().is_object(),
                      "stack option \"" << k << "\" must be a JSON object, got "
                                        << it.value().dump());
  }
  for (const auto& m : o.methods) {
    ExtractorOptions sub;
    sub.method = m;
    sub.fhdof = outer.fhdof;
    if (j.contains(m)) ApplyOptionsJson(j[m].dump(), &sub);
    o.blocks.push_back(sub);
  }
  ThrowIfInvalid(o, "StackOptions");
  return o;
}

void MergeStackOptionsJson(const std::string& given,
                           ExtractorOptions* options,
                           const std::string& what) {
  ARTIS_THROW_CHECK(
      options->method == "stack",
      what << ": the features are '" << options->method << "', not stack");
  Json g, j;
  try {
    g = Json::parse(given.empty() ? std::string("{}") : given);
    j = Json::parse(options->method_options_json.empty()
                        ? std::string("{}")
                        : options->method_options_json);
  } catch (const Json::parse_error& e) {
    throw std::invalid_argument(what + ": not valid JSON: " + e.what());
  }
  ARTIS_THROW_CHECK(
      g.is_object() && j.is_object(),
      what << ": stack options must be a JSON object, got " << g.dump());
  for (auto it = g.begin(); it != g.end(); ++it) j[it.key()] = it.value();
  StackOptionsFromJson(j.dump(), *options);  // throws naming the bad key
  options->method_options_json = j.dump();
}

void NormalizeBlock(double weight, int dim, float* x) {
  double ss = 0.0;
  for (int i = 0; i < dim; ++i) ss += static_cast<double>(x[i]) * x[i];
  if (ss <= 0.0) return;
  const float s = static_cast<float>(std::sqrt(weight / ss));
  for (int i = 0; i < dim; ++i) x[i] *= s;
}

std::unique_ptr<FrameFeatureExtractor> CreateStackFrameExtractor(
    const ExtractorOptions& options) {
  return std::make_unique<StackFrameExtractor>(
      StackOptionsFromJson(options.method_options_json, options));
}

}  // namespace artis::features
