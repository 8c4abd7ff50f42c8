#include "arrays.h"

#include <cmath>
#include <sstream>

namespace covnav::python {

namespace {

std::string shapeText(const py::array& array) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) os << (i ? ", " : "") << array.shape(i);
  os << (array.ndim() == 1 ? ",)" : ")");
  return os.str();
}

}  // namespace

DoubleArray toDoubleArray(const py::handle& value, const std::string& what) {
  if (value.is_none()) throw py::value_error(what + ": expected an array of numbers, got None");
  py::array array = py::array::ensure(value);
  if (!array) {
    throw py::value_error(what + ": expected an array of numbers, got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))) +
                          " that is not one (a ragged list?)");
  }
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::value_error(what + ": expected real numbers (float64), got dtype " +
                          std::string(py::str(array.dtype())));
  }
  return DoubleArray::ensure(array);  // no copy for a C-contiguous float64 array
}

void requireShape(const DoubleArray& array, const std::vector<py::ssize_t>& shape,
                  const std::string& what, const std::string& shape_text) {
  bool ok = array.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t i = 0; ok && i < shape.size(); ++i) {
    ok = shape[i] < 0 || array.shape(static_cast<py::ssize_t>(i)) == shape[i];
  }
  if (!ok) {
    throw py::value_error(what + ": expected shape " + shape_text + ", got " + shapeText(array));
  }
}

void requireFinite(const DoubleArray& array, const std::string& what) {
  const double* data = array.data();
  for (py::ssize_t i = 0; i < array.size(); ++i) {
    if (!std::isfinite(data[i])) {
      std::ostringstream os;
      os << what << ": entry " << i << " (flat index) is " << data[i]
         << "; every value must be finite";
      throw py::value_error(os.str());
    }
  }
}

DoubleArray finiteArray(const py::handle& value, const std::vector<py::ssize_t>& shape,
                        const std::string& what, const std::string& shape_text) {
  DoubleArray array = toDoubleArray(value, what);
  requireShape(array, shape, what, shape_text);
  requireFinite(array, what);
  return array;
}

Eigen::Vector2d toPoint(const py::handle& value, const std::string& what) {
  const DoubleArray a = finiteArray(value, {2}, what, "(2,): x, y in m");
  return {a.data()[0], a.data()[1]};
}

double toFiniteNumber(const py::handle& value, const std::string& what) {
  double x = 0.0;
  try {
    x = value.cast<double>();
  } catch (const py::cast_error&) {
    throw py::value_error(what + ": expected a number, got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  if (!std::isfinite(x)) {
    throw py::value_error(what + ": expected a finite number, got " + std::to_string(x));
  }
  return x;
}

DoubleArray newArray(const std::vector<py::ssize_t>& shape) { return DoubleArray(shape); }

}  // namespace covnav::python
