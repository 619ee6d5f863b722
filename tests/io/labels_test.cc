#include "artis/io/labels.h"

#include <gtest/gtest.h>

#include <fstream>

#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::io {
namespace {

const std::vector<std::string> kActions = {
    "attach legs", "spin legs", "rotate table", "put down"};

std::string Write(const std::string& content) {
  static int n = 0;
  const std::string path =
      test::TempDir() + "/run" + std::to_string(n++) + ".csv";
  std::ofstream(path) << content;
  return path;
}

// Expects an IoError whose message contains every fragment.
void ExpectError(const std::string& content,
                 const std::vector<std::string>& fragments,
                 int num_frames = -1) {
  const std::string path = Write(content);
  try {
    ReadRunLabels(path, kActions, num_frames);
    FAIL() << "no error for:\n" << content;
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << msg;
  }
}

TEST(RunLabels, ReadsSortsAndMapsActions) {
  const std::string path = Write(
      "action,start,end\n"
      "spin legs,40,59\n"
      "attach legs,0,29\n"
      "\n"
      "spin legs,80,89\n"
      "\"put down\",90,99\n");
  const RunLabels l = ReadRunLabels(path, kActions, 100);
  ASSERT_EQ(l.segments.size(), 4u);
  EXPECT_EQ(l.segments[0].action, "attach legs");
  EXPECT_EQ(l.segments[0].action_id, 0);
  EXPECT_EQ(l.segments[1].start, 40);
  EXPECT_EQ(l.segments[1].action_id, 1);
  EXPECT_EQ(l.segments[2].action_id,
            1);  // repeated action (another macro order)
  EXPECT_EQ(l.segments[3].action_id, 3);
  EXPECT_EQ(l.segments[0].length(), 30);
  EXPECT_EQ(l.EndFrame(), 100);
  const auto fa = l.FrameActions(100);
  EXPECT_EQ(fa[0], 0);
  EXPECT_EQ(fa[29], 0);
  EXPECT_EQ(fa[30], -1);  // unlabelled gap
  EXPECT_EQ(fa[59], 1);
  EXPECT_EQ(fa[60], -1);
  EXPECT_EQ(fa[99], 3);
}

TEST(RunLabels, ErrorsNameFileLineAndField) {
  ExpectError("action,start,end\nfly away,0,3\n",
              {":2:", "unknown action 'fly away'"});
  ExpectError("action,start,end\nspin legs,9,3\n",
              {":2:", "end = 3 < start = 9"});
  ExpectError("action,start,end\nspin legs,0,10\nput down,10,12\n",
              {"overlap", "[0, 10]"});
  ExpectError("action,start,end\nspin legs,0,100\n",
              {":2:", "past the last frame 99"},
              100);
  ExpectError("action,start,end\naction,start,end\n",
              {":2:", "duplicate header"});
  ExpectError("action,start,end\nspin legs,zero,3\n",
              {":2:", "'start'", "not an integer"});
  ExpectError("action,start,end\nspin legs,1.5,3\n", {"'start'", "'1.5'"});
  ExpectError("action,start,end\nspin legs,1,-3\n", {"'end'", "negative"});
  ExpectError("action,start,end\nspin legs,1\n", {":2:", "expected 3 fields"});
  ExpectError("start,end,action\n", {":1:", "header"});
  ExpectError("", {"empty label file"});
  try {
    ReadRunLabels("/no/such/labels.csv");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/labels.csv"),
              std::string::npos);
  }
}

// Found by fuzz_labels (tests/fuzz/corpus/labels/int_max.csv): a frame
// index of INT_MAX made EndFrame() (end + 1) overflow.
TEST(RunLabels, FrameIndexWhoseSuccessorOverflowsIsRejected) {
  ExpectError("action,start,end\nspin legs,2147483646,2147483647\n",
              {":2:", "'end'", "too large"});
  ExpectError("action,start,end\nspin legs,2147483647,2147483647\n",
              {":2:", "'start'", "too large"});
  const auto ok = ReadRunLabels(
      Write("action,start,end\nspin legs,2147483645,2147483646\n"));
  EXPECT_EQ(ok.EndFrame(), 2147483647);
}

TEST(RunLabels, WithoutActionListIdsFollowFirstAppearance) {
  const RunLabels l =
      ReadRunLabels(Write("action,start,end\nb,0,1\na,2,3\nb,4,5\n"));
  ASSERT_EQ(l.segments.size(), 3u);
  EXPECT_EQ(l.segments[0].action_id, 0);
  EXPECT_EQ(l.segments[1].action_id, 1);
  EXPECT_EQ(l.segments[2].action_id, 0);
}

TEST(RunLabels, WriteReadRoundTripAndFrameActionConversion) {
  std::vector<int> fa = {-1, 0, 0, 0, -1, 2, 2, 1, 1, 1, 2};
  const RunLabels l = SegmentsFromFrameActions(fa, {"a, with comma", "b", "c"});
  ASSERT_EQ(l.segments.size(), 4u);
  const std::string path = test::TempDir() + "/rt.csv";
  WriteRunLabels(path, l);
  const RunLabels back = ReadRunLabels(path, {"a, with comma", "b", "c"}, 11);
  EXPECT_EQ(back.FrameActions(11), fa);
  EXPECT_EQ(back.segments[0].action, "a, with comma");
}

TEST(ActionList, ReadsAndValidates) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/actions.txt")
      << "# KALLAX\nattach side panels\n\nuse hammer\n";
  EXPECT_EQ(ReadActionList(dir + "/actions.txt"),
            (std::vector<std::string>{"attach side panels", "use hammer"}));
  std::ofstream(dir + "/dup.txt") << "a\nb\na\n";
  EXPECT_THROW(ReadActionList(dir + "/dup.txt"), IoError);
  std::ofstream(dir + "/empty.txt") << "\n# nothing\n";
  EXPECT_THROW(ReadActionList(dir + "/empty.txt"), IoError);
  EXPECT_THROW(ReadActionList(dir + "/missing.txt"), IoError);
}

}  // namespace
}  // namespace artis::io
