#include "feature_flags.h"

#include <nlohmann/json.hpp>

#include "artis/deep/cnn_frame_features.h"

namespace artis::apps {

void FeatureFlags::Add(CLI::App* app) {
  app->add_option(
         "--feature-options",
         feature_options,
         "Options of the feature method as a flat JSON object (keys as "
         "in a feature file's 'options' attribute)")
      ->capture_default_str()
      ->group("Features");
  app->add_option(
         "--cnn-preset",
         cnn_preset,
         "CNN for TPDF: lite0 (embedded EfficientNet-Lite0), resnet152 (ONNX "
         "exported from torchvision), resnet152-caffe (the paper's)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lite0", "resnet152", "resnet152-caffe"}))
      ->group("CNN (tpdf)");
  app->add_option(
         "--cnn-model", cnn_model, "CNN model file (.onnx, .caffemodel, .pb)")
      ->group("CNN (tpdf)");
  app->add_option(
         "--cnn-config", cnn_config, "CNN config file (.prototxt, .pbtxt)")
      ->group("CNN (tpdf)");
  app->add_option("--cnn-layer",
                  cnn_layer,
                  "CNN output layer (default: the global pool)")
      ->group("CNN (tpdf)");
  // HOF/MBH ("hofmbh"; see include/artis/features/motion_histograms.h).
  app->add_option("--hofmbh-bins", hofmbh.bins, "Orientation bins (IDT: 8)")
      ->capture_default_str()
      ->group("HOF/MBH (hofmbh)");
  app->add_option("--hofmbh-min-flow",
                  hofmbh.min_flow,
                  "Zero-motion bin threshold in flow pixels (IDT: 0.4)")
      ->capture_default_str()
      ->group("HOF/MBH (hofmbh)");
  app->add_option("--hofmbh-grid-cols",
                  hofmbh.grid_cols,
                  "Spatial cells across (IDT: 2)")
      ->capture_default_str()
      ->group("HOF/MBH (hofmbh)");
  app->add_option(
         "--hofmbh-grid-rows", hofmbh.grid_rows, "Spatial cells down (IDT: 2)")
      ->capture_default_str()
      ->group("HOF/MBH (hofmbh)");
  app->add_option("--hofmbh-temporal-cells",
                  hofmbh.temporal_cells,
                  "Trailing temporal cells (IDT: 3)")
      ->capture_default_str()
      ->group("HOF/MBH (hofmbh)");
  app->add_option("--hofmbh-frames-per-cell",
                  hofmbh.frames_per_cell,
                  "Frame pairs per temporal cell (IDT: 15 / 3 = 5)")
      ->capture_default_str()
      ->group("HOF/MBH (hofmbh)");
  app->add_option("--hofmbh-normalization",
                  hofmbh_normalization_,
                  "root_l1 (RootSIFT, IDT), l2 or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"root_l1", "l2", "none"}))
      ->group("HOF/MBH (hofmbh)");
  // Stack ("stack"; see include/artis/features/stacked_features.h).
  app->add_option("--stack-methods",
                  stack_methods,
                  "Methods of the stack, comma-separated (default cnn,hofmbh)")
      ->group("Stack (stack)");
  app->add_option("--stack-weights",
                  stack_weights,
                  "Block weights, comma-separated (default all 1)")
      ->group("Stack (stack)");
  // Source.
  app->add_option("--start-frame", source.start_frame, "First frame")
      ->capture_default_str()
      ->group("Source");
  app->add_option(
         "--end-frame", source.end_frame, "One past the last frame; -1 = end")
      ->capture_default_str()
      ->group("Source");
  app->add_option("--stride", source.stride, "Use every stride-th frame")
      ->capture_default_str()
      ->group("Source");
  app->add_option("--allow-truncated",
                  source.allow_truncated,
                  "Read what a truncated video holds instead of failing")
      ->capture_default_str()
      ->group("Source");

  // FHDOF: detector and histogram.
  features::FhdofOptions& f = options.fhdof;
  detector_ = features::DetectorTypeToString(f.detector.type);
  app->add_option(
         "--detector", detector_, "surf, opencv-surf, fast, orb, agast, gftt")
      ->capture_default_str()
      ->group("FHDOF detector");
  app->add_option("--hessian-threshold",
                  f.detector.hessian_threshold,
                  "SURF Hessian threshold")
      ->capture_default_str()
      ->group("FHDOF detector");
  app->add_option("--n-octaves", f.detector.n_octaves, "SURF octaves")
      ->capture_default_str()
      ->group("FHDOF detector");
  app->add_option("--n-octave-layers",
                  f.detector.n_octave_layers,
                  "SURF layers per octave")
      ->capture_default_str()
      ->group("FHDOF detector");
  app->add_option(
         "--fast-threshold", f.detector.fast_threshold, "FAST/AGAST threshold")
      ->capture_default_str()
      ->group("FHDOF detector");
  app->add_option(
         "--max-keypoints", f.detector.max_keypoints, "ORB/GFTT keypoint limit")
      ->capture_default_str()
      ->group("FHDOF detector");
  app->add_option(
         "--grid-cols", f.histogram.grid_cols, "Grid columns (paper: 64)")
      ->capture_default_str()
      ->group("FHDOF histogram");
  app->add_option("--grid-rows", f.histogram.grid_rows, "Grid rows (paper: 36)")
      ->capture_default_str()
      ->group("FHDOF histogram");
  app->add_option(
         "--working-width",
         f.histogram.working_width,
         "Detection working width (paper reading: 960 = 64 patches of 15 px)")
      ->capture_default_str()
      ->group("FHDOF histogram");
  app->add_option("--working-height",
                  f.histogram.working_height,
                  "Detection working height (paper reading: 540 = 36 x 15 px)")
      ->capture_default_str()
      ->group("FHDOF histogram");
  app->add_option("--patch-size",
                  f.histogram.patch_size,
                  "Cell side in working pixels (paper: 15); working size must "
                  "be grid x "
                  "patch; 0 = set grid and working size freely")
      ->capture_default_str()
      ->group("FHDOF histogram");
  app->add_option("--normalize-histogram",
                  f.histogram.normalize,
                  "Histogram cells sum to 1 (paper: raw counts)")
      ->capture_default_str()
      ->group("FHDOF histogram");
  // Flow.
  flow_ = features::FlowAlgorithmToString(f.flow.algorithm);
  dis_preset_ = features::DisPresetToString(f.flow.dis_preset);
  grid_resize_ = features::GridResizeToString(f.flow.resize);
  first_frame_ = features::FirstFrameRuleToString(f.first_frame);
  app->add_option("--flow", flow_, "farneback (paper) or dis")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option(
         "--flow-width", f.flow.width, "Flow working width; 0 = native (paper)")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--flow-height",
                  f.flow.height,
                  "Flow working height; 0 = aspect ratio")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--pyr-scale", f.flow.pyr_scale, "Farnebäck pyramid scale")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--levels", f.flow.levels, "Farnebäck pyramid levels")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--winsize", f.flow.winsize, "Farnebäck window size")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option(
         "--iterations", f.flow.iterations, "Farnebäck iterations per level")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--poly-n",
                  f.flow.poly_n,
                  "Farnebäck polynomial neighbourhood (5 or 7)")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option(
         "--poly-sigma", f.flow.poly_sigma, "Farnebäck polynomial sigma")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--gaussian-window",
                  f.flow.gaussian_window,
                  "Farnebäck Gaussian window")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option(
         "--dis-preset", dis_preset_, "DIS preset: ultrafast, fast, medium")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--grid-resize",
                  grid_resize_,
                  "Magnitude to grid: linear (paper) or area")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--magnitude-in-source-pixels",
                  f.flow.magnitude_in_source_pixels,
                  "Scale flow magnitude to input-frame pixels")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--first-frame", first_frame_, "zero or copy_second")
      ->capture_default_str()
      ->group("FHDOF flow");
  app->add_option("--parallel-stages",
                  f.parallel_stages,
                  "Detect and compute flow of a frame on two threads")
      ->capture_default_str()
      ->group("Pipeline");
  app->add_option("--threaded", pipeline.threaded, "Decode on a second thread")
      ->capture_default_str()
      ->group("Pipeline");
  app->add_option("--queue-size", pipeline.queue_size, "Frames decoded ahead")
      ->capture_default_str()
      ->group("Pipeline");
}

