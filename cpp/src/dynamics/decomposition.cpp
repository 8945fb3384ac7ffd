#include "manikin/dynamics/decomposition.hpp"

#include "manikin/core/check.hpp"

namespace manikin::dynamics {

const std::array<const char*, force_term_count>& force_term_names() {
  static const std::array<const char*, force_term_count> names = {
      "gravity", "own_tangential", "own_normal", "other_tangential", "other_normal", "coriolis",
      "base",    "external",       "distal"};
  return names;
}

ForceTerms::ForceTerms(const PlanarTree& model) {
  for (auto& t : term) t.setZero(2, model.size());
}

void relative_motion(const PlanarTree& model, InverseDynamicsData& data, ForceTerms& terms,
                     const Eigen::Ref<const Eigen::VectorXd>& theta,
                     const Eigen::Ref<const Eigen::VectorXd>& omega,
                     const Eigen::Ref<const Eigen::VectorXd>& alpha, double gravity,
                     const kinematics::BaseMotion& base, const std::vector<ExternalLoad>& loads) {
  inverse_dynamics(model, data, theta, omega, alpha, gravity, base, loads);
  const auto& k = data.kinematics;
  auto T = [&](ForceTerm which) -> Eigen::Matrix2Xd& { return terms.term[static_cast<std::size_t>(which)]; };
  for (auto& t : terms.term) t.setZero();
  auto perp = [](const Eigen::Vector2d& v) { return Eigen::Vector2d(-v.y(), v.x()); };
  for (Index j = 0; j < model.size(); ++j) {
    const double m = model.segment(j).mass;
    const Eigen::Vector2d C = k.com.col(j);
    T(ForceTerm::gravity).col(j) << 0.0, m * gravity;
    T(ForceTerm::base).col(j) = m * base.acceleration;
    for (const Index kk : model.path(j)) {
      const int p = model.parent(kk);
      const double w_parent = p < 0 ? 0.0 : omega[p];
      const double w_rel = omega[kk] - w_parent, a_rel = alpha[kk] - (p < 0 ? 0.0 : alpha[p]);
      const Eigen::Vector2d R = C - k.proximal.col(kk);
      const bool own = kk == j;
      T(own ? ForceTerm::own_tangential : ForceTerm::other_tangential).col(j) += m * a_rel * perp(R);
      T(own ? ForceTerm::own_normal : ForceTerm::other_normal).col(j) -= m * w_rel * w_rel * R;
      T(ForceTerm::coriolis).col(j) -= 2.0 * m * w_parent * w_rel * R;
    }
  }
  for (const auto& l : loads) T(ForceTerm::external).col(l.segment) -= l.force;
  for (Index i = 0; i < model.size(); ++i)
    if (model.parent(i) >= 0) T(ForceTerm::distal).col(model.parent(i)) += data.force.col(i);
}

TrajectoryForceTerms trajectory_relative_motion(const PlanarTree& model,
                                                const Eigen::Ref<const RowMatrixXd>& theta,
                                                const Eigen::Ref<const RowMatrixXd>& omega,
                                                const Eigen::Ref<const RowMatrixXd>& alpha, double gravity,
                                                const Eigen::Ref<const RowMatrixXd>& base_acceleration,
                                                const Eigen::Ref<const RowMatrixXd>& base_position,
                                                const std::vector<TrajectoryLoad>& loads) {
  detail::FrameInputs in(model, theta, omega, alpha, base_acceleration, base_position, loads);
  const Index frames = in.frames(), n = model.size();
  TrajectoryForceTerms out;
  out.totals.resize(frames, n);
  for (auto& t : out.term) t.resize(frames, 2 * n);
  InverseDynamicsData data(model);
  ForceTerms terms(model);
  for (Index t = 0; t < frames; ++t) {
    in.select(t);
    relative_motion(model, data, terms, in.q, in.w, in.a, gravity, in.base, in.loads);
    out.totals.store(t, data, in.displacement);
    for (std::size_t i = 0; i < force_term_count; ++i)
      out.term[i].row(t) = Eigen::Map<const Eigen::RowVectorXd>(terms.term[i].data(), 2 * n);
  }
  out.totals.check_finite();
  for (const auto& term : out.term) check_result_finite(term, "force terms");
  return out;
}

}  // namespace manikin::dynamics
