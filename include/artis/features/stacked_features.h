#pragma once

// The "stack" frame-feature method: several registered frame-feature methods
// run on the same frame, their descriptors concatenated as blocks, each block
// normalised so that none dominates by its dimension or scale.
//
// Block b of descriptor x_b (dim d_b) is stored as
//     y_b = sqrt(w_b / W) * x_b / |x_b|_2,     W = sum_b w_b,
// (a block with |x_b|_2 = 0, e.g. a flow feature's first frame, stays zero).
// So |y|_2 = 1 when no block is zero, and for two stacked vectors
//     y . y' = sum_b (w_b / W) cos(x_b, x'_b),
// i.e. their cosine is the weighted mean of the blocks' cosines (with
// W-normalised weights), and their squared Euclidean distance is
// 2 - 2 * that mean. Matchers that centre, z-score or use SAD see the same
// vectors; only the cosine is exactly the weighted mean.
//
// Options (flat JSON object, method_options_json):
//   "methods": ["cnn", "hofmbh"] or "cnn,hofmbh" -- the blocks, in order
//              (registered methods; no repeats; not "stack");
//   "weights": [1, 1] or "1,1" -- w_b, one per block (default: all 1);
//   "<method>": {...} -- that block's options (for "fhdof" applied over the
//              outer ExtractorOptions::fhdof, for others as its JSON);
//   "blocks": ignored on input; OptionsJson() writes the layout there:
//              [{"method", "offset", "dim", "weight"}, ...], so a feature
//              file's "options" attribute records which columns are which.

#include <memory>
#include <string>
#include <vector>

#include "artis/features/extractor.h"

namespace artis::features {

struct StackOptions {
  /// The blocks' methods, in order.
  std::vector<std::string> methods = {"cnn", "hofmbh"};
  /// w_b per block (empty = all 1); normalised to sum 1 when applied.
  std::vector<double> weights;
  /// Per-block ExtractorOptions (method = methods[b]); filled by
  /// StackOptionsFromJson.
  std::vector<ExtractorOptions> blocks;

  bool Check(std::string* why = nullptr) const;

  /// The description of the stack's own fields (util/options_visit.h); the
  /// blocks' options are keyed by method name and described by their own
  /// methods.
  template <class V>
  static void Visit(V& v) {
    v.Field(
        "methods",
        &StackOptions::methods,
        "the blocks' methods, in order (registered, no repeats, not stack)");
    v.Field("weights",
            &StackOptions::weights,
            "block weights, one per method (empty = all 1)");
  }
};

/// Parses the "stack" options; `outer` gives the FHDOF options a "fhdof"
/// block starts from.
StackOptions StackOptionsFromJson(const std::string& json,
                                  const ExtractorOptions& outer);

/// Sets the keys of the JSON object `given` (e.g. {"methods": "cnn,hofmbh,
/// hands", "weights": [1, 1, 0.5]}: artis_match's --features.stack.*) in the
/// "stack" method's options JSON of `options`, over what it holds; the
/// other keys stay. For the front ends whose stack is an ExtractorOptions
/// (artis_online's track features, the ROS node). Throws
/// std::invalid_argument naming `what` when `options` is not "stack" or the
/// result is not valid stack options.
void MergeStackOptionsJson(const std::string& given,
                           ExtractorOptions* options,
                           const std::string& what);

/// Scales `x` (dim floats) to sqrt(weight) * x / |x|_2 in place (`weight`
/// already normalised); a zero vector stays zero.
void NormalizeBlock(double weight, int dim, float* x);

/// Factory of the registered "stack" method.
std::unique_ptr<FrameFeatureExtractor> CreateStackFrameExtractor(
    const ExtractorOptions& options);

}  // namespace artis::features
