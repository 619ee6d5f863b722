#pragma once

// Streaming per-frame feature extraction, the one entry point that apps, the
// Python module, evaluation and the on-line recognizer use:
//
//   auto extractor = FrameFeatureExtractor::Create(options);   // "fhdof", ...
//   extractor->Push(frame, row);   // one descriptor of extractor->dim() floats
//
// and for a whole video, ExtractFeatures(), which decodes on a second thread
// (bounded queue of a few frames, never the whole video) while the calling
// thread computes features.
//
// Methods are found in a registry of factories by name. Built in: "fhdof"
// (fhdof.h) and "seqslam" (the SeqSLAM baseline, seqslam_descriptor.h; its
// options as a flat JSON object in method_options_json: width, height,
// patch_size, gray_weights, resize, round_gray, round_output). Later modules
// ("tpdf" CNN frame features in deep, ...) register their factories with
// RegisterExtractor(), so that features never depends on them. Registration
// is an explicit call (e.g. from the deep module's initialisation function),
// not a static initialiser: static libraries drop unreferenced initialisers.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/features/fhdof.h"
#include "artis/features/seqslam_descriptor.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/util/types.h"

namespace artis::features {

struct ExtractorOptions {
  /// Registered method name: "fhdof" (built in), "seqslam", "tpdf", ...
  std::string method = "fhdof";
  /// Options of "fhdof".
  FhdofOptions fhdof;
  /// Options of any other method, as a flat JSON object (keys = option names);
  /// its factory parses them. "{}" = that method's defaults.
  std::string method_options_json = "{}";

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("method",
            &ExtractorOptions::method,
            "registered feature method (fhdof, seqslam, cnn, hofmbh, stack, "
            "hands, ...)");
    v.Nested("fhdof", &ExtractorOptions::fhdof);
    v.Field("method_options_json",
            &ExtractorOptions::method_options_json,
            "options of any other method as a flat JSON object ({} = its "
            "defaults)");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Overrides options of `options->method` from a flat JSON object, e.g.
/// {"grid_cols": 32, "flow": "dis", "detector": "fast"} for "fhdof" (keys as in
/// FrameFeatureExtractor::OptionsJson()). For other methods the keys are
/// merged into method_options_json. Throws std::invalid_argument on unknown
/// keys (listing the valid ones) and on wrongly typed values.
void ApplyOptionsJson(const std::string& json, ExtractorOptions* options);

/// The flat JSON object of all "fhdof" options (what ApplyOptionsJson reads).
std::string FhdofOptionsToJson(const FhdofOptions& options);
/// The flat JSON object of the "seqslam" descriptor options (the
/// method_options_json of ExtractorOptions for method "seqslam").
std::string SeqslamOptionsToJson(const SeqslamDescriptorOptions& options);

/// A decoded frame after the per-frame work of FrameFeatureExtractor::Prepare.
struct PreparedFrame {
  /// Method-specific images (FHDOF: detection gray, flow gray).
  std::vector<cv::Mat> images;
  /// Size of the decoded frame.
  cv::Size input_size;
};

/// Computes one descriptor per frame of a stream of frames.
class FrameFeatureExtractor {
 public:
  virtual ~FrameFeatureExtractor() = default;

  /// Creates the registered method `options.method`; throws
  /// std::invalid_argument for unknown methods (listing the registered ones)
  /// and bad options.
  static std::unique_ptr<FrameFeatureExtractor> Create(
      const ExtractorOptions& options);

  /// Descriptor length.
  virtual int dim() const = 0;
  /// Registered method name.
  virtual std::string method() const = 0;
  /// All options in effect, as a JSON object (stored in feature files).
  virtual std::string OptionsJson() const = 0;
  /// Grid of grid-shaped descriptors (FHDOF: grid_cols x grid_rows, as
  /// width x height); 0 x 0 when the descriptor is not a grid.
  virtual cv::Size grid() const { return {0, 0}; }
  /// Sizes of consecutive parts of the descriptor, summing to dim(), any of
  /// which can be missing as a whole in a frame (all its values zero: a hand
  /// slot with no hand); empty (the default) when no part can be missing.
  /// The layout the tracker's emission.impute_blocks takes (docs/HANDS.md).
  virtual std::vector<int> MissingBlocks() const { return {}; }

