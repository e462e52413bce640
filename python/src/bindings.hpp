#pragma once
// The Python module's parts, one file each: errors, worlds, runs, steppable trials, studies and trajectory checks.
// They call the library only through world_handle.hpp and trial_api.hpp, so that a change of the
// library's layout (the trial runner's layer) touches those two files alone.
#include <pybind11/pybind11.h>

namespace panelsim::python {

void bindErrors(pybind11::module_& m);
void bindWorld(pybind11::module_& m);
void bindRun(pybind11::module_& m);
void bindTrial(pybind11::module_& m);
void bindStudy(pybind11::module_& m);
void bindCheck(pybind11::module_& m);

}  // namespace panelsim::python
