// Fuzz target: the clip-list reader (a `.txt` file naming one clip a line,
// relative to the list) through io::VideoSource::Open. The input is the list
// `list.txt` in a scratch folder that also holds two image folders (`img`,
// 2 frames of 8x6; `big`, 1 frame of 16x12) and a second list `other.txt`
// naming `img`, so that lines can name real clips, lists and the list
// itself. Lines that leave the scratch folder (absolute paths, "..") are not
// tried: they would open arbitrary files of the machine (devices included).
// Bad lists must throw IoError or std::invalid_argument; a returned source
// must deliver frames of its frame_size(), no more than frame_count().
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "artis/io/video_source.h"
#include "artis/util/check.h"
#include "fuzz_util.h"

namespace {
namespace fs = std::filesystem;

void Require(bool ok) {
  if (!ok) std::abort();
}

void MakeClips() {
  const std::string dir = artis::fuzz::ScratchDir();
  fs::create_directories(dir + "/img");
  fs::create_directories(dir + "/big");
  cv::imwrite(dir + "/img/000.png",
              cv::Mat(6, 8, CV_8UC3, cv::Scalar(10, 20, 30)));
  cv::imwrite(dir + "/img/001.png",
              cv::Mat(6, 8, CV_8UC3, cv::Scalar(40, 50, 60)));
  cv::imwrite(dir + "/big/000.png",
              cv::Mat(12, 16, CV_8UC3, cv::Scalar(1, 2, 3)));
  const uint8_t other[] = "img\n";
  artis::fuzz::WriteInput("other.txt", other, sizeof(other) - 1);
}

bool StaysInside(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos &&
        (line[first] == '/' || line[first] == '~'))
      return false;
    if (line.find("..") != std::string::npos) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool ready = (MakeClips(), true);
  (void)ready;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!StaysInside(text)) return 0;
  const std::string path = artis::fuzz::WriteInput("list.txt", data, size);
  try {
    auto source = artis::io::VideoSource::Open(path);
    const int count = source->frame_count();
    cv::Mat frame;
    int n = 0;
    while (n < 8 && source->Read(&frame)) {
      Require(frame.size() == source->frame_size());
      ++n;
    }
    Require(count < 0 || n <= count);
  } catch (const artis::IoError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
