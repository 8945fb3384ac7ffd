// Reach prediction (Jung & Lim): the body and model, options, kinematics and the reach calls (GIL
// released around the pure C++ work).
#include "manikin/reach/predict_reach.hpp"
#include "pybind.hpp"
#include "result_fields.hpp"

namespace manikin::python {

using namespace manikin::reach;

void bind_reach(py::module_& m) {
  m.attr("reach_joint_names") =
      std::vector<std::string>(reach_joint_names().begin(), reach_joint_names().end());
  m.attr("reach_point_names") =
      std::vector<std::string>(reach_point_names().begin(), reach_point_names().end());
  // The documented bounds (predict_reach.hpp, reach_model.hpp), read by the Python edge's checks.
  py::dict limits;
  limits["steps"] = max_reach_steps;
  limits["max_iterations"] = max_reach_iterations;
  limits["min_envelope_resolution"] = min_envelope_resolution;
  limits["min_link_length"] = min_link_length;
  limits["max_link_length"] = max_link_length;
  limits["max_joint_angle"] = max_reach_joint_angle;
  limits["regression_max_trunk_flexion"] = regression_max_trunk_flexion;
  m.attr("reach_limits") = limits;
  py::enum_<TrunkModel>(m, "TrunkModel")
      .value("two_segment", TrunkModel::two_segment)
      .value("one_segment", TrunkModel::one_segment);
  py::class_<ReachBody>(m, "ReachBody")
      .def(py::init<>())
      .def_readwrite("pelvis", &ReachBody::pelvis)
      .def_readwrite("lumbar_thoracic", &ReachBody::lumbar_thoracic)
      .def_readwrite("clavicle", &ReachBody::clavicle)
      .def_readwrite("upper_arm", &ReachBody::upper_arm)
      .def_readwrite("forearm", &ReachBody::forearm)
      .def_readwrite("hand", &ReachBody::hand)
      .def_readwrite("trunk", &ReachBody::trunk);
  py::class_<ReachModel>(m, "ReachModel")
      .def(py::init<const ReachBody&, TrunkModel>(), py::arg("body"), py::arg("trunk"))
      .def_property_readonly("pelvis_length", &ReachModel::pelvis_length)
      .def_property_readonly("lumbar_thoracic_length", &ReachModel::lumbar_thoracic_length);
  py::class_<JointRanges>(m, "JointRanges")
      .def(py::init<>())
      .def_readwrite("lower", &JointRanges::lower)
      .def_readwrite("upper", &JointRanges::upper)
      .def_readwrite("centre", &JointRanges::centre)
      .def_readwrite("half_range", &JointRanges::half_range)
      .def_readwrite("weight", &JointRanges::weight)
      .def_readwrite("centre_at_start", &JointRanges::centre_at_start);
  m.def("default_joint_ranges", &default_joint_ranges);
  py::class_<ReachOptions>(m, "ReachOptions")
      .def(py::init<>())
      .def_readwrite("steps", &ReachOptions::steps)
      .def_readwrite("tolerance", &ReachOptions::tolerance)
      .def_readwrite("max_iterations", &ReachOptions::max_iterations)
      .def_readwrite("reach_tolerance", &ReachOptions::reach_tolerance)
      .def_readwrite("nullspace_gain", &ReachOptions::nullspace_gain)
      .def_readwrite("max_step", &ReachOptions::max_step)
      .def_readwrite("trunk_relations", &ReachOptions::trunk_relations)
      .def_readwrite("max_trunk_flexion", &ReachOptions::max_trunk_flexion)
      .def_readwrite("motion_weights", &ReachOptions::motion_weights)
      .def_readwrite("ranges", &ReachOptions::ranges);
  m.def("reach_start_posture", &reach_start_posture, py::arg("model"));
  m.def(
      "reach_kinematics",
      [](const ReachModel& model, const ReachVector& theta) {
        ReachKinematics k;
        reach_kinematics(model, theta, k);
        Eigen::Matrix<double, 2, reach_dof> jr;
        const Eigen::Vector4d res = trunk_residuals(model, theta, k, &jr);
        py::dict d;
        d["points"] = Eigen::MatrixXd(k.points.transpose());
        d["hand_jacobian"] = Eigen::MatrixXd(k.hand_jacobian);
        d["sternum_jacobian"] = Eigen::MatrixXd(k.sternum_jacobian);
        d["trunk_residuals"] = res;
        d["trunk_residual_jacobian"] = Eigen::MatrixXd(jr);
        return d;
      },
      py::arg("model"), py::arg("theta"));
  m.def("trunk_relations", &trunk_relations, py::arg("trunk_flexion"), py::arg("trunk_bending"));
  m.def("trunk_angles", &trunk_angles, py::arg("sternum"));
  // The result: the native struct, its fields declared once (for_each_reach_result_field) and bound from that
  // list (arrays as read-only views that keep the result alive).
  py::class_<ReachResult> result(m, "ReachResult",
                                 "The native answer for one reach (manikin.reach.ReachResult wraps it).");
  // its table is manikin.reach.ReachResult.to_dataframe (a row per step), not a one-row native one
  bind_result_fields<false>(result, [](auto&& visit) { for_each_reach_result_field(visit); });
  m.def(
      "predict_reach",
      [](const ReachModel& model, const Eigen::Vector3d& target, const ReachOptions& options) {
        // Safe without the GIL: reads only C++ objects the caller keeps alive; no Python object is touched
        // (but the Ctrl-C poll, which takes the GIL).
        return without_gil([&] { return predict_reach(model, target, options); });
      },
      py::arg("model"), py::arg("target"), py::arg("options"));
  m.def(
      "predict_reaches",
      [](const ReachModel& model, const Eigen::MatrixXd& targets, const ReachOptions& options, int threads) {
        // Safe as above; the threads share the model and options read-only.
        return without_gil([&] { return predict_reaches(model, targets, options, threads); });
      },
      py::arg("model"), py::arg("targets"), py::arg("options"), py::arg("threads"));
  m.def(
      "reach_envelope",
      [](const ReachModel& model, const Eigen::MatrixXd& directions, const ReachOptions& options, int threads,
         double resolution) {
        // Safe as above.
        return without_gil([&] { return reach_envelope(model, directions, options, threads, resolution); });
      },
      py::arg("model"), py::arg("directions"), py::arg("options"), py::arg("threads"), py::arg("resolution"));
}

}  // namespace manikin::python
