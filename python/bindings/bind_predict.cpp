// Posture prediction: the task, options and result structs, custom Python terms and constraints, and the
// solve calls (GIL released; Python callbacks take it back).
#include "manikin/core/error.hpp"
#include "manikin/posture/predict_posture.hpp"
#include "pybind.hpp"

namespace manikin::python {
namespace {

using namespace manikin::posture;

/// The state handed to a Python term or constraint (copies: the C++ state lives only during the call).
py::dict state_dict(const PostureState& s) {
  const auto& w = s.statics;
  const auto& d = s.derivatives;
  py::dict out;
  out["x"] = Eigen::VectorXd(s.x);
  out["moment"] = Eigen::VectorXd(w.moment);
  out["force"] = Eigen::MatrixXd(w.force.transpose());
  out["dmoment"] = Eigen::MatrixXd(d.moment);
  out["heel_ball"] = Eigen::Vector4d(w.heel_moment_r, w.ball_moment_r, w.heel_moment_l, w.ball_moment_l);
  out["dheel_ball"] = Eigen::MatrixXd(d.heel_ball);
  out["dcom"] = Eigen::MatrixXd(d.com);
  out["proximal"] = Eigen::MatrixXd(w.proximal.leftCols(worker_segment_count).transpose());
  out["distal"] = Eigen::MatrixXd(w.distal.leftCols(worker_segment_count).transpose());
  for (const auto& [name, v] : {std::pair{"hip", &w.hip}, std::pair{"hand_r", &w.hand_r}, std::pair{"hand_l", &w.hand_l},
                                std::pair{"ankle_r", &w.ankle_r}, std::pair{"ankle_l", &w.ankle_l},
                                std::pair{"cop", &w.cop}, std::pair{"com", &w.com}})
    out[name] = Eigen::Vector2d(*v);
  out["split"] = w.split;
  return out;
}

py::dict result_dict(const PostureResult& r) {
  py::dict d;
  d["success"] = r.success;
  d["reason"] = r.reason;
  d["time_limited"] = r.time_limited;
  d["status"] = r.status;
  d["x"] = r.x;
  d["theta"] = r.theta;
  d["split"] = r.split;
  d["objective"] = r.objective;
  d["max_violation"] = r.max_violation;
  d["worst_constraint"] = r.worst_constraint;
  d["terms"] = r.terms;
  d["term_names"] = r.term_names;
  d["moment"] = Eigen::VectorXd(r.moment);
  d["force"] = Eigen::MatrixXd(r.force.transpose());
  d["proximal"] = Eigen::MatrixXd(r.proximal.transpose());
  d["distal"] = Eigen::MatrixXd(r.distal.transpose());
  d["heel_ball"] = Eigen::Vector4d(r.heel_ball);
  for (const auto& [name, v] : {std::pair{"com", &r.com}, std::pair{"cop", &r.cop}, std::pair{"hand_r", &r.hand_r},
                                std::pair{"hand_l", &r.hand_l}, std::pair{"ankle_l", &r.ankle_l}, std::pair{"hip", &r.hip},
                                std::pair{"reaction_r", &r.reaction_r}, std::pair{"reaction_l", &r.reaction_l}})
    d[name] = Eigen::Vector2d(*v);
  d["balance_margin"] = r.balance_margin;
  d["evaluations"] = r.evaluations;
  d["starts"] = r.starts;
  d["starts_feasible"] = r.starts_feasible;
  d["n_starts_at_best"] = r.n_starts_at_best;
  d["n_local_optima"] = r.n_local_optima;
  d["solver_variables"] = r.solver_variables;
  d["solve_time_s"] = r.solve_time_s;
  return d;
}

}  // namespace

void bind_predict(py::module_& m) {
  py::class_<PostureTask>(m, "PostureTask")
      .def(py::init<>())
      .def_readwrite("hand_height", &PostureTask::hand_height)
      .def_readwrite("left_hand_offset", &PostureTask::left_hand_offset)
      .def_readwrite("hand_distance", &PostureTask::hand_distance)
      .def_readwrite("load_r", &PostureTask::load_r)
      .def_readwrite("load_l", &PostureTask::load_l);
  py::class_<JointRange>(m, "JointRange")
      .def(py::init([](std::string name, int segment, int reference, double offset, double lower, double upper) {
             return JointRange{std::move(name), segment, reference, offset, lower, upper};
           }),
           py::arg("name"), py::arg("segment"), py::arg("reference"), py::arg("offset"), py::arg("lower"), py::arg("upper"))
      .def_readonly("name", &JointRange::name)
      .def_readonly("segment", &JointRange::segment)
      .def_readonly("reference", &JointRange::reference)
      .def_readonly("offset", &JointRange::offset)
      .def_readonly("lower", &JointRange::lower)
      .def_readonly("upper", &JointRange::upper);
  m.def("thesis_joint_ranges", &thesis_joint_ranges);
  m.def("thesis_segment_bounds", [] {
    Eigen::VectorXd lo(worker_segment_count), hi(worker_segment_count);
    thesis_segment_bounds(lo, hi);
    return py::make_tuple(lo, hi);
  });
  m.def("thesis_initial_posture", &thesis_initial_posture);
  // The solver's documented bounds (predict_posture.hpp), read by the Python edge's checks.
  py::dict limits;
  limits["starts"] = max_starts;
  limits["max_evaluations"] = max_evaluations_limit;
  limits["max_time"] = max_time_limit;
  m.attr("posture_limits") = limits;
  py::class_<PostureConstraints>(m, "PostureConstraints")
      .def(py::init<>())
      .def_readwrite("feet_on_floor", &PostureConstraints::feet_on_floor)
      .def_readwrite("hands", &PostureConstraints::hands)
      .def_readwrite("range_of_motion", &PostureConstraints::range_of_motion)
      .def_readwrite("ranges", &PostureConstraints::ranges)
      .def_readwrite("lower", &PostureConstraints::lower)
      .def_readwrite("upper", &PostureConstraints::upper)
      .def_readwrite("stability", &PostureConstraints::stability)
      .def_readwrite("stability_margin", &PostureConstraints::stability_margin)
      .def_readwrite("stability_smoothing", &PostureConstraints::stability_smoothing)
      .def_readwrite("line_of_sight", &PostureConstraints::line_of_sight)
      .def_readwrite("sight_up", &PostureConstraints::sight_up)
      .def_readwrite("sight_down", &PostureConstraints::sight_down)
      .def_readwrite("eye_fraction", &PostureConstraints::eye_fraction);
  py::class_<PostureCriteria>(m, "PostureCriteria")
      .def(py::init<>())
      .def_readwrite("squared_moments", &PostureCriteria::squared_moments)
      .def_readwrite("moment_weights", &PostureCriteria::moment_weights)
      .def_readwrite("balance", &PostureCriteria::balance)
      .def_readwrite("total_torque", &PostureCriteria::total_torque)
      .def_readwrite("torque_smoothing", &PostureCriteria::torque_smoothing)
      .def_readwrite("strength", &PostureCriteria::strength)
      .def_readwrite("strength_positive", &PostureCriteria::strength_positive)
      .def_readwrite("strength_negative", &PostureCriteria::strength_negative)
      .def_readwrite("strength_temperature", &PostureCriteria::strength_temperature)
      .def_readwrite("strength_smoothing", &PostureCriteria::strength_smoothing);
  py::class_<PostureOptions>(m, "PostureOptions")
      .def(py::init<>())
      .def_readwrite("criteria", &PostureOptions::criteria)
      .def_readwrite("constraints", &PostureOptions::constraints)
      .def_readwrite("split", &PostureOptions::split)
      .def_readwrite("optimize_split", &PostureOptions::optimize_split)
      .def_readwrite("gravity", &PostureOptions::gravity)
      .def("add_extra_variable",
           [](PostureOptions& o, std::string name, double lower, double upper, double initial) {
             o.extra_variables.push_back({std::move(name), lower, upper, initial});
           })
      // A Python term: fn(state: dict, need_gradient: bool) -> value, or (value, gradient) when asked.
      // It runs with the GIL taken back from the solve that released it. The options (and so the term)
      // are copied and destroyed by the native worker threads of a batch without the GIL: the callable is
      // held by a SharedCallable, whose copies touch no Python object.
      .def("add_custom_term",
           [](PostureOptions& o, std::string name, double weight, py::function fn, bool has_gradient) {
             auto term = [fn = SharedCallable(std::move(fn)), name](const PostureState& s,
                                                                    Eigen::Ref<Eigen::VectorXd> gradient) -> double {
               py::gil_scoped_acquire gil;
               const bool need = gradient.size() > 0;
               py::object r = fn(state_dict(s), need);
               if (!need) return callback_number(r, "PythonTerm '" + name + "' value");
               if (!py::isinstance<py::tuple>(r) || py::len(r) != 2)
                 throw manikin::InvalidArgument("PythonTerm '" + name + "' must return (value, gradient) when asked for a gradient");
               auto pair = r.cast<py::tuple>();
               gradient = callback_vector(pair[1], gradient.size(), "PythonTerm '" + name + "' gradient");
               return callback_number(pair[0], "PythonTerm '" + name + "' value");
             };
             o.criteria.custom.push_back({std::move(name), weight, std::move(term), has_gradient});
           })
      // A Python constraint block: fn(state, need_jacobian) -> values, or (values, jacobian) when asked.
      .def("add_custom_constraint",
           [](PostureOptions& o, std::string name, int size, bool equality, py::function fn, bool has_jacobian) {
             // Held as in add_custom_term (copied and destroyed by worker threads without the GIL).
             auto block = [fn = SharedCallable(std::move(fn)), name](const PostureState& s, Eigen::Ref<Eigen::VectorXd> values,
                                                                     Eigen::Ref<Eigen::MatrixXd> jacobian) {
               py::gil_scoped_acquire gil;
               const bool need = jacobian.size() > 0;
               py::object r = fn(state_dict(s), need);
               if (need && (!py::isinstance<py::tuple>(r) || py::len(r) != 2))
                 throw manikin::InvalidArgument("PythonConstraint '" + name + "' must return (values, jacobian) when asked for a Jacobian");
               values = callback_vector(need ? py::object(r.cast<py::tuple>()[0]) : r, values.size(),
                                        "PythonConstraint '" + name + "' values");
               if (need)
                 jacobian = callback_matrix(r.cast<py::tuple>()[1], jacobian.rows(), jacobian.cols(),
                                            "PythonConstraint '" + name + "' jacobian");
             };
             o.custom_constraints.push_back({std::move(name), size, equality, has_jacobian, std::move(block)});
           });
  py::enum_<PostureAlgorithm>(m, "PostureAlgorithm")
      .value("slsqp", PostureAlgorithm::slsqp)
      .value("auglag_lbfgs", PostureAlgorithm::auglag_lbfgs);
  py::class_<SolverOptions>(m, "SolverOptions")
      .def(py::init<>())
      .def_readwrite("algorithm", &SolverOptions::algorithm)
      .def_readwrite("starts", &SolverOptions::starts)
      .def_readwrite("seed", &SolverOptions::seed)
      .def_readwrite("initial", &SolverOptions::initial)
      .def_readwrite("max_evaluations", &SolverOptions::max_evaluations)
      .def_readwrite("max_time", &SolverOptions::max_time)
      .def_readwrite("ftol_rel", &SolverOptions::ftol_rel)
      .def_readwrite("xtol_rel", &SolverOptions::xtol_rel)
      .def_readwrite("objective_scale", &SolverOptions::objective_scale)
      .def_readwrite("feasibility_tolerance", &SolverOptions::feasibility_tolerance)
      .def_readwrite("same_optimum", &SolverOptions::same_optimum)
      .def_readwrite("best_tolerance", &SolverOptions::best_tolerance)
      .def_readwrite("project_starts", &SolverOptions::project_starts)
      .def_readwrite("tie_arms", &SolverOptions::tie_arms)
      .def_readwrite("defer_ranges", &SolverOptions::defer_ranges)
      .def_readwrite("closure_steps", &SolverOptions::closure_steps);
  py::class_<PostureProblem>(m, "PostureProblem")
      .def(py::init<const WorkerModel&, const PostureTask&, const PostureOptions&>(), py::keep_alive<1, 2>())
      .def_property_readonly("size", &PostureProblem::size)
      .def_property_readonly("lower", &PostureProblem::lower)
      .def_property_readonly("upper", &PostureProblem::upper)
      .def_property_readonly("inequality_names", &PostureProblem::inequality_names)
      .def_property_readonly("equality_names", &PostureProblem::equality_names)
      .def_property_readonly("term_names", &PostureProblem::term_names)
      .def("initial", &PostureProblem::initial)
      .def("evaluate", [](PostureProblem& p, const Eigen::VectorXd& x) {
        p.evaluate(x);
        py::dict d;
        d["objective"] = p.objective();
        d["gradient"] = p.gradient();
        d["inequalities"] = p.inequalities();
        d["inequality_jacobian"] = p.inequality_jacobian();
        d["equalities"] = p.equalities();
        d["equality_jacobian"] = p.equality_jacobian();
        d["terms"] = p.terms();
        d["max_violation"] = p.max_violation();
        d["worst_constraint"] = p.worst_constraint();
        return d;
      });
  m.def(
      "predict_posture",
      [](const WorkerModel& model, const PostureTask& task, const PostureOptions& options, const SolverOptions& solver) {
        // Safe without the GIL: the solve reads only C++ objects owned by the caller's frame; Python terms
        // re-acquire the GIL (SharedCallable), and Ctrl-C is polled with it.
        const PostureResult r = without_gil([&] { return predict_posture(model, task, options, solver); });
        return result_dict(r);
      },
      py::arg("model"), py::arg("task"), py::arg("options"), py::arg("solver"));
  m.def(
      "predict_postures_table",
      [](const WorkerModel& model, const std::vector<PostureTask>& tasks, const PostureOptions& options,
         const SolverOptions& solver, int threads) {
        // Safe as in predict_postures.
        const std::vector<PostureResult> rs =
            without_gil([&] { return predict_postures(model, tasks, options, solver, threads, false, 16); });
        // Stacked columns (one row per task): a few arrays instead of a dict per result, for studies.
        const Eigen::Index n = static_cast<Eigen::Index>(rs.size());
        Eigen::MatrixXd theta(n, worker_segment_count), moment(n, worker_joint_count), com(n, 2), cop(n, 2);
        Eigen::VectorXd objective(n), margin(n), violation(n);
        Eigen::VectorXi evaluations(n), optima(n), at_best(n);
        std::vector<bool> success(rs.size()), time_limited(rs.size());
        std::vector<std::string> reason(rs.size());
        for (Eigen::Index i = 0; i < n; ++i) {
          const auto& r = rs[static_cast<std::size_t>(i)];
          theta.row(i) = r.theta.transpose();
          moment.row(i) = r.moment.transpose();
          com.row(i) = r.com.transpose();
          cop.row(i) = r.cop.transpose();
          objective[i] = r.objective;
          margin[i] = r.balance_margin;
          violation[i] = r.max_violation;
          evaluations[i] = r.evaluations;
          optima[i] = r.n_local_optima;
          at_best[i] = r.n_starts_at_best;
          success[static_cast<std::size_t>(i)] = r.success;
          time_limited[static_cast<std::size_t>(i)] = r.time_limited;
          reason[static_cast<std::size_t>(i)] = r.reason;
        }
        py::dict d;
        d["theta"] = theta;
        d["moment"] = moment;
        d["com"] = com;
        d["cop"] = cop;
        d["objective"] = objective;
        d["balance_margin"] = margin;
        d["max_violation"] = violation;
        d["evaluations"] = evaluations;
        d["n_local_optima"] = optima;
        d["n_starts_at_best"] = at_best;
        d["success"] = success;
        d["time_limited"] = time_limited;
        d["reason"] = reason;
        return d;
      },
      py::arg("model"), py::arg("tasks"), py::arg("options"), py::arg("solver"), py::arg("threads"));
  m.def(
      "predict_postures",
      [](const WorkerModel& model, const std::vector<PostureTask>& tasks, const PostureOptions& options,
         const SolverOptions& solver, int threads, bool warm_start, int block) {
        // Safe as above; each thread owns its problem and NLopt object, the model is shared read-only, and
        // the options' Python callables are SharedCallables (copied and destroyed without the GIL).
        const std::vector<PostureResult> rs =
            without_gil([&] { return predict_postures(model, tasks, options, solver, threads, warm_start, block); });
        py::list out;
        for (const auto& r : rs) out.append(result_dict(r));
        return out;
      },
      py::arg("model"), py::arg("tasks"), py::arg("options"), py::arg("solver"), py::arg("threads"),
      py::arg("warm_start"), py::arg("block"));
}

}  // namespace manikin::python
