#pragma once

// Draws HandTracker results (hand_tracker.h) onto a frame: the rotated crop,
// MediaPipe's 21-landmark skeleton, and L/R with the presence score.

#include <opencv2/core.hpp>
#include <vector>

#include "artis/hands/hand_tracker.h"

namespace artis::hands {

/// The 21 landmarks' skeleton edges (MediaPipe's HAND_CONNECTIONS).
const std::vector<std::pair<int, int>>& HandConnections();

/// Draws `hands` onto the 8-bit BGR `image` (in place). Right hands green,
/// left hands orange; `scale` multiplies line widths and text size.
void DrawHands(const std::vector<Hand>& hands,
               cv::Mat* image,
               double scale = 1.0);

}  // namespace artis::hands
