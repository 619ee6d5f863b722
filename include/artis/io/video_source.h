#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace artis::io {

/// Options of a VideoSource. Defaults read every frame at native size, in
/// colour.
struct VideoSourceOptions {
  /// Working width in pixels; 0 keeps the native width (or follows the
  /// aspect ratio when only `height` is set).
  int width = 0;
  /// Working height in pixels; 0 keeps the native height (or follows the
  /// aspect ratio when only `width` is set).
  int height = 0;
  /// First frame to return (index in the source's own numbering).
  int start_frame = 0;
  /// One past the last frame to return; -1 reads to the end.
  int end_frame = -1;
  /// Return every `stride`-th frame from `start_frame` on.
  int stride = 1;
  /// Convert frames to 8-bit single-channel gray (cvtColor BGR2GRAY).
  bool grayscale = false;
  /// When a video file ends before the frame count its container declares
  /// (truncated or damaged stream), throw IoError (false) or stop quietly
  /// (true).
  bool allow_truncated = false;

  bool Check(std::string* why = nullptr) const;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("width",
            &VideoSourceOptions::width,
            "working width in pixels (0 = native, or the aspect ratio)");
    v.Field("height",
            &VideoSourceOptions::height,
            "working height in pixels (0 = native, or the aspect ratio)");
    v.Field("start_frame",
            &VideoSourceOptions::start_frame,
            "first frame (the source's own numbering)");
    v.Field("end_frame",
            &VideoSourceOptions::end_frame,
            "one past the last frame; -1 = to the end");
    v.Field("stride",
            &VideoSourceOptions::stride,
            "use every stride-th frame from start_frame on");
    v.Field("grayscale",
            &VideoSourceOptions::grayscale,
            "convert frames to 8-bit gray");
    v.Field("allow_truncated",
            &VideoSourceOptions::allow_truncated,
            "read what a truncated video holds instead of failing");
  }
};

/// Streams frames one at a time from
///  * a video file (anything OpenCV's FFmpeg backend reads),
///  * a folder of images (natural sort order: img2 before img10),
///  * a list of clips played back to back (a "task" built from clips): several
///    paths, or a `.txt` file with one path per line (relative to the list),
///  * a camera: "cam:N" or a bare integer N.
/// Frames are never buffered beyond the one being returned.
///
/// Errors (missing path, empty or unreadable file, folder without images,
/// corrupt or truncated stream) throw artis::IoError naming the path; bad
/// options throw std::invalid_argument.
class VideoSource {
 public:
  virtual ~VideoSource() = default;

  /// Opens one source spec (file, folder, list file or camera).
  static std::unique_ptr<VideoSource> Open(
      const std::string& spec, const VideoSourceOptions& options = {});
  /// Opens several sources played back to back. Frame size of later clips is
  /// resized to the first clip's working size.
  static std::unique_ptr<VideoSource> Open(
      const std::vector<std::string>& specs,
      const VideoSourceOptions& options = {});

  /// Reads the next frame into `frame` (BGR 8-bit, or gray when requested, at
  /// the working size). Returns false at the end of the source.
  bool Read(cv::Mat* frame);

  /// Index (in the source's own numbering, before stride) of the frame last
  /// returned by Read(); -1 before the first.
  int index() const { return index_; }
  /// Number of frames returned so far.
  int frames_read() const { return frames_read_; }
  /// Frames per second as the container reports it (0 when unknown).
  double fps() const { return fps_; }
  /// Number of frames Read() will return, after range and stride; -1 if unknown
  /// (cameras).
  int frame_count() const;
  /// Size of the frames Read() returns.
  cv::Size frame_size() const { return working_size_; }
  /// Size of the frames as stored in the source.
  cv::Size native_size() const { return native_size_; }
  /// The spec the source was opened with.
  const std::string& description() const { return description_; }
  const VideoSourceOptions& options() const { return options_; }

 protected:
  explicit VideoSource(VideoSourceOptions options);
  /// Reads the next raw frame (native numbering). Returns false at the end.
  virtual bool ReadRaw(cv::Mat* frame) = 0;
  /// Skips the next raw frame without decoding it to BGR where possible.
  virtual bool SkipRaw();
  /// Number of raw frames in the source, -1 if unknown.
  virtual int RawFrameCount() const = 0;

  VideoSourceOptions options_;
  double fps_ = 0.0;
  cv::Size native_size_;
  cv::Size working_size_;
  std::string description_;

 private:
  void ComputeWorkingSize();
  friend class VideoSourceFactory;

  int raw_index_ = -1;
  int index_ = -1;
  int frames_read_ = 0;
  cv::Mat raw_;
  cv::Mat converted_;
};

/// Deepest nesting of clip lists (a list naming lists naming lists ...).
constexpr int kMaxClipListDepth = 16;

/// The clips a clip list (.txt) names, one per line, relative paths resolved
/// against the list's folder; blank lines and lines starting with '#' are
/// skipped. Throws IoError naming the list (and line) when it cannot be read,
/// is a directory, names a missing file or no clip. VideoSource::Open of a
/// list that names itself, directly or through other lists, or of lists
/// nested deeper than kMaxClipListDepth throws IoError naming the cycle.
std::vector<std::string> ReadClipList(const std::string& path);

/// Natural ("human") ordering of file names: digit runs compare as numbers.
bool NaturalLess(const std::string& a, const std::string& b);

/// The image files in `dir` in natural order (png, jpg, jpeg, bmp, tif, tiff,
/// ppm, pgm, webp). Throws IoError when `dir` is not a folder.
std::vector<std::string> ListImages(const std::string& dir);

}  // namespace artis::io
