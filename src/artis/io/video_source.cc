#include "artis/io/video_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <utility>

#include "artis/util/check.h"

namespace artis::io {
namespace fs = std::filesystem;

bool VideoSourceOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(width, 0);
  ARTIS_CHECK_OPTION_GE(height, 0);
  ARTIS_CHECK_OPTION_GE(start_frame, 0);
  ARTIS_CHECK_OPTION(end_frame == -1 || end_frame > start_frame,
                     end_frame,
                     "must be -1 (to the end) or > start_frame = " +
                         std::to_string(start_frame));
  ARTIS_CHECK_OPTION_GE(stride, 1);
  return true;
}

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie])))
        ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je])))
        ++je;
      // Compare numerically without overflow: strip leading zeros, then by
      // length.
      size_t ia = i, jb = j;
      while (ia + 1 < ie && a[ia] == '0') ++ia;
      while (jb + 1 < je && b[jb] == '0') ++jb;
      const size_t la = ie - ia, lb = je - jb;
      if (la != lb) return la < lb;
      const int c = a.compare(ia, la, b, jb, lb);
      if (c != 0) return c < 0;
      if ((ie - i) != (je - j))
        return (ie - i) < (je - j);  // fewer leading zeros first
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return (a.size() - i) < (b.size() - j);
}

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
    return std::tolower(c);
  });
  return s;
}

bool IsImageExtension(const std::string& ext) {
  static const char* kExts[] = {".png",
                                ".jpg",
                                ".jpeg",
                                ".bmp",
                                ".tif",
                                ".tiff",
                                ".ppm",
                                ".pgm",
                                ".webp"};
  const std::string e = Lower(ext);
  return std::any_of(std::begin(kExts), std::end(kExts), [&](const char* x) {
    return e == x;
  });
}

bool IsCameraSpec(const std::string& spec, int* index) {
  std::string digits = spec;
  if (spec.rfind("cam:", 0) == 0) digits = spec.substr(4);
  if (digits.empty() || digits.size() > 3) return false;
  if (!std::all_of(digits.begin(), digits.end(), [](unsigned char c) {
        return std::isdigit(c);
      }))
    return false;
  // A bare number that names an existing file is a file.
  if (spec.rfind("cam:", 0) != 0 && fs::exists(spec)) return false;
  *index = std::stoi(digits);
  return true;
}

