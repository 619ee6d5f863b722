#include <algorithm>
#include <iterator>

#include "artis/io/feature_file.h"
#include "artis/io/labels.h"
#include "artis/io/task_dataset.h"
#include "artis/io/video_source.h"
#include "bindings.h"
#include "options_class.h"

namespace artis::python {

void BindFeatureFiles(py::module_& m);

namespace {

py::list SegmentsToList(const io::RunLabels& labels) {
  py::list out;
  for (const auto& s : labels.segments)
    out.append(py::make_tuple(s.action, s.start, s.end));
  return out;
}

}  // namespace

void BindIo(py::module_& m) {
  // From VideoSourceOptions' description (options_class.h).
  BindOptionsClass<io::VideoSourceOptions>(
      m,
      "VideoSourceOptions",
      "Options of VideoSource (working size, range, stride, gray; the "
      "--video.* flags).");

  py::class_<io::VideoSource>(
      m,
      "VideoSource",
      "Streams frames (numpy uint8, BGR or gray) from a video file, an "
      "image folder, a clip list (.txt or a list of paths) or a camera "
      "('cam:N'). Iterate it to get frames one at a time.")
      .def(py::init([](const py::object& spec,
                       int width,
                       int height,
                       int start_frame,
                       int end_frame,
                       int stride,
                       bool grayscale,
                       bool allow_truncated) {
             io::VideoSourceOptions o;
             o.width = width;
             o.height = height;
             o.start_frame = start_frame;
             o.end_frame = end_frame;
             o.stride = stride;
             o.grayscale = grayscale;
             o.allow_truncated = allow_truncated;
             if (py::isinstance<py::str>(spec) ||
                 py::hasattr(spec, "__fspath__")) {
               return io::VideoSource::Open(py::str(spec).cast<std::string>(),
                                            o);
             }
             return io::VideoSource::Open(
                 CastArg<std::vector<std::string>>(
                     spec, "source (a path or a list of paths)"),
                 o);
           }),
           py::arg("source"),
           py::arg("width") = 0,
           py::arg("height") = 0,
           py::arg("start_frame") = 0,
           py::arg("end_frame") = -1,
           py::arg("stride") = 1,
           py::arg("grayscale") = false,
           py::arg("allow_truncated") = false)
      .def(
          "read",
          [](io::VideoSource& s) -> py::object {
            cv::Mat f;
            bool ok;
            {
              py::gil_scoped_release release;
              ok = s.Read(&f);
            }
            if (!ok) return py::none();
            return MatToNumpy(f);
          },
          "Next frame as a numpy array, or None at the end.")
      .def("__iter__", [](io::VideoSource& s) -> io::VideoSource& { return s; })
      .def("__next__",
           [](io::VideoSource& s) -> py::object {
             cv::Mat f;
             bool ok;
             {
               py::gil_scoped_release release;
               ok = s.Read(&f);
             }
             if (!ok) throw py::stop_iteration();
             return MatToNumpy(f);
           })
      .def("__len__",
           [](const io::VideoSource& s) {
             if (s.frame_count() < 0)
               throw py::type_error("camera sources have no length");
             return s.frame_count();
           })
      .def_property_readonly("fps", &io::VideoSource::fps)
      .def_property_readonly("frame_count",
                             &io::VideoSource::frame_count,
                             "Frames this source will return (-1 for cameras).")
      .def_property_readonly("index",
                             &io::VideoSource::index,
                             "Source index of the frame last returned.")
      .def_property_readonly("frame_size",
                             [](const io::VideoSource& s) {
                               return py::make_tuple(s.frame_size().width,
                                                     s.frame_size().height);
                             })
      .def_property_readonly("native_size",
                             [](const io::VideoSource& s) {
                               return py::make_tuple(s.native_size().width,
                                                     s.native_size().height);
                             })
      .def_property_readonly("description", &io::VideoSource::description);

  m.def("list_images",
        &io::ListImages,
        py::arg("folder"),
        "Images of a folder in natural order.");
  m.def("read_actions",
        &io::ReadActionList,
        py::arg("path"),
        "Read a task's actions.txt.");
  m.def(
      "read_labels",
      [](const std::string& path,
         const std::vector<std::string>& actions,
         int num_frames) {
        return SegmentsToList(io::ReadRunLabels(path, actions, num_frames));
      },
      py::arg("path"),
      py::arg("actions") = std::vector<std::string>{},
      py::arg("num_frames") = -1,
      "Read and validate a label CSV (action,start,end; inclusive). Returns a "
      "list of "
      "(action, start, end) sorted by start. Raises artis.IoError naming file "
      "and line.");
  m.def(
      "frame_actions",
      [](const std::string& path,
         const std::vector<std::string>& actions,
         int num_frames) {
        const auto labels = io::ReadRunLabels(path, actions, num_frames);
        const auto fa = labels.FrameActions(
            num_frames >= 0 ? num_frames : labels.EndFrame());
        py::array_t<int32_t> out(
            std::vector<py::ssize_t>{static_cast<py::ssize_t>(fa.size())});
        std::copy(fa.begin(), fa.end(), out.mutable_data());
        return out;
      },
      py::arg("path"),
      py::arg("actions"),
      py::arg("num_frames") = -1,
      "Per-frame action ids (index into actions; -1 = unlabelled) of a label "
      "CSV.");
  m.def(
      "write_labels",
      [](const std::string& path,
         const std::vector<std::tuple<std::string, int, int>>& segs) {
        io::RunLabels l;
        for (const auto& [a, s, e] : segs) l.segments.push_back({a, s, e, -1});
        io::WriteRunLabels(path, l);
      },
      py::arg("path"),
      py::arg("segments"),
      "Write (action, start, end) segments as a label CSV, atomically.");
  m.def(
      "load_task",
      [](const std::string& dir) {
        const auto t = io::LoadTaskDataset(dir);
        py::list runs;
        for (size_t i = 0; i < t.runs.size(); ++i) {
          py::dict r;
          r["name"] = t.runs[i].name;
          r["video"] = t.runs[i].video;
          r["labels_path"] = t.runs[i].labels_path;
          r["labels"] = SegmentsToList(t.LoadLabels(i));
          runs.append(r);
        }
        py::dict d;
        d["name"] = t.name;
        d["dir"] = t.dir;
        d["actions"] = t.actions;
        d["runs"] = runs;
        return d;
      },
      py::arg("folder"),
      "Load a task folder (actions.txt + <run>.<video> + <run>.csv) and "
      "validate its labels.");
  BindFeatureFiles(m);
}

// Feature files (block of the fhdof branch).

py::dict FeatureMetaToDict(const io::FeatureFileMeta& meta) {
  const py::module_ json = py::module_::import("json");
  py::dict d;
  d["method"] = meta.method;
  d["options"] = json.attr("loads")(meta.options_json);
  d["source"] = meta.source;
  d["frame_count"] = meta.frame_count;
  d["fps"] = meta.fps;
  d["frame_width"] = meta.frame_width;
  d["frame_height"] = meta.frame_height;
  d["grid_cols"] = meta.grid_cols;
  d["grid_rows"] = meta.grid_rows;
  d["artis_version"] = meta.artis_version;
  d["extra"] = json.attr("loads")(meta.extra_json);
  return d;
}

namespace {

// A JSON text from a dict/list (json.dumps) or a str taken as JSON text.
std::string ToJsonText(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return py::module_::import("json").attr("dumps")(value).cast<std::string>();
}

io::FeatureFileMeta FeatureMetaFromDict(const py::dict& d) {
  static const char* const kKeys[] = {"method",
                                      "options",
                                      "source",
                                      "frame_count",
                                      "fps",
                                      "frame_width",
                                      "frame_height",
                                      "grid_cols",
                                      "grid_rows",
                                      "artis_version",
                                      "extra"};
  for (const auto& item : d) {
    const std::string key = py::str(item.first).cast<std::string>();
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      throw std::invalid_argument("save_features: unknown meta key '" + key +
                                  "'");
    }
  }
  io::FeatureFileMeta m;
  if (d.contains("method"))
    m.method = CastArg<std::string>(d["method"], "meta['method']");
  if (d.contains("options")) m.options_json = ToJsonText(d["options"]);
  if (d.contains("source"))
    m.source = CastArg<std::string>(d["source"], "meta['source']");
  if (d.contains("fps")) m.fps = CastArg<double>(d["fps"], "meta['fps']");
  if (d.contains("frame_width"))
    m.frame_width = CastArg<int64_t>(d["frame_width"], "meta['frame_width']");
  if (d.contains("frame_height"))
    m.frame_height =
        CastArg<int64_t>(d["frame_height"], "meta['frame_height']");
  if (d.contains("grid_cols"))
    m.grid_cols = CastArg<int64_t>(d["grid_cols"], "meta['grid_cols']");
  if (d.contains("grid_rows"))
    m.grid_rows = CastArg<int64_t>(d["grid_rows"], "meta['grid_rows']");
  if (d.contains("extra")) m.extra_json = ToJsonText(d["extra"]);
  // frame_count and artis_version are written from the data and the library.
  return m;
}

}  // namespace

