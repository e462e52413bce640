// panelsim._study, which panelsim.study (python/panelsim/__init__.py) wraps: a Monte Carlo study
// run as `panelsim study` runs it, every trial in a process of its own.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "trial_api.hpp"

namespace py = pybind11;

namespace panelsim::python {

void bindStudy(py::module_& m) {
  m.def("_study",
        [](const std::filesystem::path& file, int trials, int threads, const std::filesystem::path& out, bool progress) {
          StudyRows rows;
          {
            // The trials fork; no Python runs in them.
            py::gil_scoped_release release;
            rows = runStudy(file, trials, threads, out, progress);
          }
          return py::make_tuple(rows.columns, rows.rows);
        },
        py::arg("path"), py::arg("trials"), py::arg("threads"), py::arg("out"), py::arg("progress"),
        "Runs a study into `out` (trials.csv, study.json); returns (columns, rows) as trials.csv writes them. Use panelsim.study.");
}

}  // namespace panelsim::python
