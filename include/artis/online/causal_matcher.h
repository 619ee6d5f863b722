#pragma once

// The per-frame matcher behind OnlineRecognizer: one class per OnlineMethod
// (online_recognizer.h's header comment describes each method's causal
// stages), behind one interface, so that OnlineRecognizer only times the
// frame, turns the match into actions (ActionTracker) and serialises the
// calls. CreateCausalMatcher() builds the method's matcher from a
// validated reference and options.
//
//   std::unique_ptr<CausalMatcher> m =
//       CreateCausalMatcher(reference, labels, actions, options);
//   for each frame:  CausalMatch r = m->Push(descriptor, &estimate);
//
// Not thread-safe (OnlineRecognizer holds a mutex around every call).

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/online/online_recognizer.h"
#include "artis/util/types.h"

namespace artis::online {

/// One frame's match.
struct CausalMatch {
  /// obs_frame = the frame's index since construction / Reset(); ref_frame
  /// = kNoMatch during warm-up or without a candidate.
  Match match;
  /// Confidence in [0, 1] (online_recognizer.h, "Confidence").
  float confidence = 0.0f;
  /// True when Push() filled the estimate's action fields itself (kTrack:
  /// the step tracker's own actions); false when the caller turns `match`
  /// into actions (ActionTracker).
  bool actions_estimated = false;
};

class CausalMatcher {
 public:
  virtual ~CausalMatcher() = default;

  /// Values per frame descriptor (the reference's width).
  virtual int dim() const = 0;
  /// The method's features of a camera frame (8-bit BGR or gray, not
  /// empty); the extractor is created on first use. Throws
  /// std::invalid_argument when the extractor's width differs from dim().
  virtual void Extract(const cv::Mat& frame,
                       Eigen::RowVectorXf* descriptor) = 0;
  /// Matches the next frame's descriptor (dim() finite values). Writes into
  /// `*e` only when the result's actions_estimated is true.
  virtual CausalMatch Push(const Eigen::Ref<const Eigen::RowVectorXf>& x,
                           Estimate* e) = 0;
  /// Starts a new observation run (keeps the reference).
  virtual void Reset() = 0;
  /// Adds this matcher's buffers to `*sizes` (columns and floats).
  virtual void AddBufferSizes(BufferSizes* sizes) const = 0;
};

/// The matcher of options.method. `reference` (m x d, not empty, finite):
/// the reference's frame descriptors; `labels`: its segments with action_id
/// indexing `actions` (ResolveReferenceActions). Throws
/// std::invalid_argument on invalid options or a reference too short for
/// the method.
std::unique_ptr<CausalMatcher> CreateCausalMatcher(
    const Descriptors& reference,
    const io::RunLabels& labels,
    const std::vector<std::string>& actions,
    const OnlineRecognizerOptions& options);

}  // namespace artis::online
