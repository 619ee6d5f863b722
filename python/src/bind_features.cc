#include <memory>
#include <string>
#include <vector>

#include "artis/features/extractor.h"
#include "artis/io/feature_file.h"
#include "artis/io/video_source.h"
#include "artis/util/progress.h"
#include "artis/util/version.h"
#include "bindings.h"

namespace artis::python {

// ---- Frame feature extraction (FHDOF and registered methods) ---------------
// Block of the fhdof branch: extract_features, FeatureExtractor.
namespace {

// Python dict <-> JSON text through the json module (GIL held).
std::string DictToJson(const py::dict& d) {
  return py::module_::import("json").attr("dumps")(d).cast<std::string>();
}

py::object JsonToPython(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

features::ExtractorOptions OptionsFromKwargs(const std::string& method,
                                             const py::dict& options) {
  features::ExtractorOptions o;
  o.method = method;
  features::ApplyOptionsJson(DictToJson(options), &o);
  return o;
}

// Pops `key` from `d` (if there) and returns it cast to T, else `fallback`.
template <typename T>
T Pop(py::dict* d, const char* key, T fallback) {
  if (!d->contains(key)) return fallback;
  T value = (*d)[key].cast<T>();
  PyDict_DelItemString(d->ptr(), key);
  return value;
}

}  // namespace

// Defined in bind_io.cc (feature files).
py::dict FeatureMetaToDict(const io::FeatureFileMeta& meta);

namespace {

void BindFrameFeatures(py::module_& m) {
  py::class_<features::FrameFeatureExtractor>(
      m,
      "FeatureExtractor",
      "Streaming per-frame features: push(frame) returns one descriptor "
      "(float32, dim) per frame; the first FHDOF frame is all zeros.")
      .def(py::init([](const std::string& method, const py::kwargs& options) {
             return features::FrameFeatureExtractor::Create(
                 OptionsFromKwargs(method, py::dict(options)));
           }),
           py::arg("method") = "fhdof",
           "FeatureExtractor(method='fhdof', **options); options as in "
           "extract_features.")
      .def(
          "push",
          [](features::FrameFeatureExtractor& e, const py::array& frame) {
            const cv::Mat view = ImageView(frame, "frame");
            py::array_t<float> out(std::vector<py::ssize_t>{e.dim()});
            float* data = out.mutable_data();
            {
              py::gil_scoped_release release;
              e.Push(view, data);
            }
            return out;
          },
          py::arg("frame"),
          "Feeds the next frame (uint8 H x W gray or H x W x 3 BGR); returns "
          "its descriptor.")
      .def("reset",
           &features::FrameFeatureExtractor::Reset,
           "Starts a new sequence (the next frame is a first frame).")
      .def_property_readonly(
          "dim", &features::FrameFeatureExtractor::dim, "Descriptor length.")
      .def_property_readonly(
          "method", &features::FrameFeatureExtractor::method, "Method name.")
      .def_property_readonly(
          "options",
          [](const features::FrameFeatureExtractor& e) {
            return JsonToPython(e.OptionsJson());
          },
          "All options in effect (dict).")
      .def_property_readonly(
          "grid",
          [](const features::FrameFeatureExtractor& e) {
            return py::make_tuple(e.grid().width, e.grid().height);
          },
          "(grid_cols, grid_rows); (0, 0) when not grid-shaped.")
      .def("__repr__", [](const features::FrameFeatureExtractor& e) {
        return "FeatureExtractor(method='" + e.method() +
               "', dim=" + std::to_string(e.dim()) + ")";
      });

  m.def("feature_methods",
        &features::RegisteredExtractors,
        "Names of the registered per-frame feature methods.");

  m.def(
      "extract_features",
      [](const py::object& source,
         const std::string& method,
         const py::kwargs& kwargs) {
        py::dict options(kwargs);
        io::VideoSourceOptions so;
        so.start_frame = Pop<int>(&options, "start_frame", so.start_frame);
        so.end_frame = Pop<int>(&options, "end_frame", so.end_frame);
        so.stride = Pop<int>(&options, "stride", so.stride);
        so.allow_truncated =
            Pop<bool>(&options, "allow_truncated", so.allow_truncated);
        features::PipelineOptions pipeline;
        pipeline.threaded = Pop<bool>(&options, "threaded", pipeline.threaded);
        pipeline.queue_size =
            Pop<int>(&options, "queue_size", pipeline.queue_size);
        const bool show_progress = Pop<bool>(&options, "progress", false);
        const features::ExtractorOptions eo =
            OptionsFromKwargs(method, options);
        std::vector<std::string> specs;
        if (py::isinstance<py::str>(source) ||
            py::hasattr(source, "__fspath__")) {
          specs.push_back(py::str(source).cast<std::string>());
        } else {
          for (const auto& s : source)
            specs.push_back(py::str(s).cast<std::string>());
        }
        Descriptors d;
        io::FeatureFileMeta meta;
        {
          py::gil_scoped_release release;
          auto extractor = features::FrameFeatureExtractor::Create(eo);
          auto src = specs.size() == 1 ? io::VideoSource::Open(specs[0], so)
                                       : io::VideoSource::Open(specs, so);
          Progress progress(
              "extract_features " + method, src->frame_count(), show_progress);
          features::ExtractFeatures(
              src.get(),
              extractor.get(),
              &d,
              [&](int done, int) { progress.Update(done); },
              pipeline);
          progress.Finish();
          meta = features::MakeFeatureFileMeta(
              *src, *extractor, static_cast<int>(d.rows()));
          meta.artis_version = Version();
        }
        return py::make_tuple(ToNumpy(d), FeatureMetaToDict(meta));
      },
      py::arg("source"),
      py::arg("method") = "fhdof",
      R"doc(Extracts one descriptor per frame of a video in memory.

source: video file, image folder, clip list (.txt), 'cam:N', or a list of
  clips played back to back.
method: 'fhdof' (default) or another registered method (feature_methods()).
options (keywords): the method's options, keys as in the 'options' of the
  returned meta (fhdof: detector, hessian_threshold, grid_cols, grid_rows,
  detection_width, flow, flow_width, winsize, grid_resize, first_frame, ...);
  source: start_frame, end_frame, stride, allow_truncated; pipeline: threaded,
  queue_size; progress=True prints progress to stderr.
Returns (features n x d float32, meta dict as load_features gives).
Raises ValueError for bad options, artis.IoError for unreadable sources.)doc");
}

}  // namespace

void BindFeatures(py::module_& m) {
  BindFrameFeatures(m);
  // Other blocks (the surf branch: detect_surf, feature histogram) go below.
}

}  // namespace artis::python
