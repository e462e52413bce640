// panelsim._panelsim: the compiled half of the `panelsim` package (python/panelsim/__init__.py).
#include "bindings.hpp"

PYBIND11_MODULE(_panelsim, m) {
  m.doc() = "panelsim: a simulated ARM5E arm on a docked Girona 500 opening a valve and plugging a hot-stab connector.";
  panelsim::python::bindErrors(m);
  panelsim::python::bindWorld(m);
  panelsim::python::bindRun(m);
  panelsim::python::bindTrial(m);
  panelsim::python::bindStudy(m);
  panelsim::python::bindCheck(m);
}
