#include "artis/vis/plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::vis {
namespace {

namespace fs = std::filesystem;

io::RunLabels Labels(const std::vector<std::tuple<int, int, int>>& segments) {
  io::RunLabels labels;
  for (const auto& [id, start, end] : segments) {
    labels.segments.push_back(
        {std::string(1, static_cast<char>('A' + id)), start, end, id});
  }
  return labels;
}

// Expected colour of white blended with `color` at `alpha` (BGR).
cv::Vec3b Blend(const cv::Vec3b& under, const cv::Scalar& color, double alpha) {
  cv::Vec3b out;
  for (int k = 0; k < 3; ++k) {
    out[k] =
        cv::saturate_cast<uint8_t>((1.0 - alpha) * under[k] + alpha * color[k]);
  }
  return out;
}

void ExpectNear(const cv::Vec3b& got,
                const cv::Vec3b& want,
                int tol,
                const char* what) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got[k], want[k], tol)
        << what << " channel " << k << ": got " << got << " want " << want;
  }
}

cv::Vec3b ToVec(const cv::Scalar& s) {
  return {static_cast<uint8_t>(s[0]),
          static_cast<uint8_t>(s[1]),
          static_cast<uint8_t>(s[2])};
}

// Reference A [0,49], B [50,99]; observation A [0,49], B [50,99], frames
// 100..119 unlabelled. Matches: diagonal over A only.
struct Fixture {
  io::RunLabels ref = Labels({{0, 0, 49}, {1, 50, 99}});
  io::RunLabels obs = Labels({{0, 0, 49}, {1, 50, 99}});
  Matches matches;
  Fixture() {
    for (int o = 0; o < 50; ++o) matches.push_back({o, o});
    matches.push_back({119, kNoMatch});  // extends nothing: kNoMatch
    matches.push_back({110, 10});        // obs frame 110 unlabelled
  }
};

TEST(Plots, MatchPlotColoursWhereAreasAndMatchesAre) {
  const Fixture f;
  MatchPlotOptions options;
  options.panel_size = 240;
  MatchPlotLayout layout;
  const cv::Mat img =
      RenderMatchPlot(MatrixXf(), f.matches, f.ref, f.obs, options, &layout);
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(layout.panels.size(), 2u);
  EXPECT_EQ(layout.num_obs_frames, 111);  // labels end at 99, match at 110
  EXPECT_EQ(layout.num_ref_frames, 100);
  EXPECT_EQ(layout.panels[0].width, 240);
  EXPECT_EQ(img.cols, 2 * (layout.panels[0].x + 240 + 24));
  EXPECT_GT(img.rows, 240 + 80);

  const cv::Vec3b white(255, 255, 255);
  const cv::Vec3b within =
      Blend(white, options.within_color, options.area_alpha);
  const cv::Vec3b between =
      Blend(white, options.between_color, options.area_alpha);
  // Left panel: B x B (no matches) is shaded within-class; A x B is not.
  ExpectNear(
      img.at<cv::Vec3b>(layout.PixelOf(0, 75, 75)), within, 1, "within B x B");
  ExpectNear(
      img.at<cv::Vec3b>(layout.PixelOf(0, 75, 25)), white, 0, "left A x B");
  // Right panel: ref A x obs B is shaded between-class; B x B is not.
  ExpectNear(img.at<cv::Vec3b>(layout.PixelOf(1, 75, 25)),
             between,
             1,
             "between A x B");
  ExpectNear(
      img.at<cv::Vec3b>(layout.PixelOf(1, 75, 75)), white, 0, "right B x B");
  // Unlabelled obs frames 100..110: white in both panels (away from the dot).
  ExpectNear(
      img.at<cv::Vec3b>(layout.PixelOf(0, 105, 75)), white, 0, "unlabelled");
  // Matches are dots in both panels: on the A diagonal, and at (110, 10).
  for (int p = 0; p < 2; ++p) {
    ExpectNear(img.at<cv::Vec3b>(layout.PixelOf(p, 20, 20)),
               ToVec(options.match_color),
               0,
               "match");
    ExpectNear(img.at<cv::Vec3b>(layout.PixelOf(p, 110, 10)),
               ToVec(options.match_color),
               0,
               "match on unlabelled");
  }
  // The class strips under the plot carry the class colours.
  const cv::Point under_a = layout.PixelOf(0, 25, 0) + cv::Point(0, 6);
  ExpectNear(img.at<cv::Vec3b>(under_a), ToVec(PaletteColor(0)), 0, "strip A");
  const cv::Point under_b = layout.PixelOf(0, 75, 0) + cv::Point(0, 6);
  ExpectNear(img.at<cv::Vec3b>(under_b), ToVec(PaletteColor(1)), 0, "strip B");
}

