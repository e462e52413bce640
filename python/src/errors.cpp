// Bad input as a Python exception: panelsim.InputError (a ValueError) carrying the library's
// located one-line message, "worlds/x.yaml:12: panel.valve.friction: must be >= 0".
#include "bindings.hpp"
#include "core/error.hpp"

namespace panelsim::python {

void bindErrors(pybind11::module_& m) {
  static pybind11::exception<core::InputError> inputError(m, "InputError", PyExc_ValueError);
  inputError.doc() = "Bad input (a world, study or trajectory): the message is located, file:line: key.path: reason.";
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      PyErr_SetString(inputError.ptr(), e.what());
    }
  });
}

}  // namespace panelsim::python
