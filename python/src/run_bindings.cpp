// What a run directory holds, for boidloop.load_run: the names of its files (from io::RunFiles,
// the one place that spells them), its final state, and its trajectory read frame by frame.

#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "bindings.hpp"
#include "io/gsd.hpp"
#include "io/run_files.hpp"
#include "io/state_csv.hpp"

namespace boidloop::python {

namespace {

py::dict run_file_names() {
  using io::RunFiles;
  py::dict d;
  d["config"] = std::string(RunFiles::kConfig);
  d["summary"] = std::string(RunFiles::kSummary);
  d["timeseries"] = std::string(RunFiles::kTimeseries);
  d["modes"] = std::string(RunFiles::kModes);
  d["trajectory"] = std::string(RunFiles::kTrajectory);
  d["final_state"] = std::string(RunFiles::kFinalState);
  d["checkpoint"] = std::string(RunFiles::kCheckpoint);
  d["final_png"] = std::string(RunFiles::kFinalPng);
  return d;
}

}  // namespace

void bind_runs(py::module_& m) {
  m.def("run_file_names", &run_file_names,
        "The files of a run directory by role: config, summary, timeseries, trajectory, "
        "final_state, checkpoint, final_png.");
  m.def(
      "read_state_csv", [](const std::string& path) { return io::read_state_csv(path); },
      py::arg("path"),
      "A State from a state CSV (final_state.csv, or a file for --init); FormatError naming the "
      "file and line.");
  py::class_<io::GsdReader, std::shared_ptr<io::GsdReader>> traj(
      m, "Trajectory",
      "A trajectory.gsd read lazily: len() complete frames, t[k] the time of frame k (t_R), and "
      "trajectory[k] (negative from the end) the State of frame k, exact where the file holds "
      "the float64 chunks.");
  traj.def(py::init<const std::string&>(), py::arg("path"));
  traj.def("__len__", [](const io::GsdReader& r) { return r.n_frames(); });
  traj.def(
      "__getitem__",
      [](const io::GsdReader& r, std::int64_t k) {
        if (k >= r.n_frames() || k < -r.n_frames())
          throw py::index_error("frame " + std::to_string(k) + " of " +
                                std::to_string(r.n_frames()));
        return r.read_frame(k).state;
      },
      py::arg("frame"));
  traj.def(
      "time", [](const io::GsdReader& r, std::int64_t k) { return r.read_frame(k).time; },
      py::arg("frame"), "The time of frame k, in t_R.");
  traj.def_property_readonly("path", &io::GsdReader::path);
  traj.def("__repr__", [](const io::GsdReader& r) {
    return "Trajectory('" + r.path() + "', " + std::to_string(r.n_frames()) + " frames)";
  });
  refuse_pickle(traj, "open the file again with boidloop.Trajectory(path)");
}

}  // namespace boidloop::python
