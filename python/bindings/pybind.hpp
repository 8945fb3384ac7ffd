#pragma once
// The one header through which the bindings include pybind11 (and its Eigen/STL casters), so that every
// translation unit sees the same casters and options.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "manikin/core/error.hpp"
#include "manikin/core/interrupt.hpp"

namespace py = pybind11;

namespace manikin::python {

/// A Python callable that native code may copy and destroy on any thread: the copies share one owning
/// reference through a std::shared_ptr (an atomic count, no Python API), and the last copy to go releases
/// the callable with the GIL taken. Calling it needs the GIL (the callers take it first).
class SharedCallable {
 public:
  explicit SharedCallable(py::function fn)
      : fn_(new py::function(std::move(fn)), [](py::function* f) {
          py::gil_scoped_acquire gil;
          delete f;
        }) {}
  template <typename... Args>
  py::object operator()(Args&&... args) const {
    return (*fn_)(std::forward<Args>(args)...);
  }

 private:
  std::shared_ptr<py::function> fn_;
};

/// Ctrl-C for long native calls: polls Python's signal handlers (with the GIL, on the calling thread,
/// every 50 ms) for manikin::InterruptScope; a KeyboardInterrupt is cleared here and raised again by the
/// exception translator of manikin::Interrupted once the native call has unwound.
inline bool poll_python_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() == 0) return false;
  PyErr_Clear();
  return true;
}

/// Runs fn() with the GIL released and Ctrl-C polled. Safe only for fn that touches Python objects solely
/// through code that takes the GIL itself (SharedCallable's callers, the poll).
template <typename F>
auto without_gil(F&& fn) {
  InterruptScope scope(&poll_python_signals);
  py::gil_scoped_release release;
  return fn();
}

template <class T>
constexpr bool is_eigen = std::is_base_of_v<Eigen::EigenBase<T>, T>;

/// A read-only NumPy view of an Eigen vector or column-major matrix member of an object held by `owner`
/// (the view keeps the owner alive): no copy. A matrix has Eigen's shape (rows, cols); `transposed`
/// presents it as (cols, rows), the same memory (the posture's 2 × n points as n rows of (x, y)).
template <class M>
py::array readonly_view(const M& m, py::handle owner, bool transposed = false) {
  using Scalar = typename M::Scalar;
  const auto size = static_cast<py::ssize_t>(sizeof(Scalar));
  const auto rows = static_cast<py::ssize_t>(m.rows()), cols = static_cast<py::ssize_t>(m.cols());
  std::vector<py::ssize_t> shape, strides;
  if constexpr (M::ColsAtCompileTime == 1) {
    shape = {rows};
    strides = {size};
  } else if (transposed) {
    shape = {cols, rows};
    strides = {rows * size, size};
  } else {
    shape = {rows, cols};
    strides = {size, rows * size};
  }
  py::array a(py::dtype::of<Scalar>(), shape, strides, m.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A 1-D float array of `expected` finite entries from what a Python callback returned (GIL held);
/// InvalidArgument (ValueError) naming `what` otherwise.
Eigen::VectorXd callback_vector(const py::handle& value, Eigen::Index expected, const std::string& what);
/// Likewise a rows × cols matrix.
Eigen::MatrixXd callback_matrix(const py::handle& value, Eigen::Index rows, Eigen::Index cols,
                                const std::string& what);
/// A finite float from a callback's return value.
double callback_number(const py::handle& value, const std::string& what);

void bind_errors(py::module_& m);
void bind_body(py::module_& m);
void bind_kinematics(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_worker(py::module_& m);
void bind_posture(py::module_& m);
void bind_reach(py::module_& m);
void bind_ergonomics(py::module_& m);
void bind_signal(py::module_& m);
}  // namespace manikin::python
