#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace covnav::python {

namespace py = pybind11;

/// A C-contiguous float64 array read through the buffer protocol.
using DoubleArray = py::array_t<double, py::array::c_style>;

/// `value` as a C-contiguous float64 array: the same object, no copy, when it already is one;
/// integer arrays and nested sequences of numbers are converted. Throws py::value_error naming
/// `what` for anything else (strings, objects, complex numbers, ragged lists).
DoubleArray toDoubleArray(const py::handle& value, const std::string& what);

/// Checks the array's shape against `shape` (-1: any extent), and that every entry is finite.
/// Throws py::value_error naming `what` and the expected shape (`shape_text`, e.g. "(N, 4)").
void requireShape(const DoubleArray& array, const std::vector<py::ssize_t>& shape,
                  const std::string& what, const std::string& shape_text);
void requireFinite(const DoubleArray& array, const std::string& what);

/// toDoubleArray + requireShape + requireFinite.
DoubleArray finiteArray(const py::handle& value, const std::vector<py::ssize_t>& shape,
                        const std::string& what, const std::string& shape_text);

/// A finite 2-vector from a sequence of two numbers (metres, world frame).
Eigen::Vector2d toPoint(const py::handle& value, const std::string& what);

/// A finite number; py::value_error naming `what` otherwise.
double toFiniteNumber(const py::handle& value, const std::string& what);

/// A new float64 array of the given shape, owned by Python.
DoubleArray newArray(const std::vector<py::ssize_t>& shape);

}  // namespace covnav::python