// ---- A single video file or camera through cv::VideoCapture -----------------
class CaptureSource : public VideoSource {
 public:
  CaptureSource(const std::string& spec,
                const VideoSourceOptions& options,
                int camera)
      : VideoSource(options), camera_(camera >= 0) {
    description_ = spec;
    if (camera_) {
      if (!cap_.open(camera, cv::CAP_ANY))
        throw IoError("Cannot open camera " + spec);
    } else {
      std::error_code ec;
      if (!fs::exists(spec, ec)) throw IoError("No such video file: " + spec);
      if (fs::is_regular_file(spec, ec) && fs::file_size(spec, ec) == 0) {
        throw IoError("Video file is empty: " + spec);
      }
      if (!cap_.open(spec, cv::CAP_FFMPEG)) {
        throw IoError("Cannot open video " + spec +
                      " (not a video FFmpeg can read)");
      }
    }
    fps_ = cap_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0 && fps_ < 1000)) fps_ = 0;
    const double count = cap_.get(cv::CAP_PROP_FRAME_COUNT);
    declared_count_ =
        camera_ || !(count > 0) ? -1 : static_cast<int>(count + 0.5);
    // Decode the first frame now: this reports undecodable files at open time
    // and gives the true frame size.
    if (!cap_.read(first_) || first_.empty()) {
      throw IoError(
          camera_
              ? "Camera " + spec + " gives no frames"
              : "Video " + spec +
                    " has no decodable frame (empty, truncated or corrupt)");
    }
    native_size_ = first_.size();
  }

 protected:
  bool ReadRaw(cv::Mat* frame) override {
    if (!first_.empty()) {
      *frame = first_;
      first_ = cv::Mat();
      ++decoded_;
      return true;
    }
    if (ended_) return false;
    if (!cap_.read(*frame) || frame->empty()) {
      ended_ = true;
      CheckComplete();
      return false;
    }
    if (frame->size() != native_size_) {
      throw IoError("Video " + description_ + ": frame " +
                    std::to_string(decoded_) + " has size " +
                    std::to_string(frame->cols) + "x" +
                    std::to_string(frame->rows) + ", the stream started at " +
                    std::to_string(native_size_.width) + "x" +
                    std::to_string(native_size_.height));
    }
    ++decoded_;
    return true;
  }

  bool SkipRaw() override {
    if (!first_.empty()) {
      first_ = cv::Mat();
      ++decoded_;
      return true;
    }
    if (ended_) return false;
    if (!cap_.grab()) {
      ended_ = true;
      CheckComplete();
      return false;
    }
    ++decoded_;
    return true;
  }

  int RawFrameCount() const override { return declared_count_; }

 private:
  void CheckComplete() const {
    // The container declares a frame count; a stream that ends well before it
    // is truncated or damaged. FFmpeg's count can be off by a frame or two for
    // some containers, so allow a small slack.
    if (camera_ || declared_count_ < 0 || options_.allow_truncated) return;
    const int slack = std::max(2, declared_count_ / 100);
    const int wanted_end = options_.end_frame >= 0
                               ? std::min(options_.end_frame, declared_count_)
                               : declared_count_;
    if (decoded_ + slack < wanted_end) {
      throw IoError("Video " + description_ + " ends after " +
                    std::to_string(decoded_) + " frames but declares " +
                    std::to_string(declared_count_) +
                    " (truncated or damaged stream; set allow_truncated to "
                    "read what is there)");
    }
  }

  cv::VideoCapture cap_;
  bool camera_ = false;
  bool ended_ = false;
  int declared_count_ = -1;
  int decoded_ = 0;
  cv::Mat first_;
};

// ---- A folder of images
// -------------------------------------------------------
class ImageFolderSource : public VideoSource {
 public:
  ImageFolderSource(const std::string& dir, const VideoSourceOptions& options)
      : VideoSource(options), files_(ListImages(dir)) {
    description_ = dir;
    if (files_.empty()) throw IoError("Folder has no images: " + dir);
    cv::Mat first = Load(0);
    native_size_ = first.size();
    first_ = first;
  }

 protected:
  bool ReadRaw(cv::Mat* frame) override {
    if (next_ >= files_.size()) return false;
    if (next_ == 0 && !first_.empty()) {
      *frame = first_;
      first_ = cv::Mat();
    } else {
      *frame = Load(next_);
    }
    if (frame->size() != native_size_) {
      throw IoError(
          "Image " + files_[next_] + " has size " +
          std::to_string(frame->cols) + "x" + std::to_string(frame->rows) +
          ", the folder's first image " + std::to_string(native_size_.width) +
          "x" + std::to_string(native_size_.height));
    }
    ++next_;
    return true;
  }

  bool SkipRaw() override {
    if (next_ >= files_.size()) return false;
    ++next_;
    return true;
  }

  int RawFrameCount() const override { return static_cast<int>(files_.size()); }

 private:
  cv::Mat Load(size_t i) const {
    cv::Mat img = cv::imread(files_[i], cv::IMREAD_COLOR);
    if (img.empty()) throw IoError("Cannot decode image " + files_[i]);
    return img;
  }

  std::vector<std::string> files_;
  size_t next_ = 0;
  cv::Mat first_;
};

// ---- Several sources back to back
// --------------------------------------------
class ConcatSource : public VideoSource {
 public:
  ConcatSource(std::vector<std::string> specs,
               const VideoSourceOptions& options)
      : VideoSource(options), specs_(std::move(specs)) {
    description_.clear();
    for (const auto& s : specs_)
      description_ += (description_.empty() ? "" : "+") + s;
    // Open every clip once to validate it and count frames; keep only the
    // current one open.
    VideoSourceOptions raw;  // native size, every frame, colour
    raw.allow_truncated = options.allow_truncated;
    total_ = 0;
    for (const auto& s : specs_) {
      auto src = VideoSource::Open(s, raw);
      if (fps_ == 0) fps_ = src->fps();
      if (native_size_.area() == 0) native_size_ = src->native_size();
      const int n = src->frame_count();
      total_ = (n < 0 || total_ < 0) ? -1 : total_ + n;
    }
    raw_ = raw;
  }

