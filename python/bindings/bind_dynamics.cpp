#include "manikin/dynamics/decomposition.hpp"
#include "manikin/dynamics/newton_euler.hpp"
#include "manikin/dynamics/segment_contribution.hpp"
#include "manikin/dynamics/segmentwise.hpp"
#include "pybind.hpp"

namespace manikin::python {

void bind_dynamics(py::module_& m) {
  using namespace manikin::dynamics;
  py::class_<TrajectoryLoad>(m, "TrajectoryLoad")
      .def(py::init([](Index segment, RowMatrixXd point, RowMatrixXd force, Eigen::VectorXd moment) {
             return TrajectoryLoad{segment, std::move(point), std::move(force), std::move(moment)};
           }),
           py::arg("segment"), py::arg("point"), py::arg("force"), py::arg("moment"));
  // Released GIL: the pass reads the immutable model, the input buffers (kept alive by the caller's
  // frame) and the loads (copied into C++ objects above), and writes only its own outputs.
  m.def(
      "trajectory_inverse_dynamics",
      [](const kinematics::PlanarTree& tree, Eigen::Ref<const RowMatrixXd> theta,
         Eigen::Ref<const RowMatrixXd> omega, Eigen::Ref<const RowMatrixXd> alpha, double gravity,
         Eigen::Ref<const RowMatrixXd> base_acceleration, Eigen::Ref<const RowMatrixXd> base_position,
         const std::vector<TrajectoryLoad>& loads) {
        TrajectoryDynamics out;
        {
          py::gil_scoped_release release;
          out = trajectory_inverse_dynamics(tree, theta, omega, alpha, gravity, base_acceleration,
                                            base_position, loads);
        }
        py::dict d;
        d["force"] = py::cast(std::move(out.force));
        d["moment"] = py::cast(std::move(out.moment));
        d["com_total"] = py::cast(std::move(out.com_total));
        return d;
      },
      py::arg("tree"), py::arg("theta"), py::arg("omega"), py::arg("alpha"), py::arg("gravity"),
      py::arg("base_acceleration"), py::arg("base_position"), py::arg("loads"));

  m.def(
      "segmentwise_inverse_dynamics",
      [](Eigen::Ref<const RowMatrixXd> joints, Eigen::Ref<const RowMatrixXd> com_acceleration,
         Eigen::Ref<const RowMatrixXd> alpha, Eigen::Ref<const Eigen::VectorXd> mass,
         Eigen::Ref<const Eigen::VectorXd> com_fraction, Eigen::Ref<const Eigen::VectorXd> inertia,
         double gravity, const std::vector<TrajectoryLoad>& loads) {
        TrajectoryDynamics out;
        {
          py::gil_scoped_release
              release;  // as trajectory_inverse_dynamics: the input buffers and the copied loads
          out = segmentwise_inverse_dynamics(joints, com_acceleration, alpha, mass, com_fraction, inertia,
                                             gravity, loads);
        }
        py::dict d;
        d["force"] = py::cast(std::move(out.force));
        d["moment"] = py::cast(std::move(out.moment));
        d["com_total"] = py::cast(std::move(out.com_total));
        return d;
      },
      py::arg("joints"), py::arg("com_acceleration"), py::arg("alpha"), py::arg("mass"),
      py::arg("com_fraction"), py::arg("inertia"), py::arg("gravity"), py::arg("loads"));

  m.attr("force_term_names") =
      py::cast(std::vector<std::string>(force_term_names().begin(), force_term_names().end()));
  m.def(
      "trajectory_segment_contributions",
      [](const kinematics::PlanarTree& tree, Eigen::Ref<const RowMatrixXd> theta,
         Eigen::Ref<const RowMatrixXd> omega, Eigen::Ref<const RowMatrixXd> alpha, double gravity,
         Eigen::Ref<const RowMatrixXd> base_acceleration, Eigen::Ref<const RowMatrixXd> base_position,
         const std::vector<TrajectoryLoad>& loads, double threshold) {
        SegmentContributions out;
        {
          py::gil_scoped_release release;  // as trajectory_inverse_dynamics: only C++ buffers are read
          out = segment_contributions(tree, theta, omega, alpha, gravity, base_acceleration, base_position,
                                      loads, threshold);
        }
        // (K, T, 2N) forces, (K, T, N) moments and (K, T, 3N) percentages with segment k's relative motion
        // removed, the (T, 3N) near-zero totals, then the full pass
        const Index k = static_cast<Index>(out.without.size()), t = theta.rows(), n = tree.size();
        py::array_t<double> force({k, t, 2 * n}), moment({k, t, n}), percent({k, t, 3 * n});
        py::array_t<bool> near_zero({t, 3 * n});
        auto f = force.mutable_unchecked<3>();
        auto m = moment.mutable_unchecked<3>();
        auto p = percent.mutable_unchecked<3>();
        auto z = near_zero.mutable_unchecked<2>();
        for (Index s = 0; s < k; ++s) {
          const auto& without = out.without[static_cast<std::size_t>(s)];
          const auto& pct = out.percent[static_cast<std::size_t>(s)];
          for (Index i = 0; i < t; ++i) {
            for (Index j = 0; j < 2 * n; ++j) f(s, i, j) = without.force(i, j);
            for (Index j = 0; j < n; ++j) m(s, i, j) = without.moment(i, j);
            for (Index j = 0; j < 3 * n; ++j) p(s, i, j) = pct(i, j);
          }
        }
        for (Index i = 0; i < t; ++i)
          for (Index j = 0; j < 3 * n; ++j) z(i, j) = out.near_zero(i, j);
        py::dict d;
        d["force"] = force;
        d["moment"] = moment;
        d["percent"] = percent;
        d["near_zero"] = near_zero;
        d["full_force"] = py::cast(std::move(out.full.force));
        d["full_moment"] = py::cast(std::move(out.full.moment));
        d["full_com_total"] = py::cast(std::move(out.full.com_total));
        return d;
      },
      py::arg("tree"), py::arg("theta"), py::arg("omega"), py::arg("alpha"), py::arg("gravity"),
      py::arg("base_acceleration"), py::arg("base_position"), py::arg("loads"), py::arg("threshold"));

  m.def(
      "trajectory_relative_motion",
      [](const kinematics::PlanarTree& tree, Eigen::Ref<const RowMatrixXd> theta,
         Eigen::Ref<const RowMatrixXd> omega, Eigen::Ref<const RowMatrixXd> alpha, double gravity,
         Eigen::Ref<const RowMatrixXd> base_acceleration, Eigen::Ref<const RowMatrixXd> base_position,
         const std::vector<TrajectoryLoad>& loads) {
        TrajectoryForceTerms out;
        {
          py::gil_scoped_release release;  // as trajectory_inverse_dynamics
          out = trajectory_relative_motion(tree, theta, omega, alpha, gravity, base_acceleration,
                                           base_position, loads);
        }
        py::dict d, terms;
        d["force"] = py::cast(std::move(out.totals.force));
        d["moment"] = py::cast(std::move(out.totals.moment));
        d["com_total"] = py::cast(std::move(out.totals.com_total));
        for (std::size_t i = 0; i < force_term_count; ++i)
          terms[force_term_names()[i]] = py::cast(std::move(out.term[i]));
        d["terms"] = terms;
        return d;
      },
      py::arg("tree"), py::arg("theta"), py::arg("omega"), py::arg("alpha"), py::arg("gravity"),
      py::arg("base_acceleration"), py::arg("base_position"), py::arg("loads"));
}

}  // namespace manikin::python
