#include "manikin/dynamics/segment_contribution.hpp"

#include <cmath>
#include <limits>

#include "manikin/core/check.hpp"

namespace manikin::dynamics {

SegmentContributions segment_contributions(const PlanarTree& model,
                                           const Eigen::Ref<const RowMatrixXd>& theta,
                                           const Eigen::Ref<const RowMatrixXd>& omega,
                                           const Eigen::Ref<const RowMatrixXd>& alpha, double gravity,
                                           const Eigen::Ref<const RowMatrixXd>& base_acceleration,
                                           const Eigen::Ref<const RowMatrixXd>& base_position,
                                           const std::vector<TrajectoryLoad>& loads, double threshold) {
  const Index n = model.size();
  if (!(std::isfinite(threshold) && threshold >= 0.0))
    throw InvalidArgument("threshold is " + format_number(threshold) + "; it must be finite and >= 0");
  // The full pass first: it checks every input (shapes, finiteness, loads) before the copies below.
  SegmentContributions out;
  out.full = trajectory_inverse_dynamics(model, theta, omega, alpha, gravity, base_acceleration,
                                         base_position, loads);
  out.without.reserve(static_cast<std::size_t>(n));
  // carries(k, i): segment i is k or hangs from k (parents come before their children).
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> carries =
      Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(n, n, false);
  for (Index i = 0; i < n; ++i) {
    carries(i, i) = true;
    for (Index k = 0; k < i; ++k) carries(k, i) = model.parent(i) >= 0 && carries(k, model.parent(i));
  }
  RowMatrixXd w(omega.rows(), n), a(alpha.rows(), n);
  for (Index k = 0; k < n; ++k) {
    const int p = model.parent(k);
    for (Index t = 0; t < omega.rows(); ++t) {
      const double dw = omega(t, k) - (p >= 0 ? omega(t, p) : 0.0);
      const double da = alpha(t, k) - (p >= 0 ? alpha(t, p) : 0.0);
      for (Index i = 0; i < n; ++i) {
        w(t, i) = carries(k, i) ? omega(t, i) - dw : omega(t, i);
        a(t, i) = carries(k, i) ? alpha(t, i) - da : alpha(t, i);
      }
    }
    out.without.push_back(
        trajectory_inverse_dynamics(model, theta, w, a, gravity, base_acceleration, base_position, loads));
  }
  // Park's percentages against the full pass: joint j's (Fx, Fy, M) in columns 3j, 3j + 1, 3j + 2.
  const Index frames = theta.rows();
  auto component = [](const TrajectoryDynamics& d, Index t, Index c) {
    const Index j = c / 3, axis = c % 3;
    return axis < 2 ? d.force(t, 2 * j + axis) : d.moment(t, j);
  };
  out.near_zero.resize(frames, 3 * n);
  for (Index t = 0; t < frames; ++t)
    for (Index c = 0; c < 3 * n; ++c) out.near_zero(t, c) = std::abs(component(out.full, t, c)) <= threshold;
  for (const TrajectoryDynamics& without : out.without) {
    RowMatrixXd p(frames, 3 * n);
    for (Index t = 0; t < frames; ++t)
      for (Index c = 0; c < 3 * n; ++c) {
        const double total = component(out.full, t, c);
        p(t, c) = out.near_zero(t, c) ? std::numeric_limits<double>::quiet_NaN()
                                      : 100.0 * (component(without, t, c) - total) / total;
      }
    out.percent.push_back(std::move(p));
  }
  return out;
}

}  // namespace manikin::dynamics
