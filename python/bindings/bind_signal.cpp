// Signal processing (signal/filter.hpp): the Butterworth design, zero-lag filtering and differentiation of
// sampled marker data (GIL released around the pure C++ work on arrays the caller keeps alive).
#include "manikin/signal/filter.hpp"
#include "pybind.hpp"

namespace manikin::python {

void bind_signal(py::module_& m) {
  using namespace manikin::signal;
  m.def(
      "butterworth_lowpass",
      [](int order, double cutoff_hz, double rate_hz) {
        auto f = butterworth_lowpass(order, cutoff_hz, rate_hz);
        return py::make_tuple(f.b, f.a);
      },
      py::arg("order"), py::arg("cutoff_hz"), py::arg("sample_rate_hz"));
  m.def(
      "filtfilt",
      [](Eigen::VectorXd b, Eigen::VectorXd a, Eigen::Ref<const RowMatrixXd> x) {
        return filtfilt(FilterCoefficients{std::move(b), std::move(a)}, x);
      },
      py::arg("b"), py::arg("a"), py::arg("x"), py::call_guard<py::gil_scoped_release>());
  m.attr("min_normalized_cutoff") = min_normalized_cutoff;
  m.def("butterworth_lowpass_sections", &butterworth_lowpass_sections, py::arg("order"), py::arg("cutoff_hz"),
        py::arg("sample_rate_hz"));
  m.def(
      "sosfiltfilt",
      [](const SecondOrderSections& sos, Eigen::Ref<const RowMatrixXd> x) { return sosfiltfilt(sos, x); },
      py::arg("sections"), py::arg("x"), py::call_guard<py::gil_scoped_release>());
  m.def("differentiate", &differentiate, py::arg("x"), py::arg("dt"), py::arg("derivative"),
        py::call_guard<py::gil_scoped_release>());
}

}  // namespace manikin::python
