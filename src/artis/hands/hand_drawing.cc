#include "artis/hands/hand_drawing.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "artis/util/check.h"

namespace artis::hands {

const std::vector<std::pair<int, int>>& HandConnections() {
  static const std::vector<std::pair<int, int>> kEdges = {
      {0, 1},   {1, 2},   {2, 3},   {3, 4},   {0, 5},   {5, 6},   {6, 7},
      {7, 8},   {5, 9},   {9, 10},  {10, 11}, {11, 12}, {9, 13},  {13, 14},
      {14, 15}, {15, 16}, {13, 17}, {0, 17},  {17, 18}, {18, 19}, {19, 20}};
  return kEdges;
}

void DrawHands(const std::vector<Hand>& hands, cv::Mat* image, double scale) {
  ARTIS_THROW_CHECK(image != nullptr && image->type() == CV_8UC3,
                    "DrawHands: image must be 8-bit BGR");
  const int thick = std::max(1, static_cast<int>(std::lround(scale)));
  for (const Hand& hand : hands) {
    const cv::Scalar colour =
        hand.right ? cv::Scalar(60, 220, 60) : cv::Scalar(40, 150, 255);
    cv::Point2f corners[4];
    hand.crop.points(corners);
    for (int i = 0; i < 4; ++i) {
      cv::line(*image,
               corners[i],
               corners[(i + 1) % 4],
               cv::Scalar(200, 200, 200),
               1,
               cv::LINE_AA);
    }
    for (const auto& [a, b] : HandConnections()) {
      cv::line(*image,
               cv::Point2f(hand.landmarks[a].x, hand.landmarks[a].y),
               cv::Point2f(hand.landmarks[b].x, hand.landmarks[b].y),
               colour,
               thick,
               cv::LINE_AA);
    }
    for (const auto& p : hand.landmarks) {
      cv::circle(*image,
                 cv::Point2f(p.x, p.y),
                 thick + 1,
                 cv::Scalar(0, 0, 255),
                 cv::FILLED,
                 cv::LINE_AA);
    }
    char label[32];
    std::snprintf(
        label, sizeof(label), "%s %.2f", hand.right ? "R" : "L", hand.presence);
    cv::putText(*image,
                label,
                cv::Point2f(hand.landmarks[0].x + 4, hand.landmarks[0].y + 4),
                cv::FONT_HERSHEY_SIMPLEX,
                0.4 * scale,
                colour,
                thick,
                cv::LINE_AA);
  }
}

}  // namespace artis::hands
