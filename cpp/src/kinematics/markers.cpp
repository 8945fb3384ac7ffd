#include "manikin/kinematics/markers.hpp"

#include <cmath>
#include <string>

#include "manikin/core/check.hpp"

namespace manikin::kinematics {

ChainFromJoints chain_from_joints(const Eigen::Ref<const RowMatrixXd>& joints) {
  if (joints.cols() < 4 || joints.cols() % 2 != 0)
    throw InvalidArgument("joints has " + std::to_string(joints.cols()) +
                          " columns; it needs 2 per joint and at least two joints");
  check_all_finite(joints, "joints");
  const Eigen::Index frames = joints.rows(), n = joints.cols() / 2 - 1;
  const double pi = std::acos(-1.0);
  ChainFromJoints out{RowMatrixXd(frames, n), RowMatrixXd(frames, n)};
  for (Eigen::Index t = 0; t < frames; ++t) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double dx = joints(t, 2 * i + 2) - joints(t, 2 * i),
                   dy = joints(t, 2 * i + 3) - joints(t, 2 * i + 1);
      const double length = std::hypot(dx, dy);
      if (!(length > 0.0))
        throw InvalidArgument("joints " + std::to_string(i) + " and " + std::to_string(i + 1) +
                              " coincide at frame " + std::to_string(t) + "; a segment needs a length");
      double angle = std::atan2(dy, dx);
      if (t > 0) angle += 2.0 * pi * std::round((out.theta(t - 1, i) - angle) / (2.0 * pi));
      out.theta(t, i) = angle;
      out.length(t, i) = length;
    }
  }
  return out;
}

}  // namespace manikin::kinematics
