// artis_features SOURCE... --method fhdof|seqslam|cnn --out F.h5 [options]
//
// Streams a video (file, image folder, clip list, camera; several SOURCEs are
// played back to back) through a per-frame feature extractor and writes the
// descriptors to an HDF5 feature file (io/feature_file.h), atomically.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app_util.h"
#include "artis/deep/cnn_frame_features.h"
#include "artis/features/extractor.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/util/progress.h"
#include "commands.h"
#include "feature_flags.h"

namespace artis::apps {

int RunFeatures(int argc, char** argv) {
  return RunGuarded("artis_features", [&]() -> int {
    CLI::App app{
        "Extract per-frame features (FHDOF, SeqSLAM, CNN) into an HDF5 file",
        "artis_features"};
    std::vector<std::string> sources;
    std::string out;
    bool no_progress = false, quiet = false;
    FeatureFlags flags;
    app.add_option("SOURCE",
                   sources,
                   "Video file, image folder, clip list (.txt) or cam:N")
        ->required();
    app.add_option("--out,-o", out, "Output HDF5 feature file")->required();
    app.add_option("--method",
                   flags.options.method,
                   "Feature method (fhdof, seqslam, cnn, hands, hofmbh, "
                   "hofmbh_hands, stack)")
        ->capture_default_str();
    flags.Add(&app);
    app.add_flag("--no-progress", no_progress, "Do not print progress");
    app.add_flag(
        "-q,--quiet",
        quiet,
        "No progress and no informational lines (errors still go to stderr)");
    AddConfigFileOption(&app);
    AddVersionFlag(&app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return ParseErrorExit(app, e);
    }
    if (quiet) no_progress = true;
    flags.Apply();
    RefuseOutputsOverInputs({{"--out", out}}, sources);

    auto extractor = features::FrameFeatureExtractor::Create(flags.options);
    auto source = sources.size() == 1
                      ? io::VideoSource::Open(sources[0], flags.source)
                      : io::VideoSource::Open(sources, flags.source);
    if (source->frame_count() == 0) {
      const int all = (sources.size() == 1 ? io::VideoSource::Open(sources[0])
                                           : io::VideoSource::Open(sources))
                          ->frame_count();
      throw std::invalid_argument(
          "no frames to extract: --start-frame " +
          std::to_string(flags.source.start_frame) + " / --end-frame " +
          std::to_string(flags.source.end_frame) + " select none of the " +
          std::to_string(all) + " frames of " + source->description());
    }
    Progress progress("artis_features " + flags.options.method,
                      std::max(source->frame_count(), 0),
                      !no_progress);
    // Descriptors are streamed to the file one chunk at a time (memory flat
    // in the number of frames) and published atomically at the end.
    io::FeatureFileWriter writer(out, extractor->dim());
    features::ExtractTimings timings;
    features::ExtractFeatures(
        source.get(),
        extractor.get(),
        [&](const float* row) { writer.Append(row); },
        [&](int done, int) { progress.Update(done); },
        flags.pipeline,
        &timings);
    progress.Finish();
    if (writer.rows() == 0) {
      throw std::invalid_argument("no frames read from " +
                                  source->description() +
                                  " (nothing written to " + out + ")");
    }
    writer.Commit(features::MakeFeatureFileMeta(
        *source, *extractor, static_cast<int>(writer.rows())));
    if (!no_progress) {
      std::fprintf(stderr,
                   "artis_features: %d frames x %d dims -> %s (%.1f fps; "
                   "decode %.1f ms, "
                   "prepare %.1f ms, features %.1f ms a frame)\n",
                   static_cast<int>(writer.rows()),
                   writer.dim(),
                   out.c_str(),
                   timings.frames / std::max(timings.total_s, 1e-9),
                   1e3 * timings.decode_s / std::max(timings.frames, 1),
                   1e3 * timings.prepare_s / std::max(timings.frames, 1),
                   1e3 * timings.features_s / std::max(timings.frames, 1));
    }
    return 0;
  });
}

}  // namespace artis::apps
