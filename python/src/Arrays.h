#pragma once
// NumPy arrays in and out of the bindings: float64, C order, shapes checked with a ValueError that
// names the argument.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace emusim::python {

using DoubleArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// A 1-D array as a vector; ValueError naming `name` for any other shape.
std::vector<double> vectorOf(const DoubleArray& a, const std::string& name);
// A 2-D array (rows x columns) as its columns; ValueError naming `name` unless it has `rows` rows
// and `columns` columns.
std::vector<std::vector<double>> columnsOf(const DoubleArray& a, const std::string& name, std::size_t rows,
                                           std::size_t columns);

DoubleArray arrayOf(const std::vector<double>& v);
// [row][column] -> (rows, columns); an empty table is (0, 0).
DoubleArray arrayOf(const std::vector<std::vector<double>>& table);
// [frame][3 * point + axis] -> (frames, points, 3).
DoubleArray pointsArrayOf(const std::vector<std::vector<double>>& table, std::size_t points);

}  // namespace emusim::python
