// Reach prediction (Jung & Lim): the body and model, options, kinematics and the reach calls (GIL
// released around the pure C++ work).
#include <algorithm>
#include <cstdint>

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
  // The tables of reaches, laid out from the one field list (for_each_reach_result_field): a row per step of
  // one reach (last = false: the per-reach values left out), or a row per reach at its last step with the
  // per-reach values (last = true). `mirrors`: per result, the (3,) factors of its presented coordinates
  // (−1 in x for a left hand). The trunk group adds trunk_share, the share of the hand's displacement from
  // the start that the trunk's motion causes: |Δsternum| / (|Δsternum| + |Δhand − Δsternum|) (0: arm only).
  m.def(
      "reach_result_table",
      [](const std::vector<const ReachResult*>& results, const std::vector<Eigen::Vector3d>& mirrors,
         const std::vector<std::string>& groups, bool last) {
        if (mirrors.size() != results.size())
          throw InvalidArgument("reach_result_table: " + std::to_string(mirrors.size()) + " mirrors for " +
                                std::to_string(results.size()) + " results");
        if (!last && results.size() != 1)
          throw InvalidArgument("reach_result_table: the per-step table is of one reach, not " +
                                std::to_string(results.size()));
        for (std::size_t i = 0; i < results.size(); ++i) {
          if (results[i] == nullptr)
            throw InvalidArgument("reach_result_table: results[" + std::to_string(i) + "] is None");
          if (results[i]->theta.rows() == 0)
            throw InvalidArgument("reach_result_table: results[" + std::to_string(i) + "] has no steps");
        }
        auto wanted = [&](const char* group) {
          return std::find(groups.begin(), groups.end(), group) != groups.end();
        };
        // rows: (result, step)
        std::vector<std::pair<std::size_t, Eigen::Index>> rows;
        for (std::size_t i = 0; i < results.size(); ++i)
          if (last) {
            rows.emplace_back(i, results[i]->theta.rows() - 1);
          } else {
            for (Eigen::Index k = 0; k < results[i]->theta.rows(); ++k) rows.emplace_back(i, k);
          }
        const auto n = static_cast<py::ssize_t>(rows.size());
        py::dict out;
        auto column = [&](const std::string& name, auto value) {  // value(result, step) → double
          py::array_t<double> a(n);
          auto w = a.mutable_unchecked<1>();
          for (py::ssize_t r = 0; r < n; ++r)
            w(r) = value(*results[rows[static_cast<std::size_t>(r)].first],
                         rows[static_cast<std::size_t>(r)].second,
                         mirrors[rows[static_cast<std::size_t>(r)].first]);
          out[py::str(name)] = a;
        };
        const auto& dofs = reach_joint_names();
        const auto& points = reach_point_names();
        const char* xyz[] = {"x", "y", "z"};
        for_each_reach_result_field(
            [&](const char* name, auto member, ReachFieldLayout layout, const char* group, const char*) {
              if (!wanted(group)) return;
              using T = std::decay_t<decltype(std::declval<ReachResult>().*member)>;
              const std::string base = name;
              switch (layout) {
                case ReachFieldLayout::value:
                  if (!last) break;
                  if constexpr (std::is_same_v<T, std::string>) {
                    py::list l;
                    for (const ReachResult* r : results) l.append(r->*member);
                    out[py::str(base)] = l;
                  } else if constexpr (std::is_same_v<T, bool>) {
                    py::array_t<bool> a(n);
                    auto w = a.mutable_unchecked<1>();
                    for (py::ssize_t r = 0; r < n; ++r) w(r) = results[static_cast<std::size_t>(r)]->*member;
                    out[py::str(base)] = a;
                  } else if constexpr (std::is_integral_v<T>) {  // counts stay integers (int64), as NumPy's
                    py::array_t<std::int64_t> a(n);
                    auto w = a.mutable_unchecked<1>();
                    for (py::ssize_t r = 0; r < n; ++r) w(r) = results[static_cast<std::size_t>(r)]->*member;
                    out[py::str(base)] = a;
                  } else if constexpr (std::is_arithmetic_v<T>) {
                    column(base, [&](const ReachResult& r, Eigen::Index, const Eigen::Vector3d&) {
                      return static_cast<double>(r.*member);
                    });
                  }
                  break;
                case ReachFieldLayout::vector3:
                  if constexpr (std::is_same_v<T, Eigen::Vector3d>)
                    if (last)
                      for (int c = 0; c < 3; ++c)
                        column(base + "_" + xyz[c],
                               [&](const ReachResult& r, Eigen::Index, const Eigen::Vector3d& m) {
                                 return (r.*member)[c] * m[c];
                               });
                  break;
                case ReachFieldLayout::per_dof:
                  if constexpr (std::is_same_v<T, Eigen::MatrixXd>)
                    for (int j = 0; j < reach_dof; ++j)
                      column(std::string(dofs[static_cast<std::size_t>(j)]) + "_deg",
                             [&](const ReachResult& r, Eigen::Index k, const Eigen::Vector3d&) {
                               return (r.*member)(k, j) * (180.0 / pi);  // as numpy.degrees
                             });
                  break;
                case ReachFieldLayout::per_point:
                  if constexpr (std::is_same_v<T, Eigen::MatrixXd>)
                    for (int p = 0; p < reach_point_count; ++p)
                      for (int c = 0; c < 3; ++c)
                        column(std::string(points[static_cast<std::size_t>(p)]) + "_" + xyz[c],
                               [&](const ReachResult& r, Eigen::Index k, const Eigen::Vector3d& m) {
                                 return (r.*member)(k, 3 * p + c) * m[c];
                               });
                  break;
                case ReachFieldLayout::per_step:
                  if constexpr (std::is_same_v<T, Eigen::VectorXd>)
                    column(base, [&](const ReachResult& r, Eigen::Index k, const Eigen::Vector3d&) {
                      return (r.*member)[k];
                    });
                  break;
                case ReachFieldLayout::step_angle:
                  if constexpr (std::is_same_v<T, Eigen::VectorXd>)
                    column(base + "_deg", [&](const ReachResult& r, Eigen::Index k, const Eigen::Vector3d&) {
                      return (r.*member)[k] * (180.0 / pi);  // as numpy.degrees
                    });
                  break;
                case ReachFieldLayout::per_trunk_equation:
                  if constexpr (std::is_same_v<T, Eigen::MatrixXd>) {
                    const char* equations[] = {"eq7", "eq9", "eq8", "eq10"};  // trunk_residuals' column order
                    for (int e = 0; e < 4; ++e)
                      column(std::string("residual_") + equations[e] + "_deg",
                             [&](const ReachResult& r, Eigen::Index k, const Eigen::Vector3d&) {
                               return (r.*member)(k, e) * (180.0 / pi);  // as numpy.degrees
                             });
                  }
                  break;
              }
              if (base == "trunk_bending")
                column("trunk_share", [&](const ReachResult& r, Eigen::Index k, const Eigen::Vector3d&) {
                  const Eigen::Vector3d sternum =
                      (r.points.row(k).segment<3>(3 * static_cast<int>(manikin::reach::sternum)) -
                       r.points.row(0).segment<3>(3 * static_cast<int>(manikin::reach::sternum)))
                          .transpose();
                  const Eigen::Vector3d hand =
                      (r.points.row(k).segment<3>(3 * static_cast<int>(manikin::reach::hand_tip)) -
                       r.points.row(0).segment<3>(3 * static_cast<int>(manikin::reach::hand_tip)))
                          .transpose();
                  const double a = sternum.norm(), b = (hand - sternum).norm();
                  return a + b > 0 ? a / (a + b) : 0.0;
                });
            });
        return out;
      },
      py::arg("results"), py::arg("mirrors"), py::arg("groups"), py::arg("last"));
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
