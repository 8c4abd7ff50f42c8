// The Python module covnav._covnav (docs/python.md); covnav/__init__.py re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "covnav/core/error.h"

PYBIND11_MODULE(_covnav, m) {
  namespace py = pybind11;
  m.doc() = "covnav: risk-aware robot navigation through crowds (docs/python.md)";
  // covnav::Error (invalid input, a broken contract) is a ValueError with the C++ message.
  py::register_exception<covnav::Error>(m, "Error", PyExc_ValueError);
  covnav::python::bindPrediction(m);
  covnav::python::bindPlanner(m);
  covnav::python::bindNavigation(m);
}
