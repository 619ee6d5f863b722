#pragma once

// HDF5 files of a (difference or similarity) matrix, as `artis_match
// --matrix` writes them:
//
//   /matrix              dataset, m x n float32, rows = reference frames,
//                        columns = observation frames (row-major on disk, so
//                        h5py's f["matrix"][i, j] is reference i, observation
//                        j); non-finite cells (e.g. -inf below a threshold)
//                        allowed
//   /matrix attributes   attributes (string, JSON object: method, options,
//                        frame offsets ...), artis_version (string)
//
// Written atomically; every failure throws artis::IoError naming the file.

#include <string>

#include "artis/util/types.h"

namespace artis::io {

void WriteMatrixFile(const std::string& path,
                     const MatrixXf& matrix,
                     const std::string& attributes_json = "{}");

/// Reads a matrix file; `attributes_json` (may be null) receives the JSON.
MatrixXf ReadMatrixFile(const std::string& path,
                        std::string* attributes_json = nullptr);

}  // namespace artis::io
