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
          py::array_t<int32_t> a(std::vector<py::ssize_t>{
              static_cast<py::ssize_t>(r.alignment.size())});
          auto view = a.mutable_unchecked<1>();
          for (size_t f = 0; f < r.alignment.size(); ++f) {
            view(static_cast<py::ssize_t>(f)) = r.alignment[f];
          }
          d["alignment"] = a;
          run_list.append(d);
        }
        py::dict out;
        out["dir"] = ds.dir;
        out["actions"] = ds.actions;
        out["runs"] = run_list;
        return out;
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
