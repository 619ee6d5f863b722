// Hand-worked cases of the apps-level helpers of artis_eval: pair modes and
// the true alignment of a pair composed from per-run alignments onto run 0.
#include "eval_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "artis/util/check.h"

namespace artis::apps {
namespace {

TEST(PairMode, Names) {
  EXPECT_EQ(PairModeFromString("all"), PairMode::kAll);
  EXPECT_EQ(PairModeFromString("first-as-reference"),
            PairMode::kFirstAsReference);
  EXPECT_EQ(PairModeToString(PairMode::kFirstAsReference),
            "first-as-reference");
  EXPECT_THROW(PairModeFromString("some"), std::invalid_argument);
}

TEST(ComposeAlignment, ObservationAgainstRunZero) {
  // ref = run 0 (no file: identity), obs frames map onto run 0.
  const std::vector<int> obs = {-1, 0, 1, 1, 3};
  EXPECT_EQ(ComposeAlignment({}, true, obs, false, 4, 5),
            (std::vector<int>{-1, 0, 1, 1, 3}));
  // Run 0 with a file of its own (identity with gaps) gives the same.
  EXPECT_EQ(ComposeAlignment({0, 1, -1, 3}, true, obs, false, 4, 5),
            (std::vector<int>{-1, 0, 1, 1, 3}));
}

TEST(ComposeAlignment, TwoNonReferenceRuns) {
  // Run-0 frame r is shown by ref frames {g : ref[g] == r}; the first wins.
  const std::vector<int> ref = {0, 0, 1, 2, 2, -1};
  const std::vector<int> obs = {2, 1, 0, -1, 3};
  // obs 0 -> run0 2 -> ref 3; obs 1 -> 1 -> ref 2; obs 2 -> 0 -> ref 0;
  // obs 3 undefined; obs 4 -> run0 3, which no ref frame shows.
  EXPECT_EQ(ComposeAlignment(ref, false, obs, false, 6, 5),
            (std::vector<int>{3, 2, 0, -1, -1}));
  // Reference against run 0 as observation: run-0 frame f -> first ref frame.
  EXPECT_EQ(ComposeAlignment(ref, false, {}, true, 6, 4),
            (std::vector<int>{0, 2, 3, -1}));
  // Frames past the end of an alignment are undefined.
  EXPECT_EQ(ComposeAlignment(ref, false, {1}, false, 6, 3),
            (std::vector<int>{2, -1, -1}));
}

TEST(ComposeAlignment, UnknownWithoutFiles) {
  EXPECT_TRUE(ComposeAlignment({}, false, {0, 1}, false, 2, 2).empty());
  EXPECT_TRUE(ComposeAlignment({0, 1}, false, {}, false, 2, 2).empty());
}

TEST(ReadAlignmentFile, ParsesAndRejects) {
  const auto dir =
      std::filesystem::temp_directory_path() / "artis_eval_runner_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "a.align.csv";
  std::ofstream(good) << "frame,ref_frame\n0,-1\n1,0\n3,2\n";
  EXPECT_EQ(ReadAlignmentFile(good.string()), (std::vector<int>{-1, 0, -1, 2}));
  const auto bad = dir / "b.align.csv";
  std::ofstream(bad) << "frame,ref_frame\n0;1\n";
  EXPECT_THROW(ReadAlignmentFile(bad.string()), IoError);
  EXPECT_THROW(ReadAlignmentFile((dir / "missing.csv").string()), IoError);
}

TEST(DatasetEvaluationOptions, Check) {
  DatasetEvaluationOptions o;
  o.dataset = "d";
  o.out_dir = "o";
  EXPECT_TRUE(o.Check());
  o.methods = {"fhdof", "sift"};
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("sift"), std::string::npos) << why;
  o.methods = {"fhdof", "fhdof"};
  EXPECT_FALSE(o.Check());
  o.methods = {"seqslam"};
  o.figures = -2;
  EXPECT_FALSE(o.Check());
}

}  // namespace
}  // namespace artis::apps
