#include "manikin/ergonomics/low_back.hpp"

#include <cmath>

#include "manikin/core/check.hpp"
#include "manikin/core/math.hpp"

namespace manikin::ergonomics {

LowBackLoad low_back_load(const worker::WorkerModel& model, const worker::WorkerStatics& s,
                          const LowBackModel& m) {
  const double length = model.body().torso.length;
  check_finite(m.l5s1, "l5s1");
  check_finite(m.pelvis_com, "pelvis_com");
  check_finite(m.pelvis_mass, "pelvis_mass");
  check_in_range(m.l5s1, 0.0, length, "l5s1");
  check_in_range(m.pelvis_com, 0.0, length, "pelvis_com");
  if (m.pelvis_mass < 0)
    throw InvalidArgument("pelvis_mass is " + format_number(m.pelvis_mass) + " kg; it must be >= 0");
  if (!(m.pelvis_mass < model.body().torso.mass))
    throw InvalidArgument("pelvis_mass is " + format_number(m.pelvis_mass) +
                          " kg; it must be below the torso's " + format_number(model.body().torso.mass) +
                          " kg");
  check_positive(m.muscle_arm, "muscle_arm");
  const Eigen::Vector2d hip = s.proximal.col(worker::torso);
  const Eigen::Vector2d u = (s.distal.col(worker::torso) - hip).normalized();  // up the trunk
  const Eigen::Vector2d n(u.y(), -u.x());  // across it, forward when upright facing +x
  LowBackLoad out;
  out.l5s1 = hip + m.l5s1 * u;
  // The torso's load from the legs (at the hip) and the pelvis's weight, carried up to L5/S1 (the free body
  // of the torso below L5/S1 in equilibrium).
  const Eigen::Vector2d hip_force = s.force.col(worker::lumbar);
  const Eigen::Vector2d pelvis_weight(0.0, -m.pelvis_mass * s.gravity);
  const Eigen::Vector2d pelvis = hip + m.pelvis_com * u;
  out.force = hip_force + pelvis_weight;
  out.moment =
      s.moment[worker::lumbar] + cross2(hip - out.l5s1, hip_force) + cross2(pelvis - out.l5s1, pelvis_weight);
  out.muscle_force = std::abs(out.moment) / m.muscle_arm;
  out.compression = out.muscle_force + out.force.dot(u);
  out.shear = out.force.dot(n);
  return out;
}

}  // namespace manikin::ergonomics
