#include "artis/features/feature_cache.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "artis/util/check.h"
#include "artis/util/progress.h"
#include "artis/util/version.h"

namespace artis::features {
namespace fs = std::filesystem;

namespace {

class Fnv1a {
 public:
  void Add(const std::string& s) {
    for (unsigned char c : s) {
      hash_ ^= c;
      hash_ *= 0x100000001b3ULL;
    }
    hash_ ^= 0xff;  // field separator
    hash_ *= 0x100000001b3ULL;
  }
  std::string Hex() const {
    char buf[17];
    std::snprintf(
        buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(hash_));
    return buf;
  }

 private:
  uint64_t hash_ = 0xcbf29ce484222325ULL;
};

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return s;
}

// Normalised absolute path (symlinks and ".." resolved, so that one file seen
// through two paths, e.g. from two checkouts beside ../shared, has one key),
// size and modification time of a file or of every image of a folder (or
// every clip of a list).
// `lists` holds the clip lists being hashed (a list naming itself is an
// error, not an endless recursion).
void AddFileIdentity(const fs::path& p,
                     Fnv1a* h,
                     std::vector<std::string>* lists) {
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(p, ec);
  if (ec) abs = fs::absolute(p, ec).lexically_normal();
  h->Add(abs.string());
  if (fs::is_directory(p, ec)) {
    for (const auto& img : io::ListImages(p.string()))
      AddFileIdentity(img, h, lists);
    return;
  }
  h->Add(std::to_string(fs::file_size(p, ec)));
  h->Add(std::to_string(fs::last_write_time(p, ec).time_since_epoch().count()));
  if (Lower(p.extension().string()) == ".txt") {
    const std::string key = fs::weakly_canonical(p, ec).string();
    if (std::find(lists->begin(), lists->end(), key) != lists->end()) {
      throw IoError("Clip list " + p.string() + " names itself (cycle via " +
                    lists->front() + ")");
    }
    if (static_cast<int>(lists->size()) >= io::kMaxClipListDepth) {
      throw IoError("Clip list " + p.string() +
                    ": clip lists nested deeper than " +
                    std::to_string(io::kMaxClipListDepth) + " levels");
    }
    lists->push_back(key);
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
      while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
        line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      fs::path clip(line);
      if (clip.is_relative()) clip = p.parent_path() / clip;
      AddFileIdentity(clip, h, lists);
    }
    lists->pop_back();
  }
}

}  // namespace

bool FeatureCacheOptions::Check(std::string* why) const {
  return video.Check(why) && pipeline.Check(why);
}

bool IsFeatureFile(const std::string& path) {
  const std::string ext = Lower(fs::path(path).extension().string());
  return ext == ".h5" || ext == ".hdf5";
}

std::string FeatureCachePath(const std::string& source,
                             const ExtractorOptions& options,
                             const FeatureCacheOptions& cache) {
  ARTIS_THROW_CHECK(!cache.cache_dir.empty(),
                    "FeatureCachePath: no cache folder");
  // Keyed on the requested options, not on a constructed extractor: creating
  // one can be expensive (the "cnn" method loads its network) and a cache hit
  // must not pay for it.
  Fnv1a h;
  h.Add(options.method);
  h.Add(options.method == "fhdof" ? FhdofOptionsToJson(options.fhdof)
                                  : options.method_options_json);
  const io::VideoSourceOptions& v = cache.video;
  h.Add(std::to_string(v.width) + "x" + std::to_string(v.height) + ":" +
        std::to_string(v.start_frame) + ":" + std::to_string(v.end_frame) +
        ":" + std::to_string(v.stride) + ":" + std::to_string(v.grayscale) +
        ":" + std::to_string(v.allow_truncated));
  h.Add(Version());
  std::vector<std::string> lists;
  AddFileIdentity(source, &h, &lists);
  std::string stem = fs::path(source).stem().string();
  if (stem.empty()) stem = fs::path(source).parent_path().filename().string();
  if (stem.empty()) stem = "source";
  return (fs::path(cache.cache_dir) /
          (stem + "." + options.method + "." + h.Hex() + ".h5"))
      .string();
}

Descriptors LoadOrExtractFeatures(const std::string& source,
                                  const ExtractorOptions& options,
                                  const FeatureCacheOptions& cache,
                                  io::FeatureFileMeta* meta,
                                  bool* from_cache) {
  ThrowIfInvalid(options, "ExtractorOptions");
  ThrowIfInvalid(cache, "FeatureCacheOptions");
  io::FeatureFileMeta local_meta;
  io::FeatureFileMeta* m = meta != nullptr ? meta : &local_meta;
  if (from_cache != nullptr) *from_cache = true;

  if (IsFeatureFile(source)) {
    Descriptors d = io::ReadFeatureFile(source, m);
    ARTIS_THROW_CHECK(m->method == options.method,
                      "Feature file " << source << " holds '" << m->method
                                      << "' features, but method '"
                                      << options.method << "' was asked for");
    return d;
  }

  std::string cached;
  if (!cache.cache_dir.empty()) {
    std::error_code ec;
    fs::create_directories(cache.cache_dir, ec);
    if (ec)
      throw IoError("Cannot create cache folder " + cache.cache_dir + ": " +
                    ec.message());
    cached = FeatureCachePath(source, options, cache);
    if (fs::exists(cached, ec)) return io::ReadFeatureFile(cached, m);
  }

  if (from_cache != nullptr) *from_cache = false;
  auto extractor = FrameFeatureExtractor::Create(options);
  auto video = io::VideoSource::Open(source, cache.video);
  Progress progress(
      fs::path(source).filename().string() + " [" + options.method + "]",
      std::max(0, video->frame_count()),
      cache.progress);
  Descriptors d;
  ExtractFeatures(
      video.get(),
      extractor.get(),
      &d,
      [&](int done, int) { progress.Update(done); },
      cache.pipeline);
  progress.Finish();
  *m = MakeFeatureFileMeta(*video, *extractor, static_cast<int>(d.rows()));
  if (!cached.empty()) io::WriteFeatureFile(cached, d, *m);
  return d;
}

}  // namespace artis::features