  /// Work that depends on one frame only (colour conversion, resizing), in a
  /// form PushPrepared() takes. Must be thread-safe: ExtractFeatures runs it on
  /// the decode thread. `prepared` is reused between frames. The default
  /// shares the frame's pixels (no copy), so the caller must leave the frame
  /// unchanged until PushPrepared() has returned (ExtractFeatures and Push()
  /// do).
  virtual void Prepare(const cv::Mat& frame, PreparedFrame* prepared) const;
  /// Feeds the next prepared frame; writes dim() floats to `out`.
  virtual void PushPrepared(const PreparedFrame& prepared, float* out) = 0;
  /// Prepare() + PushPrepared(): feeds the next frame (8-bit BGR or gray).
  void Push(const cv::Mat& frame, float* out);
  /// Same, returning the descriptor.
  Eigen::RowVectorXf Push(const cv::Mat& frame);
  /// Starts a new sequence (forgets the previous frame).
  virtual void Reset() = 0;
  /// Post-processing once a whole sequence is extracted (batch only), e.g.
  /// FHDOF's first-frame rule kCopySecond. Default: nothing.
  virtual void Finalize(Descriptors* /*descriptors*/) const {}
  /// How many leading rows Finalize() reads and changes: the streaming
  /// ExtractFeatures holds back only these (0 = Finalize does nothing; -1 =
  /// it needs the whole sequence, which streaming then holds in memory). An
  /// extractor that overrides Finalize() overrides this too.
  virtual int FinalizeRows() const { return 0; }

 private:
  PreparedFrame push_prepared_;
};

using ExtractorFactory = std::function<std::unique_ptr<FrameFeatureExtractor>(
    const ExtractorOptions& options)>;

/// Registers (or replaces) the factory of `method`. Thread-safe.
void RegisterExtractor(const std::string& method, ExtractorFactory factory);
/// Names of the registered methods, sorted.
std::vector<std::string> RegisteredExtractors();
/// Marks `method` as one whose extractor has MissingBlocks() (the hand
/// methods), so that MissingBlocksOf() creates an extractor only for such
/// methods. Thread-safe.
void RegisterMissingBlocks(const std::string& method);
/// MissingBlocks() of the extractor `options` describes. Creates it (models
/// load) only when the method, or a block of a "stack", was marked with
/// RegisterMissingBlocks(); {} for every other method.
std::vector<int> MissingBlocksOf(const ExtractorOptions& options);

/// Options of the streaming pipeline of ExtractFeatures.
struct PipelineOptions {
  /// Decode (and Prepare()) on a second thread; false = all on the caller.
  bool threaded = true;
  /// Frames decoded ahead of the feature computation (bounded queue).
  int queue_size = 3;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("threaded",
            &PipelineOptions::threaded,
            "decode (and prepare) frames on a second thread");
    v.Field("queue_size",
            &PipelineOptions::queue_size,
            "frames decoded ahead of the feature computation");
  }
};

/// Called after every frame with (frames done, frames expected or -1).
using ExtractProgress = std::function<void(int done, int total)>;

/// Per-stage times of one ExtractFeatures() call (wall clock, seconds).
struct ExtractTimings {
  int frames = 0;
  double total_s = 0.0;
  /// Time the decode thread spent in VideoSource::Read / Prepare().
  double decode_s = 0.0;
  double prepare_s = 0.0;
  /// Time the feature thread spent in PushPrepared() / waiting for frames.
  double features_s = 0.0;
  double wait_s = 0.0;
};

/// Reads every frame of `source` and stores one row per frame in `out`
/// (replaced; frames x dim). Resets the extractor first and calls its
/// Finalize() at the end. Frames are never held beyond the queue. Errors of
/// the source (IoError) propagate; the decode thread is always joined.
void ExtractFeatures(io::VideoSource* source,
                     FrameFeatureExtractor* extractor,
                     Descriptors* out,
                     const ExtractProgress& progress = {},
                     const PipelineOptions& pipeline = {},
                     ExtractTimings* timings = nullptr);

/// Receives one descriptor row (dim() values, valid during the call).
using RowSink = std::function<void(const float* row)>;

/// Streaming form: passes every row to `sink` in frame order as soon as it is
/// computed (after Finalize() for the extractor's FinalizeRows() leading
/// rows), so memory stays flat in the number of frames. Returns the number of
/// rows. Same errors and threading as above.
int ExtractFeatures(io::VideoSource* source,
                    FrameFeatureExtractor* extractor,
                    const RowSink& sink,
                    const ExtractProgress& progress = {},
                    const PipelineOptions& pipeline = {},
                    ExtractTimings* timings = nullptr);

/// The feature-file metadata of an extraction: method, options JSON, grid of
/// `extractor`; source spec, fps and frame size of `source`; `frames` rows.
io::FeatureFileMeta MakeFeatureFileMeta(const io::VideoSource& source,
                                        const FrameFeatureExtractor& extractor,
                                        int frames);

}  // namespace artis::features