TEST(Plots, MatchPlotOverMatrixAndCombinedPanel) {
  const Fixture f;
  // 100 x 120 difference matrix: 0 on the diagonal, 1 elsewhere.
  MatrixXf d = MatrixXf::Ones(100, 120);
  for (int i = 0; i < 100; ++i) d(i, i) = 0.0f;
  MatchPlotOptions options;
  options.panels = MatchPlotPanels::kCombined;
  options.panel_size = 200;
  options.match_radius = 0;
  options.area_alpha = 0.0;  // show the heat map as is
  options.title = "test";
  MatchPlotLayout layout;
  const cv::Mat img = RenderMatchPlot(d, {}, f.ref, f.obs, options, &layout);
  ASSERT_EQ(layout.panels.size(), 1u);
  EXPECT_EQ(layout.num_obs_frames, 120);
  // Far from the diagonal: dissimilar -> light (250); unlabelled frames too.
  const cv::Vec3b light(250, 250, 250);
  ExpectNear(
      img.at<cv::Vec3b>(layout.PixelOf(0, 90, 10)), light, 0, "off-diagonal");
  // As similarities the same matrix inverts: 1 = alike -> dark (90).
  options.matrix_is_similarity = true;
  const cv::Mat sim = RenderMatchPlot(d, {}, f.ref, f.obs, options, &layout);
  ExpectNear(sim.at<cv::Vec3b>(layout.PixelOf(0, 90, 10)),
             cv::Vec3b(90, 90, 90),
             0,
             "inverted");
  // Matches outside the matrix are misuse.
  EXPECT_THROW(RenderMatchPlot(d, {{0, 100}}, f.ref, f.obs, options),
               std::invalid_argument);
}

TEST(Plots, PrCurveColours) {
  PrCurve a;
  a.name = "method a";
  a.recall = {1.0, 0.5, 0.0};
  a.precision = {0.5, 0.8, 0.0};
  a.marker_recall = 0.5;
  a.marker_precision = 0.8;
  PrCurve b;
  b.name = "method b";
  b.recall = {0.2};
  b.precision = {0.3};
  PrPlotOptions options;
  PrPlotLayout layout;
  const cv::Mat img = RenderPrCurves({a, b}, options, &layout);
  EXPECT_EQ(layout.plot.width, 480);
  EXPECT_EQ(img.cols, 70 + 480 + 24);
  // The marker centre of a and the single point of b carry their colours.
  ExpectNear(img.at<cv::Vec3b>(layout.PixelOf(0.5, 0.8)),
             ToVec(PaletteColor(0)),
             0,
             "marker a");
  ExpectNear(img.at<cv::Vec3b>(layout.PixelOf(0.2, 0.3)),
             ToVec(PaletteColor(1)),
             0,
             "point b");
  // Nothing is drawn at an empty spot of the plot (grid lines aside).
  ExpectNear(img.at<cv::Vec3b>(layout.PixelOf(0.95, 0.05) + cv::Point(0, 0)),
             cv::Vec3b(255, 255, 255),
             0,
             "empty");

  b.precision = {1.5};
  EXPECT_THROW(RenderPrCurves({b}), std::invalid_argument);
  b.precision = {0.1, 0.2};
  EXPECT_THROW(RenderPrCurves({b}), std::invalid_argument);
  eval::CoverageCounts fixed;
  fixed.recall = 0.25;
  fixed.precision = 0.75;
  fixed.tp = 1;
  eval::CoverageCounts none;  // TP = FP = 0: left out
  const PrCurve c = PrCurveFromSweep("c", {fixed, fixed, none}, fixed);
  EXPECT_EQ(c.recall.size(), 2u);
  EXPECT_DOUBLE_EQ(c.marker_precision, 0.75);
  EXPECT_TRUE(std::isnan(PrCurveFromSweep("d", {none}, none).marker_recall));
}

