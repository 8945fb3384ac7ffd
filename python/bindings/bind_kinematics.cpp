#include "manikin/kinematics/markers.hpp"
#include "manikin/kinematics/planar_tree.hpp"
#include "manikin/kinematics/trajectory.hpp"
#include "pybind.hpp"

namespace manikin::python {
namespace {

using kinematics::RowMatrixXd;
using ConstRef = Eigen::Ref<const RowMatrixXd>;

py::dict to_dict(kinematics::TrajectoryKinematics&& k) {
  py::dict d;
  auto put = [&](const char* name, RowMatrixXd& m) {
    if (m.rows() != 0 || m.cols() != 0) d[name] = py::cast(std::move(m));
  };
  put("proximal", k.proximal);
  put("distal", k.distal);
  put("com", k.com);
  put("com_total", k.com_total);
  put("proximal_velocity", k.proximal_velocity);
  put("distal_velocity", k.distal_velocity);
  put("com_velocity", k.com_velocity);
  put("com_total_velocity", k.com_total_velocity);
  put("proximal_acceleration", k.proximal_acceleration);
  put("distal_acceleration", k.distal_acceleration);
  put("com_acceleration", k.com_acceleration);
  put("com_total_acceleration", k.com_total_acceleration);
  return d;
}

}  // namespace

void bind_kinematics(py::module_& m) {
  using kinematics::PlanarTree;
  py::class_<PlanarTree>(m, "PlanarTree")
      .def(py::init<std::vector<body::Segment>, std::vector<int>, const Eigen::Vector2d&,
                    std::vector<double>>(),
           py::arg("segments"), py::arg("parents"), py::arg("base"), py::arg("attach"))
      .def_property_readonly("size", &PlanarTree::size)
      .def_property_readonly("is_chain", &PlanarTree::is_chain)
      .def_property_readonly("total_mass", &PlanarTree::total_mass)
      .def("index", &PlanarTree::index)
      .def("path", &PlanarTree::path);

  // The trajectory functions release the GIL while they compute: they touch only the model (immutable),
  // their own outputs, and the input buffers, which the Ref casters have either copied or referenced from
  // arrays that the calling frame keeps alive until the call returns. They call no Python API.
  // level 0: positions; 1: and velocities (omega, base_velocity used); 2: and accelerations. Unused
  // arguments and a fixed base are passed as empty arrays by the Python layer.
  m.def(
      "trajectory_kinematics",
      [](const PlanarTree& tree, ConstRef theta, ConstRef omega, ConstRef alpha, ConstRef base_velocity,
         ConstRef base_acceleration, int level) {
        kinematics::TrajectoryKinematics k;
        {
          py::gil_scoped_release release;
          if (level == 0)
            k = kinematics::trajectory_kinematics(tree, theta);
          else if (level == 1)
            k = kinematics::trajectory_kinematics(tree, theta, omega, base_velocity);
          else
            k = kinematics::trajectory_kinematics(tree, theta, omega, alpha, base_velocity,
                                                  base_acceleration);
        }
        return to_dict(std::move(k));
      },
      py::arg("tree"), py::arg("theta"), py::arg("omega"), py::arg("alpha"), py::arg("base_velocity"),
      py::arg("base_acceleration"), py::arg("level"));
  m.def("trajectory_point_jacobian", &kinematics::trajectory_point_jacobian, py::arg("tree"),
        py::arg("theta"), py::arg("segment"), py::arg("fraction"), py::call_guard<py::gil_scoped_release>());
  m.def("trajectory_com_jacobian", &kinematics::trajectory_com_jacobian, py::arg("tree"), py::arg("theta"),
        py::call_guard<py::gil_scoped_release>());
  // markers → a chain's angles and lengths (kinematics/markers.hpp)
  m.def(
      "chain_from_joints",
      [](Eigen::Ref<const RowMatrixXd> joints) {
        auto c = kinematics::chain_from_joints(joints);
        return py::make_tuple(std::move(c.theta), std::move(c.length));
      },
      py::arg("joints"));
}

}  // namespace manikin::python
