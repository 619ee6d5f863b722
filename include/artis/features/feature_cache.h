#pragma once

// Per-run features for the apps, evaluation and Python: read an HDF5 feature
// file as it is, or stream a video through a FrameFeatureExtractor; with a
// cache folder, extracted features are stored there once and reused.
//
// A cached file is named <stem>.<method>.<key>.h5, where <key> is a 64-bit
// FNV-1a hash (16 hex digits) of everything the features depend on: the
// method and its options JSON, the VideoSource options, the library version,
// and the source's absolute path(s), sizes and modification times (for a
// clip list: the list and every clip). Any change gives a new file; stale
// files are never read. Files are written atomically, so an interrupted run
// leaves no partial cache entry.

#include <string>

#include "artis/features/extractor.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/util/types.h"

namespace artis::features {

struct FeatureCacheOptions {
  /// Folder of cached feature files; empty = no cache (always extract).
  std::string cache_dir;
  /// How the video is read (range, stride, working size).
  io::VideoSourceOptions video;
  /// Decode thread and queue.
  PipelineOptions pipeline;
  /// Print progress (frames, fps, time left) to stderr while extracting.
  bool progress = true;

  bool Check(std::string* why = nullptr) const;
};

/// True for paths ending in .h5 or .hdf5 (HDF5 feature files).
bool IsFeatureFile(const std::string& path);

/// The cache file of `source` for `options` (whether or not it exists).
std::string FeatureCachePath(const std::string& source,
                             const ExtractorOptions& options,
                             const FeatureCacheOptions& cache);

/// Features of `source` (video file, image folder, clip list or HDF5 feature
/// file). A feature file is read directly; its method must be
/// `options.method` (else std::invalid_argument naming both). Otherwise the
/// cache is consulted, or the video streamed through the extractor and the
/// result cached. `meta` (may be null) receives the metadata; `from_cache`
/// (may be null) tells whether nothing was extracted.
Descriptors LoadOrExtractFeatures(const std::string& source,
                                  const ExtractorOptions& options,
                                  const FeatureCacheOptions& cache,
                                  io::FeatureFileMeta* meta = nullptr,
                                  bool* from_cache = nullptr);

}  // namespace artis::features
