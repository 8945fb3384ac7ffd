#include <cmath>

#include "manikin/core/check.hpp"
#include "manikin/core/error.hpp"
#include "pybind.hpp"

namespace manikin::python {

void bind_errors(py::module_& m) {
  // Translators are tried newest first: InvalidArgument (and ParseError, derived from it) become
  // manikin.InvalidArgumentError, a ValueError; any other manikin::Error becomes manikin.ManikinError.
  py::register_exception<Error>(m, "ManikinError", PyExc_RuntimeError);
  py::register_exception<InvalidArgument>(m, "InvalidArgumentError", PyExc_ValueError);
  // Tried first (newest): Ctrl-C seen by a long native call (core/interrupt.hpp) is a KeyboardInterrupt.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

namespace {
std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

py::array_t<double> as_float_array(const py::handle& value, const std::string& what) {
  auto a = py::array_t < double, py::array::c_style | py::array::forcecast > ::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw InvalidArgument(what + " is " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                          "; expected an array of real numbers");
  }
  return a;
}

void check_entries(const double* data, py::ssize_t n, const std::string& what) {
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i]))
      throw InvalidArgument(what + " has " + format_number(data[i]) + " at entry " + std::to_string(i) +
                            "; every entry must be finite");
}
}  // namespace

Eigen::VectorXd callback_vector(const py::handle& value, Eigen::Index expected, const std::string& what) {
  const auto a = as_float_array(value, what);
  if (a.ndim() != 1 || a.shape(0) != expected)
    throw InvalidArgument(what + " has shape " + shape_of(a) + "; expected (" + std::to_string(expected) +
                          ",)");
  check_entries(a.data(), a.size(), what);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), expected);
}

Eigen::MatrixXd callback_matrix(const py::handle& value, Eigen::Index rows, Eigen::Index cols,
                                const std::string& what) {
  const auto a = as_float_array(value, what);
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols)
    throw InvalidArgument(what + " has shape " + shape_of(a) + "; expected (" + std::to_string(rows) + ", " +
                          std::to_string(cols) + ")");
  check_entries(a.data(), a.size(), what);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(a.data(),
                                                                                                  rows, cols);
}

double callback_number(const py::handle& value, const std::string& what) {
  double v = 0.0;
  try {
    v = py::cast<double>(value);
  } catch (const py::cast_error&) {
    throw InvalidArgument(what + " is " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                          "; expected a real number");
  }
  if (!std::isfinite(v)) throw InvalidArgument(what + " is " + format_number(v) + "; it must be finite");
  return v;
}

}  // namespace manikin::python