 protected:
  bool ReadRaw(cv::Mat* frame) override {
    while (current_ < specs_.size()) {
      if (!open_) open_ = VideoSource::Open(specs_[current_], raw_);
      if (open_->Read(frame)) {
        if (frame->size() != native_size_) {
          cv::resize(*frame, resized_, native_size_, 0, 0, cv::INTER_AREA);
          *frame = resized_;
        }
        return true;
      }
      open_.reset();
      ++current_;
    }
    return false;
  }

  int RawFrameCount() const override { return total_; }

 private:
  std::vector<std::string> specs_;
  VideoSourceOptions raw_;
  std::unique_ptr<VideoSource> open_;
  size_t current_ = 0;
  int total_ = -1;
  cv::Mat resized_;
};

}  // namespace

std::vector<std::string> ReadClipList(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw IoError("Clip list " + path + " is a directory");
  std::ifstream in(path);
  if (!in) throw IoError("Cannot read clip list " + path);
  std::vector<std::string> clips;
  std::string line;
  int lineno = 0;
  const fs::path base = fs::path(path).parent_path();
  while (std::getline(in, line)) {
    ++lineno;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
      line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    fs::path p(line);
    if (p.is_relative()) p = base / p;
    // The error_code form: a line too long for a path (ENAMETOOLONG) is a
    // bad line, not an escaping filesystem_error (found by fuzz_clip_list).
    if (!fs::exists(p, ec)) {
      throw IoError("Clip list " + path + " line " + std::to_string(lineno) +
                    ": no such file: " + p.string() +
                    (ec ? " (" + ec.message() + ")" : std::string()));
    }
    clips.push_back(p.string());
  }
  if (clips.empty()) throw IoError("Clip list " + path + " names no clips");
  return clips;
}

namespace {

// The clip lists being opened on this thread, outermost first: a list that
// names itself, directly or through other lists, would recurse until the
// stack overflows.
thread_local std::vector<std::string> t_open_lists;

class OpenListGuard {
 public:
  explicit OpenListGuard(const std::string& spec) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(spec, ec);
    const std::string key =
        ec ? fs::absolute(spec).string() : canonical.string();
    for (const auto& open : t_open_lists) {
      if (open == key) {
        std::string chain;
        bool in_cycle = false;
        for (const auto& o : t_open_lists) {
          in_cycle = in_cycle || o == key;
          if (in_cycle) chain += o + " -> ";
        }
        throw IoError("Clip list " + spec + " names itself (cycle: " + chain +
                      key + ")");
      }
    }
    if (static_cast<int>(t_open_lists.size()) >= kMaxClipListDepth) {
      throw IoError("Clip list " + spec + ": clip lists nested deeper than " +
                    std::to_string(kMaxClipListDepth) + " levels");
    }
    t_open_lists.push_back(key);
  }
  ~OpenListGuard() { t_open_lists.pop_back(); }
  OpenListGuard(const OpenListGuard&) = delete;
  OpenListGuard& operator=(const OpenListGuard&) = delete;
};

}  // namespace

std::vector<std::string> ListImages(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError("Not a folder: " + dir);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() &&
        IsImageExtension(entry.path().extension().string())) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end(), NaturalLess);
  for (auto& n : names) n = (fs::path(dir) / n).string();
  return names;
}

VideoSource::VideoSource(VideoSourceOptions options)
    : options_(std::move(options)) {}

bool VideoSource::SkipRaw() {
  cv::Mat tmp;
  return ReadRaw(&tmp);
}

