// The Python module artis._artis. Thin: every bind_<module>.cc maps one
// library module; this file only calls them in layer order.
#include <pybind11/pybind11.h>

#include "bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(_artis, m) {
  m.doc() = "ARTiS: one-shot action recognition in task space (C++ core).";
  m.attr("__version__") = VERSION_INFO;
  artis::python::BindUtil(m);
#ifdef ARTIS_BIND_IO
  artis::python::BindIo(m);
#endif
#ifdef ARTIS_BIND_SYNTH
  artis::python::BindSynth(m);
#endif
#ifdef ARTIS_BIND_FEATURES
  artis::python::BindFeatures(m);
#endif
#ifdef ARTIS_BIND_DEEP
  artis::python::BindDeep(m);
#endif
#ifdef ARTIS_BIND_SIMILARITY
  artis::python::BindSimilarity(m);
#endif
#ifdef ARTIS_BIND_TRACKING
  artis::python::BindTracking(m);
#endif
#ifdef ARTIS_BIND_OPTIONS
  artis::python::BindOptions(m);
#endif
#ifdef ARTIS_BIND_MATCHING
  artis::python::BindMatching(m);
#endif
#ifdef ARTIS_BIND_EVAL
  artis::python::BindEval(m);
#endif
#ifdef ARTIS_BIND_VIS
  artis::python::BindVis(m);
#endif
#ifdef ARTIS_BIND_ONLINE
  artis::python::BindOnline(m);
#endif
#ifdef ARTIS_BIND_PIPELINE
  artis::python::BindPipeline(m);
#endif
}