void BindFeatureFiles(py::module_& m) {
  m.def(
      "load_features",
      [](const std::string& path) {
        io::FeatureFileMeta meta;
        Descriptors d;
        {
          py::gil_scoped_release release;
          d = io::ReadFeatureFile(path, &meta);
        }
        return py::make_tuple(ToNumpy(d), FeatureMetaToDict(meta));
      },
      py::arg("path"),
      "Reads an HDF5 feature file: (features n x d float32, meta dict with "
      "method, options (dict), source, frame_count, fps, frame_width, "
      "frame_height, grid_cols, grid_rows, artis_version, extra (dict)). "
      "Raises artis.IoError naming the file when it is malformed.");
  m.def(
      "save_features",
      [](const std::string& path,
         const py::array& features,
         const py::dict& meta) {
        const Descriptors d = ToDescriptors(features, "features");
        const io::FeatureFileMeta m = FeatureMetaFromDict(meta);
        py::gil_scoped_release release;
        io::WriteFeatureFile(path, d, m);
      },
      py::arg("path"),
      py::arg("features"),
      py::arg("meta") = py::dict(),
      "Writes features (n x d float32/float64) and meta (keys as load_features "
      "gives; options/extra as dict or JSON text; frame_count and "
      "artis_version are set by the library) to an HDF5 file, atomically.");
}

}  // namespace artis::python
