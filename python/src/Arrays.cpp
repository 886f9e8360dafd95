#include "Arrays.h"

#include <cstring>

namespace py = pybind11;

namespace emusim::python {

std::vector<double> vectorOf(const DoubleArray& a, const std::string& name) {
  if (a.ndim() != 1) throw py::value_error(name + " must be a 1-D array, got " + std::to_string(a.ndim()) + " dimensions");
  return std::vector<double>(a.data(), a.data() + a.shape(0));
}

std::vector<std::vector<double>> columnsOf(const DoubleArray& a, const std::string& name, std::size_t rows,
                                           std::size_t columns) {
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != rows || static_cast<std::size_t>(a.shape(1)) != columns)
  {
    std::string shape;
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    throw py::value_error(name + " must have the shape (" + std::to_string(rows) + ", " + std::to_string(columns) +
                          ") (frames, coordinates), got (" + shape + (a.ndim() == 1 ? ",)" : ")"));
  }
  std::vector<std::vector<double>> out(columns, std::vector<double>(rows));
  const double* d = a.data();
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c) out[c][r] = d[r * columns + c];
  return out;
}

DoubleArray arrayOf(const std::vector<double>& v) {
  DoubleArray a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

DoubleArray arrayOf(const std::vector<std::vector<double>>& table) {
  const std::size_t rows = table.size(), columns = rows ? table.front().size() : 0;
  DoubleArray a({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)});
  double* d = a.mutable_data();
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c) d[r * columns + c] = table[r][c];
  return a;
}

DoubleArray pointsArrayOf(const std::vector<std::vector<double>>& table, std::size_t points) {
  DoubleArray a({static_cast<py::ssize_t>(table.size()), static_cast<py::ssize_t>(points), py::ssize_t(3)});
  double* d = a.mutable_data();
  for (std::size_t f = 0; f < table.size(); ++f)
    for (std::size_t k = 0; k < 3 * points; ++k) d[f * 3 * points + k] = table[f][k];
  return a;
}

}  // namespace emusim::python
