// Hand-worked cases of the true alignment of a pair composed from per-run
// alignments onto run 0, and of the alignment file reader.
#include "artis/pipeline/alignment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::pipeline {
namespace {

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
  const std::filesystem::path dir = artis::test::TempDir();
  const auto good = dir / "a.align.csv";
  std::ofstream(good) << "frame,ref_frame\n0,-1\n1,0\n3,2\n";
  EXPECT_EQ(ReadAlignmentFile(good.string()), (std::vector<int>{-1, 0, -1, 2}));
  const auto bad = dir / "b.align.csv";
  std::ofstream(bad) << "frame,ref_frame\n0;1\n";
  EXPECT_THROW(ReadAlignmentFile(bad.string()), IoError);
  EXPECT_THROW(ReadAlignmentFile((dir / "missing.csv").string()), IoError);
}

}  // namespace
}  // namespace artis::pipeline
