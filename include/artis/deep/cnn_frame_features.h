#pragma once

// The "cnn" method of features::FrameFeatureExtractor: CNN frame features
// (CnnFeatureExtractor, cnn_features.h) in the streaming extractor, so that
// artis_features --method cnn, ExtractFeatures() and HDF5 feature caching work
// as for FHDOF. Options travel as ExtractorOptions::method_options_json, a flat
// JSON object whose keys are CnnFeatureOptions field names, e.g.
//   {"model_path": "resnet152.onnx", "output_layer": "pool5",
//    "mean": [123.675, 116.28, 103.53], "std": [58.395, 57.12, 57.375]}
//
// The pipeline feeds one frame at a time (Prepare() runs the preprocessing on
// the decode thread, PushPrepared() the forward pass at batch 1); use
// CnnFeatureExtractor::ExtractSource for batched inference.

#include <string>

#include "artis/deep/cnn_features.h"

namespace artis::deep {

/// Sets the fields of `options` named in a flat JSON object ("mean"/"std": one
/// number or three). Throws std::invalid_argument on unknown keys (listing the
/// valid ones), wrongly typed values and malformed JSON.
void ApplyCnnOptionsJson(const std::string& json, CnnFeatureOptions* options);
/// All fields of `options` as a flat JSON object (what ApplyCnnOptionsJson
/// reads).
std::string CnnOptionsToJson(const CnnFeatureOptions& options);

/// Registers the "cnn" frame-feature method with features::RegisterExtractor.
/// Idempotent and thread-safe; call it before FrameFeatureExtractor::Create
/// (the Python module calls it on import).
void RegisterCnnFrameFeatures();

}  // namespace artis::deep
