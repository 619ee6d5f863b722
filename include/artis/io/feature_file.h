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
// Strings are variable-length UTF-8 (h5py reads them as str). Files are
// written atomically (temporary file + rename): a failed write never leaves a
// partial file under the target name. Every failure, including a malformed
// file on reading, throws artis::IoError naming the file.

#include <cstdint>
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

/// Reads a feature file; `meta` may be null. Throws IoError naming `path` when
/// it is missing, not HDF5, truncated, or when the dataset "features" is
/// missing, not 2-D, not float32 or holds NaN/Inf, or an attribute is missing
/// or of the wrong type.
Descriptors ReadFeatureFile(const std::string& path,
                            FeatureFileMeta* meta = nullptr);

}  // namespace artis::io
