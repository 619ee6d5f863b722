#pragma once

// HDF5 feature files: one per extracted video.
//
//   /features             dataset, n x d float32 (one descriptor per frame),
//                         chunked and deflate-compressed where HDF5 has zlib
//   /features attributes  (on the dataset; h5py: f["features"].attrs)
//     method         string   "fhdof", "seqslam", ...
//     options        string   JSON object of the extractor's options
//     source         string   the video source spec
//     frame_count    int64    frames extracted (= n)
//     fps            float64  source frame rate (0 = unknown)
//     frame_width    int64    decoded frame size
//     frame_height   int64
//     grid_cols      int64    descriptor grid (0 when not grid-shaped)
//     grid_rows      int64
//     artis_version  string   library version that wrote the file
//     extra          string   free-form JSON object
//
// /features is extendible along the frames (max shape (unlimited, d)) and
// chunked 256 frames x d, so that FeatureFileWriter can stream it: memory
// stays flat in the number of frames. Strings are variable-length UTF-8 (h5py
// reads them as str). Files are written atomically (temporary file + rename):
// a failed or interrupted write never leaves a partial file under the target
// name. Every failure, including a malformed
// file on reading, throws artis::IoError naming the file.

#include <cstdint>
#include <memory>
#include <string>

#include "artis/util/types.h"

namespace artis::io {

struct FeatureFileMeta {
  /// Feature method name.
  std::string method;
  /// JSON object of the extractor's options.
  std::string options_json = "{}";
  /// The video source spec the features were extracted from.
  std::string source;
  /// Number of frames (rows); WriteFeatureFile stores the descriptors' row
  /// count.
  int64_t frame_count = 0;
  /// Frame rate of the source (0 = unknown).
  double fps = 0.0;
  /// Decoded frame size.
  int64_t frame_width = 0;
  int64_t frame_height = 0;
  /// Descriptor grid (0 when the descriptor is not a grid).
  int64_t grid_cols = 0;
  int64_t grid_rows = 0;
  /// Library version that wrote the file; WriteFeatureFile sets
  /// artis::Version().
  std::string artis_version;
  /// Free-form JSON object.
  std::string extra_json = "{}";
};

/// Writes `features` (n x d, finite) and `meta` to `path` atomically. Throws
/// std::invalid_argument for NaN/Inf values or when options_json/extra_json are
/// not JSON objects, IoError (naming `path`) when writing fails.
void WriteFeatureFile(const std::string& path,
                      const Descriptors& features,
                      const FeatureFileMeta& meta);

/// Streams descriptors into a feature file: rows are buffered one chunk at a
/// time (256 frames by default) and appended to the extendible dataset of a
/// temporary file beside `path` (".NAME.tmp.PID.N", removed on SIGINT/SIGTERM
/// and by the destructor); Commit() writes the attributes and renames the
/// file onto `path`. Without Commit() (an exception, a stop) nothing appears
/// under `path`. Memory: one chunk, whatever the number of rows.
class FeatureFileWriter {
 public:
  /// Creates the temporary file. Throws IoError naming `path` when the folder
  /// is missing or the file cannot be created.
  FeatureFileWriter(const std::string& path, int dim, int chunk_rows = 256);
  ~FeatureFileWriter();
  FeatureFileWriter(const FeatureFileWriter&) = delete;
  FeatureFileWriter& operator=(const FeatureFileWriter&) = delete;

  /// Appends one row of dim() values. Throws std::invalid_argument naming the
  /// row and column of a NaN/Inf value, IoError when writing fails.
  void Append(const float* row);
  /// Replaces row `row` (< rows()), e.g. a first-frame rule applied at the
  /// end.
  void Rewrite(int64_t row, const float* values);
  /// Writes `meta` (frame_count = rows()) and publishes the file under
  /// `path`. Throws std::invalid_argument when options_json/extra_json are
  /// not JSON objects, IoError when writing or renaming fails.
  void Commit(const FeatureFileMeta& meta);

  int64_t rows() const;
  int dim() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a feature file; `meta` may be null. Throws IoError naming `path` when
/// it is missing, not HDF5, truncated, or when the dataset "features" is
/// missing, not 2-D, not float32 or holds NaN/Inf, is not (completely) stored
/// (more than 65536 of its chunks never written), or an attribute is missing
/// or of the wrong type. Chunked datasets are read 8192 chunks at a time.
Descriptors ReadFeatureFile(const std::string& path,
                            FeatureFileMeta* meta = nullptr);

}  // namespace artis::io
