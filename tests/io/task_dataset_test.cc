#include "artis/io/task_dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "artis/util/check.h"
#include "test_util/test_util.h"

namespace artis::io {
namespace {
namespace fs = std::filesystem;

std::string MakeTask(const std::string& root, const std::string& name) {
  const std::string dir = root + "/" + name;
  fs::create_directories(dir);
  std::ofstream(dir + "/actions.txt") << "a\nb\n";
  for (const char* run : {"run10", "run2", "run1"}) {
    std::ofstream(dir + "/" + run + ".mp4")
        << "x";  // not decoded by LoadTaskDataset
    std::ofstream(dir + "/" + run + ".csv")
        << "action,start,end\na,0,4\nb,5,9\n";
  }
  std::ofstream(dir + "/run1.align.csv") << "frame,ref_frame\n";
  return dir;
}

TEST(TaskDataset, LoadsRunsInNaturalOrder) {
  const std::string root = test::TempDir();
  const std::string dir = MakeTask(root, "lack");
  const TaskDataset t = LoadTaskDataset(dir);
  EXPECT_EQ(t.name, "lack");
  EXPECT_EQ(t.actions, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(t.runs.size(), 3u);
  EXPECT_EQ(t.runs[0].name, "run1");
  EXPECT_EQ(t.runs[1].name, "run2");
  EXPECT_EQ(t.runs[2].name, "run10");
  EXPECT_EQ(t.LoadLabels(1, 10).segments.size(), 2u);
  EXPECT_THROW(t.LoadLabels(1, 9), IoError);  // segment past the last frame
}

TEST(TaskDataset, FindsAllTasksBelowARoot) {
  const std::string root = test::TempDir();
  MakeTask(root, "t2");
  MakeTask(root, "t10");
  const auto all = LoadDatasets(root);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].name, "t2");
  EXPECT_EQ(LoadDatasets(root + "/t10").size(), 1u);
}

TEST(TaskDataset, ReportsInconsistentFolders) {
  const std::string root = test::TempDir();
  const std::string dir = MakeTask(root, "t");
  std::ofstream(dir + "/orphan.csv") << "action,start,end\n";
  EXPECT_THROW(LoadTaskDataset(dir), IoError);
  fs::remove(dir + "/orphan.csv");
  std::ofstream(dir + "/nolabels.avi") << "x";
  try {
    LoadTaskDataset(dir);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("nolabels"), std::string::npos);
  }
  fs::remove(dir + "/nolabels.avi");
  fs::remove(dir + "/actions.txt");
  EXPECT_THROW(LoadTaskDataset(dir), IoError);
  EXPECT_THROW(LoadDatasets(root + "/none"), IoError);
}

}  // namespace
}  // namespace artis::io
