#include "artis/matching/seqslam_baseline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "test_util/test_util.h"

namespace artis::matching {
namespace {

// SeqSLAM descriptors of every `stride`-th image of `dir` in sorted name order.
Descriptors LoadDescriptors(const std::string& dir,
                            int stride,
                            const features::SeqslamDescriptorOptions& options) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".png") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  const int n = static_cast<int>((files.size() + stride - 1) / stride);
  Descriptors out(n, features::SeqslamDescriptorDimension(options));
  for (int i = 0; i < n; ++i) {
    const cv::Mat image =
        cv::imread(files[static_cast<size_t>(i) * stride], cv::IMREAD_COLOR);
    EXPECT_FALSE(image.empty()) << files[i * stride];
    features::ComputeSeqslamDescriptor(image, options, out.row(i).data());
  }
  return out;
}

struct Reference {
  std::vector<int> match;
  std::vector<double> ratio;
};

Reference ReadReference(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Reference ref;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    int q, m;
    std::string ratio;
    ss >> q >> m >> ratio;
    EXPECT_EQ(q, static_cast<int>(ref.match.size()));
    ref.match.push_back(m);
    ref.ratio.push_back(std::strtod(ratio.c_str(), nullptr));
  }
  return ref;
}

double ArgminAccuracy(const Matches& matches) {
  int correct = 0, total = 0;
  for (const Match& m : matches) {
    if (std::isnan(m.score)) continue;
    ++total;
    correct += m.ref_frame == m.obs_frame;
  }
  return total > 0 ? static_cast<double>(correct) / total : 0.0;
}

// Options reproducing the Python port behind the reference file: float gray,
// second-minimum exclusion window [m-5, m+5); raw argmins (no threshold).
SeqslamBaselineOptions PortOptions() {
  SeqslamBaselineOptions options;
  options.descriptor.round_gray = false;
  options.search.exclusion_end_inclusive = false;
  options.search.max_ratio = std::numeric_limits<double>::infinity();
  return options;
}

TEST(SeqslamBaseline, NordlandEvery12thFrameAgreesWithOpenSeqSlam) {
  ARTIS_REQUIRE_SHARED(summer, "data/nordland/summer");
  ARTIS_REQUIRE_SHARED(winter, "data/nordland/winter");
  ARTIS_REQUIRE_SHARED(ref_path,
                       "reference/seqslam/openseqslam_nordland_every12.txt");
  const Reference ref = ReadReference(ref_path);
  ASSERT_EQ(ref.match.size(), 298u);

  for (int variant = 0; variant < 2; ++variant) {
    SeqslamBaselineOptions options = PortOptions();
    if (variant == 1) {  // Matlab original: rounded gray, [m-5, m+5]
      options.descriptor.round_gray = true;
      options.search.exclusion_end_inclusive = true;
    }
    const Descriptors r = LoadDescriptors(summer, 12, options.descriptor);
    const Descriptors q = LoadDescriptors(winter, 12, options.descriptor);
    ASSERT_EQ(r.rows(), 298);
    ASSERT_EQ(q.rows(), 298);
    Matches matches;
    MatchSeqslamBaseline(r, q, options, &matches);
    ASSERT_EQ(matches.size(), 298u);
    // Frames with a constant 8x8 patch (dark frames) and the queries whose
    // trajectory or uniqueness window reaches one: that is where this
    // implementation and the port part ways (see the report below).
    std::vector<bool> near_dark(298, false);
    for (int i = 0; i < 298; ++i) {
      if ((r.row(i).array() == 0.0f).count() >= 64 ||
          (q.row(i).array() == 0.0f).count() >= 64) {
        for (int k = std::max(0, i - 6); k <= std::min(297, i + 6); ++k)
          near_dark[k] = true;
      }
    }
    int same = 0, compared = 0, far = 0, far_same = 0;
    double ratio_err = 0.0;
    for (int i = 0; i < 298; ++i) {
      if (ref.match[i] < 0) {
        EXPECT_EQ(matches[i].ref_frame, kNoMatch) << i;
        continue;
      }
      ++compared;
      const bool agree = matches[i].ref_frame == ref.match[i];
      same += agree;
      if (!near_dark[i]) {
        ++far;
        far_same += agree;
        if (agree)
          ratio_err =
              std::max(ratio_err, std::abs(matches[i].ratio - ref.ratio[i]));
      }
    }
    ASSERT_EQ(compared, 288);
    const double agreement = static_cast<double>(same) / compared;
    const double far_agreement = static_cast<double>(far_same) / far;
    std::printf(
        "[nordland every 12th, %s] same match as the OpenSeqSLAM port: %d / %d "
        "= %.1f %%; "
        "away from frames with constant patches %d / %d = %.1f %% (max |ratio "
        "diff| there "
        "%.2g); argmin accuracy %.1f %% (port: 53.5 %%)\n",
        variant == 0 ? "port options" : "Matlab defaults",
        same,
        compared,
        100.0 * agreement,
        far_same,
        far,
        100.0 * far_agreement,
        ratio_err,
        100.0 * ArgminAccuracy(matches));
    if (variant == 0) {
      EXPECT_GE(agreement, 0.95);  // the port, reproduced
    } else {
      // Rounded gray turns the port's non-integer constant patches back into
      // Matlab's NaN -> 0: the two differ near dark frames only.
      EXPECT_GE(far_agreement, 0.95);
      EXPECT_GE(agreement, 0.65);
    }
  }
}

