// manikin._core: the compiled core of the manikin Python package. Private: use the manikin package.
#include "manikin/core/math.hpp"
#include "manikin/core/parallel.hpp"
#include "manikin/version.hpp"
#include "pybind.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "manikin's native core (private; use the manikin package)";
  m.attr("__version__") = manikin::version_string;       // the project version (CMakeLists.txt)
  m.attr("max_threads") = manikin::max_threads;          // core/parallel.hpp
  m.attr("default_gravity") = manikin::default_gravity;  // core/math.hpp, m/s²
  manikin::python::bind_errors(m);
  manikin::python::bind_body(m);
  manikin::python::bind_kinematics(m);
  manikin::python::bind_signal(m);
  manikin::python::bind_dynamics(m);
  manikin::python::bind_worker(m);  // the layers in order: each binds what the next ones' signatures name
  manikin::python::bind_ergonomics(m);
  manikin::python::bind_posture(m);
  manikin::python::bind_reach(m);
}