void FeatureFlags::Apply() {
  features::FhdofOptions& f = options.fhdof;
  f.detector.type = features::DetectorTypeFromString(detector_);
  f.flow.algorithm = features::FlowAlgorithmFromString(flow_);
  f.flow.dis_preset = features::DisPresetFromString(dis_preset_);
  f.flow.resize = features::GridResizeFromString(grid_resize_);
  f.first_frame = features::FirstFrameRuleFromString(first_frame_);
  if (options.method == "cnn") {
    deep::CnnFeatureOptions cnn = deep::CnnFeatureOptions::Lite0();
    if (cnn_preset == "resnet152") {
      cnn = cnn_model.empty()
                ? deep::CnnFeatureOptions::ResNet152Torchvision()
                : deep::CnnFeatureOptions::ResNet152Torchvision(cnn_model);
    } else if (cnn_preset == "resnet152-caffe") {
      cnn = deep::CnnFeatureOptions::ResNet152Caffe();
      if (!cnn_config.empty()) cnn.config_path = cnn_config;
    }
    if (!cnn_model.empty()) cnn.model_path = cnn_model;
    if (!cnn_config.empty()) cnn.config_path = cnn_config;
    if (!cnn_layer.empty()) cnn.output_layer = cnn_layer;
    options.method_options_json = deep::CnnOptionsToJson(cnn);
  }
  // HOF/MBH flags: only the values that differ from the defaults.
  hofmbh.normalization =
      features::MotionNormalizationFromString(hofmbh_normalization_);
  const features::MotionHistogramOptions hd;
  nlohmann::json hj = nlohmann::json::object();
  if (hofmbh.bins != hd.bins) hj["bins"] = hofmbh.bins;
  if (hofmbh.min_flow != hd.min_flow) hj["min_flow"] = hofmbh.min_flow;
  if (hofmbh.grid_cols != hd.grid_cols) hj["grid_cols"] = hofmbh.grid_cols;
  if (hofmbh.grid_rows != hd.grid_rows) hj["grid_rows"] = hofmbh.grid_rows;
  if (hofmbh.temporal_cells != hd.temporal_cells)
    hj["temporal_cells"] = hofmbh.temporal_cells;
  if (hofmbh.frames_per_cell != hd.frames_per_cell)
    hj["frames_per_cell"] = hofmbh.frames_per_cell;
  if (hofmbh.normalization != hd.normalization)
    hj["normalization"] = hofmbh_normalization_;
  if (options.method == "hofmbh" && !hj.empty())
    features::ApplyOptionsJson(hj.dump(), &options);
  if (options.method == "stack") {
    nlohmann::json sj = nlohmann::json::object();
    if (!stack_methods.empty()) sj["methods"] = stack_methods;
    if (!stack_weights.empty()) sj["weights"] = stack_weights;
    if (!hj.empty()) sj["hofmbh"] = hj;
    // The CNN flags go to the stack's cnn block (the default stack has one).
    const bool has_cnn =
        stack_methods.empty() ||
        ("," + stack_methods + ",").find(",cnn,") != std::string::npos;
    if (has_cnn && (cnn_preset != "lite0" || !cnn_model.empty() ||
                    !cnn_config.empty() || !cnn_layer.empty())) {
      deep::CnnFeatureOptions cnn = deep::CnnFeatureOptions::Lite0();
      if (cnn_preset == "resnet152") {
        cnn = cnn_model.empty()
                  ? deep::CnnFeatureOptions::ResNet152Torchvision()
                  : deep::CnnFeatureOptions::ResNet152Torchvision(cnn_model);
      } else if (cnn_preset == "resnet152-caffe") {
        cnn = deep::CnnFeatureOptions::ResNet152Caffe();
      }
      if (!cnn_model.empty()) cnn.model_path = cnn_model;
      if (!cnn_config.empty()) cnn.config_path = cnn_config;
      if (!cnn_layer.empty()) cnn.output_layer = cnn_layer;
      sj["cnn"] = nlohmann::json::parse(deep::CnnOptionsToJson(cnn));
    }
    if (!sj.empty()) features::ApplyOptionsJson(sj.dump(), &options);
  }
  features::ApplyOptionsJson(feature_options, &options);
}

features::FeatureCacheOptions FeatureFlags::CacheOptions(
    const std::string& cache_dir, bool progress) const {
  features::FeatureCacheOptions cache;
  cache.cache_dir = cache_dir;
  cache.video = source;
  cache.pipeline = pipeline;
  cache.progress = progress;
  return cache;
}

}  // namespace artis::apps
