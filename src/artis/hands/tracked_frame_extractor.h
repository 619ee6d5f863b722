#pragma once

// Internal: the skeleton shared by the frame-feature methods of the hands
// module that run the hand tracker on the decoded frame and describe it
// together with one small side image prepared on the decode thread
// ("hofmbh_hands": the flow's gray; "cnn_hands": the motion gray).
//
// Prepare() stores images[0] = the decoded frame, images[1] = PrepareSide()'s
// image; PushPrepared() checks the layout, tracks the hands on images[0] and
// hands both to PushTracked(); Reset() resets the tracker and then
// ResetSide().

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/hands/hand_tracker.h"
#include "artis/util/check.h"

namespace artis::hands::internal {

class TrackedFrameExtractor : public features::FrameFeatureExtractor {
 public:
  TrackedFrameExtractor(std::string method, const HandTrackerOptions& tracker)
      : method_(std::move(method)), tracker_(tracker) {}

  std::string method() const final { return method_; }

  void Prepare(const cv::Mat& frame,
               features::PreparedFrame* prepared) const final {
    prepared->images.resize(2);
    prepared->images[0] = frame;
    PrepareSide(frame, &prepared->images[1]);
    prepared->input_size = frame.size();
  }

  void PushPrepared(const features::PreparedFrame& prepared, float* out) final {
    ARTIS_THROW_CHECK(prepared.images.size() == 2,
                      method_ << ": prepared frame must hold 2 images, got "
                              << prepared.images.size());
    const cv::Mat& frame = prepared.images[0];
    PushTracked(frame, tracker_.Track(frame), prepared.images[1], out);
  }

  void Reset() final {
    tracker_.Reset();
    ResetSide();
  }

 protected:
  /// The side image of `frame` (decode thread; must not touch mutable
  /// state).
  virtual void PrepareSide(const cv::Mat& frame, cv::Mat* side) const = 0;
  /// Writes dim() floats for `frame` with its tracked `hands` and its
  /// PrepareSide() image.
  virtual void PushTracked(const cv::Mat& frame,
                           const std::vector<Hand>& hands,
                           const cv::Mat& side,
                           float* out) = 0;
  /// Forgets the method's own per-stream state (the tracker is reset
  /// already).
  virtual void ResetSide() = 0;

 private:
  std::string method_;
  HandTracker tracker_;
};

}  // namespace artis::hands::internal
