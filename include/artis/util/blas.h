#pragma once

// Whether this build of ARTiS has an optimised BLAS (Debian's OpenBLAS, CMake
// option ARTIS_USE_BLAS), for the stages that use it: the similarity GEMMs
// (similarity/gemm.h) and the CNN convolutions (CnnFeatureOptions::
// convolution).

#include <string>

namespace artis {

/// True when the library was built against OpenBLAS.
bool HasBlas();

/// A one-line description of the BLAS (e.g. "OpenBLAS 0.3.21 DYNAMIC_ARCH
/// NO_AFFINITY SkylakeX"), or "none".
std::string BlasInfo();

}  // namespace artis