void VideoSource::ComputeWorkingSize() {
  const int w = options_.width, h = options_.height;
  if (w > 0 && h > 0) {
    working_size_ = cv::Size(w, h);
  } else if (w > 0) {
    working_size_ = cv::Size(
        w,
        std::max(1,
                 static_cast<int>(
                     std::lround(static_cast<double>(native_size_.height) * w /
                                 native_size_.width))));
  } else if (h > 0) {
    working_size_ = cv::Size(
        std::max(1,
                 static_cast<int>(
                     std::lround(static_cast<double>(native_size_.width) * h /
                                 native_size_.height))),
        h);
  } else {
    working_size_ = native_size_;
  }
}

int VideoSource::frame_count() const {
  const int raw = RawFrameCount();
  if (raw < 0) return -1;
  const int end =
      options_.end_frame >= 0 ? std::min(options_.end_frame, raw) : raw;
  if (end <= options_.start_frame) return 0;
  return (end - options_.start_frame + options_.stride - 1) / options_.stride;
}

bool VideoSource::Read(cv::Mat* frame) {
  ARTIS_THROW_CHECK(frame != nullptr,
                    "VideoSource::Read: frame must not be null");
  // Advance to the next wanted raw index.
  const int wanted =
      index_ < 0 ? options_.start_frame : index_ + options_.stride;
  if (options_.end_frame >= 0 && wanted >= options_.end_frame) return false;
  while (raw_index_ + 1 < wanted) {
    if (!SkipRaw()) return false;
    ++raw_index_;
  }
  if (!ReadRaw(&raw_)) return false;
  ++raw_index_;
  index_ = raw_index_;
  ++frames_read_;

  cv::Mat src = raw_;
  if (options_.grayscale && src.channels() != 1) {
    cv::cvtColor(
        src,
        converted_,
        src.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    src = converted_;
  } else if (!options_.grayscale && src.channels() == 1) {
    cv::cvtColor(src, converted_, cv::COLOR_GRAY2BGR);
    src = converted_;
  }
  if (src.size() != working_size_) {
    const bool shrink = working_size_.area() < src.size().area();
    cv::resize(src,
               *frame,
               working_size_,
               0,
               0,
               shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  } else {
    // Hand out a frame the caller may keep: the raw buffer is reused.
    src.copyTo(*frame);
  }
  return true;
}

class VideoSourceFactory {
 public:
  static std::unique_ptr<VideoSource> Finish(std::unique_ptr<VideoSource> src) {
    src->ComputeWorkingSize();
    return src;
  }
};

std::unique_ptr<VideoSource> VideoSource::Open(
    const std::string& spec, const VideoSourceOptions& options) {
  ThrowIfInvalid(options, "VideoSourceOptions");
  ARTIS_THROW_CHECK(!spec.empty(), "VideoSource::Open: empty source path");
  int camera = -1;
  if (IsCameraSpec(spec, &camera)) {
    return VideoSourceFactory::Finish(
        std::make_unique<CaptureSource>(spec, options, camera));
  }
  std::error_code ec;
  if (!fs::exists(spec, ec))
    throw IoError("No such video, folder or clip list: " + spec);
  if (fs::is_directory(spec, ec)) {
    return VideoSourceFactory::Finish(
        std::make_unique<ImageFolderSource>(spec, options));
  }
  if (Lower(fs::path(spec).extension().string()) == ".txt") {
    OpenListGuard guard(spec);
    return VideoSourceFactory::Finish(
        std::make_unique<ConcatSource>(ReadClipList(spec), options));
  }
  return VideoSourceFactory::Finish(
      std::make_unique<CaptureSource>(spec, options, -1));
}

std::unique_ptr<VideoSource> VideoSource::Open(
    const std::vector<std::string>& specs, const VideoSourceOptions& options) {
  ThrowIfInvalid(options, "VideoSourceOptions");
  ARTIS_THROW_CHECK(!specs.empty(), "VideoSource::Open: no sources given");
  if (specs.size() == 1) return Open(specs[0], options);
  return VideoSourceFactory::Finish(
      std::make_unique<ConcatSource>(specs, options));
}

}  // namespace artis::io
