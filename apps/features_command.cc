// artis_features SOURCE... --method fhdof|seqslam --out F.h5 [options]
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
#include "artis/features/extractor.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/util/progress.h"
#include "commands.h"

namespace artis::apps {

int RunFeatures(int argc, char** argv) {
  return RunGuarded("artis_features", [&]() -> int {
    CLI::App app{
        "Extract per-frame features (FHDOF, SeqSLAM, ...) into an HDF5 file",
        "artis_features"};
    std::vector<std::string> sources;
    std::string out;
    features::ExtractorOptions options;
    io::VideoSourceOptions source_options;
    features::PipelineOptions pipeline;
    std::string method_options = "{}";
    bool no_progress = false;

    app.add_option("SOURCE",
                   sources,
                   "Video file, image folder, clip list (.txt) or cam:N")
        ->required();
    app.add_option("--out,-o", out, "Output HDF5 feature file")->required();
    app.add_option(
           "--method", options.method, "Feature method (fhdof, seqslam, ...)")
        ->capture_default_str();
    app.add_option("--options",
                   method_options,
                   "Extra options as a flat JSON object (keys as in the file's "
                   "'options' "
                   "attribute); the only way to set options of methods other "
                   "than fhdof")
        ->capture_default_str();

    // Source.
    app.add_option("--start-frame", source_options.start_frame, "First frame")
        ->capture_default_str()
        ->group("Source");
    app.add_option("--end-frame",
                   source_options.end_frame,
                   "One past the last frame; -1 = end")
        ->capture_default_str()
        ->group("Source");
    app.add_option(
           "--stride", source_options.stride, "Use every stride-th frame")
        ->capture_default_str()
        ->group("Source");
    app.add_option("--allow-truncated",
                   source_options.allow_truncated,
                   "Read what a truncated video holds instead of failing")
        ->capture_default_str()
        ->group("Source");

    // FHDOF: detector and histogram.
    features::FhdofOptions& f = options.fhdof;
    std::string detector = features::DetectorTypeToString(f.detector.type);
    app.add_option(
           "--detector", detector, "surf, opencv-surf, fast, orb, agast, gftt")
        ->capture_default_str()
        ->group("FHDOF detector");
    app.add_option("--hessian-threshold",
                   f.detector.hessian_threshold,
                   "SURF Hessian threshold")
        ->capture_default_str()
        ->group("FHDOF detector");
    app.add_option("--n-octaves", f.detector.n_octaves, "SURF octaves")
        ->capture_default_str()
        ->group("FHDOF detector");
    app.add_option("--n-octave-layers",
                   f.detector.n_octave_layers,
                   "SURF layers per octave")
        ->capture_default_str()
        ->group("FHDOF detector");
    app.add_option("--fast-threshold",
                   f.detector.fast_threshold,
                   "FAST/AGAST threshold")
        ->capture_default_str()
        ->group("FHDOF detector");
    app.add_option("--max-keypoints",
                   f.detector.max_keypoints,
                   "ORB/GFTT keypoint limit")
        ->capture_default_str()
        ->group("FHDOF detector");
    app.add_option(
           "--grid-cols", f.histogram.grid_cols, "Grid columns (paper: 64)")
        ->capture_default_str()
        ->group("FHDOF histogram");
    app.add_option(
           "--grid-rows", f.histogram.grid_rows, "Grid rows (paper: 36)")
        ->capture_default_str()
        ->group("FHDOF histogram");
    app.add_option(
           "--working-width",
           f.histogram.working_width,
           "Detection working width (paper reading: 960 = 64 patches of 15 px)")
        ->capture_default_str()
        ->group("FHDOF histogram");
    app.add_option("--working-height",
                   f.histogram.working_height,
                   "Detection working height (paper reading: 540 = 36 x 15 px)")
        ->capture_default_str()
        ->group("FHDOF histogram");
    app.add_option("--patch-size",
                   f.histogram.patch_size,
                   "Cell side in working pixels (paper: 15); working size must "
                   "be grid x "
                   "patch; 0 = set grid and working size freely")
        ->capture_default_str()
        ->group("FHDOF histogram");
    app.add_option("--normalize-histogram",
                   f.histogram.normalize,
                   "Histogram cells sum to 1 (paper: raw counts)")
        ->capture_default_str()
        ->group("FHDOF histogram");
    // Flow.
    std::string flow = features::FlowAlgorithmToString(f.flow.algorithm);
    std::string dis_preset = features::DisPresetToString(f.flow.dis_preset);
    std::string grid_resize = features::GridResizeToString(f.flow.resize);
    std::string first_frame = features::FirstFrameRuleToString(f.first_frame);
    app.add_option("--flow", flow, "farneback (paper) or dis")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--flow-width",
                   f.flow.width,
                   "Flow working width; 0 = native (paper)")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--flow-height",
                   f.flow.height,
                   "Flow working height; 0 = aspect ratio")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--pyr-scale", f.flow.pyr_scale, "Farnebäck pyramid scale")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--levels", f.flow.levels, "Farnebäck pyramid levels")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--winsize", f.flow.winsize, "Farnebäck window size")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option(
           "--iterations", f.flow.iterations, "Farnebäck iterations per level")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--poly-n",
                   f.flow.poly_n,
                   "Farnebäck polynomial neighbourhood (5 or 7)")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option(
           "--poly-sigma", f.flow.poly_sigma, "Farnebäck polynomial sigma")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--gaussian-window",
                   f.flow.gaussian_window,
                   "Farnebäck Gaussian window")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option(
           "--dis-preset", dis_preset, "DIS preset: ultrafast, fast, medium")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--grid-resize",
                   grid_resize,
                   "Magnitude to grid: linear (paper) or area")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--magnitude-in-source-pixels",
                   f.flow.magnitude_in_source_pixels,
                   "Scale flow magnitude to input-frame pixels")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--first-frame", first_frame, "zero or copy_second")
        ->capture_default_str()
        ->group("FHDOF flow");
    app.add_option("--parallel-stages",
                   f.parallel_stages,
                   "Detect and compute flow of a frame on two threads")
        ->capture_default_str()
        ->group("Pipeline");
    app.add_option("--threaded", pipeline.threaded, "Decode on a second thread")
        ->capture_default_str()
        ->group("Pipeline");
    app.add_option("--queue-size", pipeline.queue_size, "Frames decoded ahead")
        ->capture_default_str()
        ->group("Pipeline");
    app.add_flag("--no-progress", no_progress, "Do not print progress");
    AddConfigFileOption(&app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return app.exit(e) == 0 ? 0 : 2;
    }

    f.detector.type = features::DetectorTypeFromString(detector);
    f.flow.algorithm = features::FlowAlgorithmFromString(flow);
    f.flow.dis_preset = features::DisPresetFromString(dis_preset);
    f.flow.resize = features::GridResizeFromString(grid_resize);
    f.first_frame = features::FirstFrameRuleFromString(first_frame);
    features::ApplyOptionsJson(method_options, &options);

    auto extractor = features::FrameFeatureExtractor::Create(options);
    auto source = sources.size() == 1
                      ? io::VideoSource::Open(sources[0], source_options)
                      : io::VideoSource::Open(sources, source_options);
    Progress progress("artis_features " + options.method,
                      std::max(source->frame_count(), 0),
                      !no_progress);
    Descriptors descriptors;
    features::ExtractTimings timings;
    features::ExtractFeatures(
        source.get(),
        extractor.get(),
        &descriptors,
        [&](int done, int) { progress.Update(done); },
        pipeline,
        &timings);
    progress.Finish();
    io::WriteFeatureFile(
        out,
        descriptors,
        features::MakeFeatureFileMeta(*source, *extractor, descriptors.rows()));
    if (!no_progress) {
      std::fprintf(stderr,
                   "artis_features: %d frames x %d dims -> %s (%.1f fps; "
                   "decode %.1f ms, "
                   "prepare %.1f ms, features %.1f ms a frame)\n",
                   static_cast<int>(descriptors.rows()),
                   static_cast<int>(descriptors.cols()),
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
