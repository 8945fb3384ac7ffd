// Builds an 80 kg, 1.80 m man's arm from de Leva (1996), poses it and prints where the fingertip is and
// how it moves: the C++ counterpart of examples/python/scaled_arm.py.
#include <cmath>
#include <cstdio>
#include <manikin/manikin.hpp>

int main() {
  using namespace manikin;
  const auto table = body::load_table_csv(std::string(MANIKIN_TABLE_DIR) + "/deleva_male.csv");
  body::ScaleOptions options;
  options.mass = 80.0;     // kg
  options.stature = 1.80;  // m
  options.segments = {"upper_arm", "forearm", "hand"};
  const auto arm = kinematics::PlanarTree::chain(body::scale(table, options), Eigen::Vector2d(0.0, 1.45));

  const double deg = M_PI / 180.0;
  Eigen::Vector3d theta(-90 * deg, -30 * deg, -30 * deg);  // absolute angles, rad
  Eigen::Vector3d omega(1.0, 2.0, 0.5);                    // rad/s
  kinematics::PlanarTreeData data(arm);
  kinematics::forward_kinematics(arm, data, theta, omega);
  Eigen::Matrix2Xd jacobian(2, arm.size());
  kinematics::point_jacobian(arm, theta, 2, 1.0, jacobian);

  std::printf("manikin %s: arm of %.3f kg\n", version_string, arm.total_mass());
  for (Eigen::Index i = 0; i < arm.size(); ++i)
    std::printf("%-10s distal joint (%.4f, %.4f) m, velocity (%.4f, %.4f) m/s\n", arm.segment(i).name.c_str(),
                data.distal(0, i), data.distal(1, i), data.distal_velocity(0, i), data.distal_velocity(1, i));
  const Eigen::Vector2d v = jacobian * omega;  // J ω equals the fingertip velocity
  std::printf("J*omega   (%.4f, %.4f) m/s\n", v.x(), v.y());
  const bool consistent = (v - data.distal_velocity.col(2)).norm() < 1e-12;
  std::printf("%s\n", consistent ? "consistent" : "INCONSISTENT");
  return consistent ? 0 : 1;
}