TEST(Plots, WritePngIsAtomicAndReadable) {
  const std::string dir = test::TempDir();
  const Fixture f;
  const cv::Mat img = RenderMatchPlot(MatrixXf(), f.matches, f.ref, f.obs);
  const std::string path = dir + "/matches.png";
  WritePng(path, img);
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
  // Only the final file is left (no temporary files).
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "matches.png");
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(WritePng(dir + "/missing/x.png", img), IoError);
  EXPECT_THROW(WritePng(path, cv::Mat()), std::invalid_argument);
  // A failed write leaves the earlier file intact.
  EXPECT_THROW(WritePng(path, cv::Mat(4, 4, CV_32FC2)), std::invalid_argument);
  EXPECT_FALSE(cv::imread(path).empty());

  // Figures for looking at (ARTIS_PLOT_DIR keeps them).
  if (const char* keep = std::getenv("ARTIS_PLOT_DIR")) {
    WritePng(std::string(keep) + "/match_plot.png", img);
    MatrixXf d(100, 120);
    for (int i = 0; i < 100; ++i)
      for (int j = 0; j < 120; ++j)
        d(i, j) = std::abs(i - j) / 50.0f + 0.2f * std::sin(i * j);
    MatchPlotOptions o;
    o.title = "over a difference matrix";
    WritePng(std::string(keep) + "/match_plot_matrix.png",
             RenderMatchPlot(d, f.matches, f.ref, f.obs, o));
    PrCurve a;
    a.name = "TPDF";
    a.recall = {1.0, 0.9, 0.7, 0.4, 0.0};
    a.precision = {0.4, 0.6, 0.8, 0.9, 0.0};
    a.marker_recall = 0.7;
    a.marker_precision = 0.8;
    WritePng(std::string(keep) + "/pr.png", RenderPrCurves({a}));
    // Six KALLAX-like actions over 1500 frames, the observation in another
    // order (1 4 2 3 ... as in the paper's Fig. 4).
    const std::vector<std::string> names = {"attach side panels",
                                            "attach bottom panel",
                                            "attach rear panel",
                                            "use screwdriver",
                                            "use hammer",
                                            "put down"};
    io::RunLabels ref6;
    io::RunLabels obs6;
    const int ref_order[] = {0, 1, 2, 3, 4, 5};
    const int obs_order[] = {0, 3, 1, 2, 3, 4, 5};
    for (int i = 0; i < 6; ++i) {
      ref6.segments.push_back(
          {names[ref_order[i]], i * 250, i * 250 + 239, ref_order[i]});
    }
    for (int i = 0; i < 7; ++i) {
      obs6.segments.push_back(
          {names[obs_order[i]], i * 200, i * 200 + 189, obs_order[i]});
    }
    Matches m6;
    for (int o = 0; o < 1400; o += 2) {
      const int seg = o / 200;
      const int cls = obs_order[seg];
      int ref = cls * 250 + (o % 200) * 240 / 200;
      if (o % 97 < 10) ref = (ref + 700) % 1500;  // some wrong matches
      m6.push_back({o, ref});
    }
    MatchPlotOptions o6;
    o6.title = "6 actions, observation in another order";
    WritePng(std::string(keep) + "/match_plot_6.png",
             RenderMatchPlot(MatrixXf(), m6, ref6, obs6, o6));
  }
}

TEST(Plots, OptionsCheck) {
  MatchPlotOptions o;
  EXPECT_TRUE(o.Check());
  o.area_alpha = 1.5;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("area_alpha = 1.5"), std::string::npos) << why;
  const Fixture f;
  EXPECT_THROW(RenderMatchPlot(MatrixXf(), f.matches, f.ref, f.obs, o),
               std::invalid_argument);
  PrPlotOptions p;
  p.plot_width = 10;
  EXPECT_FALSE(p.Check());
}

}  // namespace
}  // namespace artis::vis