TEST(SeqslamBaseline, NordlandFullSetArgminAccuracy) {
  ARTIS_REQUIRE_SHARED(summer, "data/nordland/summer");
  ARTIS_REQUIRE_SHARED(winter, "data/nordland/winter");
  for (int variant = 0; variant < 2; ++variant) {
    SeqslamBaselineOptions options = PortOptions();
    if (variant == 1) {  // Matlab original
      options.descriptor.round_gray = true;
      options.search.exclusion_end_inclusive = true;
    }
    const Descriptors r = LoadDescriptors(summer, 1, options.descriptor);
    const Descriptors q = LoadDescriptors(winter, 1, options.descriptor);
    ASSERT_EQ(r.rows(), 3576);
    Matches matches;
    MatchSeqslamBaseline(r, q, options, &matches);
    const double accuracy = ArgminAccuracy(matches);
    int accepted = 0, accepted_correct = 0;
    for (const Match& m : matches) {
      if (!std::isnan(m.ratio) && m.ratio <= 0.9) {
        ++accepted;
        accepted_correct += m.ref_frame == m.obs_frame;
      }
    }
    std::printf(
        "[nordland full, %s] argmin accuracy %.1f %% of 3566 queries "
        "(OpenSeqSLAM port: "
        "52.6 %%, TimQuelch CLAHE variant: 90.8 %%); demo.m threshold ratio <= "
        "0.9 keeps %d, "
        "%.1f %% correct\n",
        variant == 0 ? "port options" : "Matlab defaults",
        100.0 * accuracy,
        accepted,
        accepted > 0 ? 100.0 * accepted_correct / accepted : 0.0);
    if (variant == 0) {
      EXPECT_NEAR(accuracy, 0.526, 0.01);
    } else {
      EXPECT_GT(accuracy, 0.40);
      EXPECT_LT(accuracy, 0.60);
    }
  }
}

TEST(SeqslamBaseline, MismatchedDescriptorsAreRejected) {
  Matches matches;
  EXPECT_THROW(MatchSeqslamBaseline(Descriptors::Ones(30, 2048),
                                    Descriptors::Ones(30, 1024),
                                    SeqslamBaselineOptions{},
                                    &matches),
               std::invalid_argument);
  SeqslamBaselineOptions bad;
  bad.search.ds = 3;
  EXPECT_FALSE(bad.Check());
}

}  // namespace
}  // namespace artis::matching
