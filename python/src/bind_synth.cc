#include "artis/synth/synthetic_task.h"
#include "artis/synth/task_spec.h"
#include "bindings.h"

namespace artis::python {
namespace {

synth::SyntheticTaskOptions MakeOptions(const std::string& task,
                                        int runs,
                                        const std::pair<int, int>& size,
                                        uint32_t seed,
                                        double fps,
                                        int persons,
                                        int min_step_frames,
                                        int max_step_frames,
                                        int min_gap_frames,
                                        int max_gap_frames,
                                        double noise,
                                        const std::string& codec) {
  synth::SyntheticTaskOptions o;
  o.task = task;
  o.runs = runs;
  o.width = size.first;
  o.height = size.second;
  o.seed = seed;
  o.fps = fps;
  o.persons = persons;
  o.min_step_frames = min_step_frames;
  o.max_step_frames = max_step_frames;
  o.min_gap_frames = min_gap_frames;
  o.max_gap_frames = max_gap_frames;
  o.noise = noise;
  o.codec = codec;
  ThrowIfInvalid(o, "SyntheticTaskOptions");
  return o;
}

py::list Segments(const io::RunLabels& labels) {
  py::list out;
  for (const auto& s : labels.segments)
    out.append(py::make_tuple(s.action, s.start, s.end));
  return out;
}

py::dict DatasetToDict(const synth::SyntheticDataset& ds) {
  py::list run_list;
  for (const auto& r : ds.runs) {
    py::dict d;
    d["name"] = r.name;
    d["video"] = r.video;
    d["labels_path"] = r.labels_path;
    d["align_path"] = r.align_path;
    d["num_frames"] = r.num_frames;
    d["macro_order"] = r.macro_order;
    d["person"] = r.person_id;
    d["labels"] = Segments(r.labels);
    py::array_t<int32_t> a(
        std::vector<py::ssize_t>{static_cast<py::ssize_t>(r.alignment.size())});
    auto view = a.mutable_unchecked<1>();
    for (size_t f = 0; f < r.alignment.size(); ++f)
      view(static_cast<py::ssize_t>(f)) = r.alignment[f];
    d["alignment"] = a;
    run_list.append(d);
  }
  py::dict out;
  out["dir"] = ds.dir;
  out["actions"] = ds.actions;
  out["runs"] = run_list;
  return out;
}

}  // namespace

void BindSynth(py::module_& m) {
  const synth::SyntheticTaskOptions d;
  m.def("synthetic_tasks",
        &synth::SyntheticTaskNames,
        "Names of the built-in synthetic tasks (modelled on the paper's Table "
        "I).");

  m.def(
      "synthetic_task_actions",
      [](const std::string& task) {
        return synth::GetTaskSpec(task).ActionNames();
      },
      py::arg("task"),
      "Action names of a synthetic task in reference order.");

  using O = synth::SyntheticTaskOptions;
  py::class_<O>(m,
                "SyntheticTaskOptions",
                "Options of the synthetic task generator (all fields).")
      .def(py::init<>())
      .def_readwrite(
          "task", &O::task, "Built-in task name (synthetic_tasks()).")
      .def_readwrite(
          "runs", &O::runs, "Number of runs; run00 is the reference.")
      .def_readwrite("width", &O::width, "Frame width (even, <= 1920).")
      .def_readwrite("height", &O::height, "Frame height (even, <= 1080).")
      .def_readwrite("fps", &O::fps, "Frames per second.")
      .def_readwrite("seed", &O::seed, "Seed of every random choice.")
      .def_readwrite("persons",
                     &O::persons,
                     "Distinct persons; run i by person i % persons.")
      .def_readwrite("min_step_frames",
                     &O::min_step_frames,
                     "Shortest nominal step (frames).")
      .def_readwrite("max_step_frames",
                     &O::max_step_frames,
                     "Longest nominal step (frames).")
      .def_readwrite(
          "min_gap_frames", &O::min_gap_frames, "Shortest unlabelled idle gap.")
      .def_readwrite(
          "max_gap_frames", &O::max_gap_frames, "Longest unlabelled idle gap.")
      .def_readwrite("min_speed", &O::min_speed, "Slowest person speed factor.")
      .def_readwrite("max_speed", &O::max_speed, "Fastest person speed factor.")
      .def_readwrite("duration_jitter",
                     &O::duration_jitter,
                     "Per-step duration variation (+-).")
      .def_readwrite(
          "time_warp", &O::time_warp, "Largest per-step time warp (< 0.9).")
      .def_readwrite("tremor", &O::tremor, "Largest hand tremor (bench units).")
      .def_readwrite("camera_offset",
                     &O::camera_offset,
                     "Largest camera offset (bench units).")
      .def_readwrite(
          "shoulder_offset", &O::shoulder_offset, "Largest shoulder offset.")
      .def_readwrite("lighting", &O::lighting, "Largest lighting change.")
      .def_readwrite(
          "noise", &O::noise, "Largest sensor noise std (grey levels).")
      .def_readwrite("random_orders",
                     &O::random_orders,
                     "Random macro orders for runs > 0.")
      .def_readwrite("codec", &O::codec, "FourCC: mp4v (.mp4) or MJPG (.avi).")
      .def_readwrite("verify",
                     &O::verify,
                     "Read written videos back and check frame counts.")
      .def(
          "check",
          [](const O& o) {
            std::string why;
            const bool ok = o.Check(&why);
            return py::make_tuple(ok, why);
          },
          "(ok, message) of the option checks.")
      .def("__repr__", [](const O& o) {
        return "SyntheticTaskOptions(task='" + o.task +
               "', runs=" + std::to_string(o.runs) + ", size=(" +
               std::to_string(o.width) + ", " + std::to_string(o.height) +
               "), seed=" + std::to_string(o.seed) +
               ", persons=" + std::to_string(o.persons) + ", step_frames=[" +
               std::to_string(o.min_step_frames) + ", " +
               std::to_string(o.max_step_frames) + "], codec='" + o.codec +
               "')";
      });

  m.def(
      "generate_task",
      [](const O& o, const std::string& out_dir, bool progress) {
        synth::SyntheticDataset ds;
        {
          py::gil_scoped_release release;
          ds = synth::GenerateTaskDataset(o, out_dir, progress);
        }
        return DatasetToDict(ds);
      },
      py::arg("options"),
      py::arg("out_dir"),
      py::arg("progress") = false,
      "generate_task(options: SyntheticTaskOptions, out_dir, progress=False): "
      "as below, "
      "with every option available.");

  m.def(
      "generate_task",
      [](const std::string& task,
         int runs,
         const std::pair<int, int>& size,
         uint32_t seed,
         const std::string& out_dir,
         double fps,
         int persons,
         int min_step_frames,
         int max_step_frames,
         int min_gap_frames,
         int max_gap_frames,
         double noise,
         const std::string& codec,
         bool progress) {
        const auto o = MakeOptions(task,
                                   runs,
                                   size,
                                   seed,
                                   fps,
                                   persons,
                                   min_step_frames,
                                   max_step_frames,
                                   min_gap_frames,
                                   max_gap_frames,
                                   noise,
                                   codec);
        synth::SyntheticDataset ds;
        {
          py::gil_scoped_release release;
          ds = synth::GenerateTaskDataset(o, out_dir, progress);
        }
        return DatasetToDict(ds);
      },
      py::arg("task") = d.task,
      py::arg("runs") = d.runs,
      py::arg("size") = std::make_pair(d.width, d.height),
      py::arg("seed") = d.seed,
      py::arg("out_dir") = "synthetic",
      py::arg("fps") = d.fps,
      py::arg("persons") = d.persons,
      py::arg("min_step_frames") = d.min_step_frames,
      py::arg("max_step_frames") = d.max_step_frames,
      py::arg("min_gap_frames") = d.min_gap_frames,
      py::arg("max_gap_frames") = d.max_gap_frames,
      py::arg("noise") = d.noise,
      py::arg("codec") = d.codec,
      py::arg("progress") = false,
      "Renders a synthetic task dataset into <out_dir>/<task>/ (videos, label "
      "CSVs, "
      "actions.txt, <run>.align.csv ground-truth alignment to run00, "
      "synth.json).\n"
      "Returns {'dir', 'actions', 'runs': [{'name', 'video', 'labels_path', "
      "'align_path', "
      "'num_frames', 'macro_order', 'person', 'labels': [(action, start, "
      "end)], "
      "'alignment': int array (ref frame per frame, -1 idle)}]}.");

  m.def(
      "render_synthetic_frames",
      [d](const std::string& task,
          int run,
          const std::vector<int>& frames,
          const std::pair<int, int>& size,
          uint32_t seed,
          int persons,
          int min_step_frames,
          int max_step_frames,
          double noise) {
        const auto o = MakeOptions(task,
                                   run + 1,
                                   size,
                                   seed,
                                   d.fps,
                                   persons,
                                   min_step_frames,
                                   max_step_frames,
                                   d.min_gap_frames,
                                   d.max_gap_frames,
                                   noise,
                                   d.codec);
        synth::SyntheticTaskRenderer renderer(o, run);
        py::list out;
        cv::Mat frame;
        for (int f : frames) {
          {
            py::gil_scoped_release release;
            renderer.RenderFrame(f, &frame);
          }
          out.append(MatToNumpy(frame));
        }
        return out;
      },
      py::arg("task"),
      py::arg("run"),
      py::arg("frames"),
      py::arg("size") = std::make_pair(d.width, d.height),
      py::arg("seed") = d.seed,
      py::arg("persons") = d.persons,
      py::arg("min_step_frames") = d.min_step_frames,
      py::arg("max_step_frames") = d.max_step_frames,
      py::arg("noise") = d.noise,
      "Renders frames of one synthetic run without encoding (BGR uint8 "
      "arrays), "
      "bit-identical to what generate_task encodes with the same arguments.");
}

}  // namespace artis::python
