#include "manikin/posture/worker.hpp"
#include "pybind.hpp"

namespace manikin::python {

void bind_posture(py::module_& m) {
  using namespace manikin::posture;
  py::class_<Foot>(m, "Foot")
      .def(py::init<>())
      .def_readwrite("heel_x", &Foot::heel_x)
      .def_readwrite("ball_x", &Foot::ball_x)
      .def_readwrite("sole_y", &Foot::sole_y)
      .def_readwrite("com_x", &Foot::com_x)
      .def_readwrite("com_y", &Foot::com_y)
      .def_readwrite("mass", &Foot::mass);
  py::class_<WorkerModel>(m, "WorkerModel")
      .def(py::init([](body::Segment shank, body::Segment thigh, body::Segment torso, body::Segment upper_arm,
                       body::Segment forearm, body::Segment neck_head, Foot foot, double shoulder_attach,
                       double neck_attach) {
             return WorkerModel(WorkerBody{std::move(shank), std::move(thigh), std::move(torso), std::move(upper_arm),
                                           std::move(forearm), std::move(neck_head), foot, shoulder_attach,
                                           neck_attach});
           }),
           py::arg("shank"), py::arg("thigh"), py::arg("torso"), py::arg("upper_arm"), py::arg("forearm"),
           py::arg("neck_head"), py::arg("foot"), py::arg("shoulder_attach"), py::arg("neck_attach"))
      .def_property_readonly("total_mass", &WorkerModel::total_mass);
  m.attr("worker_segment_names") =
      py::cast(std::vector<std::string>(worker_segment_names().begin(), worker_segment_names().end()));
  m.attr("worker_joint_names") =
      py::cast(std::vector<std::string>(worker_joint_names().begin(), worker_joint_names().end()));
  m.def(
      "worker_statics",
      [](const WorkerModel& model, const Eigen::VectorXd& theta, const Eigen::Vector2d& right_ankle,
         const Eigen::Vector2d& hand_r, const Eigen::Vector2d& hand_l, double split, double gravity) {
        WorkerStatics s(model);
        worker_statics(model, s, theta, right_ankle, WorkerLoads{hand_r, hand_l, split, gravity});
        py::dict d;
        d["force"] = Eigen::MatrixXd(s.force.transpose());
        d["moment"] = Eigen::VectorXd(s.moment);
        d["proximal"] = Eigen::MatrixXd(s.proximal.leftCols(worker_segment_count).transpose());
        d["distal"] = Eigen::MatrixXd(s.distal.leftCols(worker_segment_count).transpose());
        for (const auto& [name, v] : {std::pair{"hip", &s.hip}, std::pair{"hand_r", &s.hand_r},
                                      std::pair{"hand_l", &s.hand_l}, std::pair{"ankle_r", &s.ankle_r},
                                      std::pair{"ankle_l", &s.ankle_l}, std::pair{"reaction_r", &s.reaction_r},
                                      std::pair{"reaction_l", &s.reaction_l}, std::pair{"cop_r", &s.cop_r},
                                      std::pair{"cop_l", &s.cop_l}, std::pair{"cop", &s.cop}, std::pair{"com", &s.com}})
          d[name] = Eigen::Vector2d(*v);
        d["heel_moment"] = py::make_tuple(s.heel_moment_r, s.heel_moment_l);
        d["ball_moment"] = py::make_tuple(s.ball_moment_r, s.ball_moment_l);
        return d;
      },
      py::arg("model"), py::arg("theta"), py::arg("right_ankle"), py::arg("hand_r"), py::arg("hand_l"),
      py::arg("split"), py::arg("gravity"));
}

}  // namespace manikin::python
