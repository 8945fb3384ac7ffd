#include "manikin/core/error.hpp"
#include "pybind.hpp"

namespace manikin::python {

void bind_errors(py::module_& m) {
  // Translators are tried newest first: InvalidArgument (and ParseError, derived from it) become
  // manikin.InvalidArgumentError, a ValueError; any other manikin::Error becomes manikin.ManikinError.
  py::register_exception<Error>(m, "ManikinError", PyExc_RuntimeError);
  py::register_exception<InvalidArgument>(m, "InvalidArgumentError", PyExc_ValueError);
}

}  // namespace manikin::python
