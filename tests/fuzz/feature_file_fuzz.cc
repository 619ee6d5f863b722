// Fuzz target: the HDF5 feature-file reader (io::ReadFeatureFile) and the
// matrix-file reader (io::ReadMatrixFile) on the same bytes, written to a
// temporary .h5 file. Malformed, truncated or inconsistent files must throw
// IoError naming the file; an accepted feature file must hold only finite
// values and frame_count rows.
//
// HDF5 itself (libhdf5, Debian's build) is not instrumented: the fuzzer sees
// the coverage of ARTiS's checks only, and a crash inside libhdf5 is a
// libhdf5 bug (reported as such, see docs/TESTING.md).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "artis/io/feature_file.h"
#include "artis/io/matrix_file.h"
#include "artis/util/check.h"
#include "fuzz_util.h"

// libhdf5 trusts sizes read from the file and mallocs them (e.g. 2^60 bytes
// in H5C_protect for a damaged object header), then handles the NULL that
// malloc returns: let ASan return NULL instead of stopping the run there.
// scripts/run_sanitizers.sh also lifts libFuzzer's per-malloc limit for this
// target; the RSS limit still holds.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = artis::fuzz::WriteInput("features.h5", data, size);
  try {
    artis::io::FeatureFileMeta meta;
    const artis::Descriptors f = artis::io::ReadFeatureFile(path, &meta);
    if (meta.frame_count != f.rows()) std::abort();
    for (Eigen::Index i = 0; i < f.size(); ++i)
      if (!std::isfinite(f.data()[i])) std::abort();
  } catch (const artis::IoError&) {
  }
  try {
    std::string attributes;
    (void)artis::io::ReadMatrixFile(path, &attributes);
  } catch (const artis::IoError&) {
  }
  return 0;
}
