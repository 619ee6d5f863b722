#include "artis/util/blas.h"

#ifdef ARTIS_HAVE_OPENBLAS
#include <cblas.h>
#endif

namespace artis {

bool HasBlas() {
#ifdef ARTIS_HAVE_OPENBLAS
  return true;
#else
  return false;
#endif
}

std::string BlasInfo() {
#ifdef ARTIS_HAVE_OPENBLAS
  std::string info = openblas_get_config();
  const std::string core = openblas_get_corename();
  if (info.find(core) == std::string::npos) info += " " + core;
  return info;
#else
  return "none";
#endif
}

}  // namespace artis
