#include "manikin/reach/reach_model.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "manikin/core/check.hpp"
#include "manikin/core/error.hpp"
#include "manikin/core/math.hpp"

namespace manikin::reach {
namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d rot(const Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }
}  // namespace

const std::array<const char*, reach_dof>& reach_joint_names() {
  static const std::array<const char*, reach_dof> names{"PF", "PB", "LF", "LB", "LR",
                                                        "SF", "SA", "SR", "EF", "WF"};
  return names;
}

const std::array<const char*, reach_point_count>& reach_point_names() {
  static const std::array<const char*, reach_point_count> names{"hip",   "l5s1",  "sternum", "shoulder",
                                                                "elbow", "wrist", "hand_tip"};
  return names;
}

ReachModel::ReachModel(const ReachBody& body, TrunkModel trunk) : body_(body), trunk_(trunk) {
  const std::pair<double, const char*> lengths[] = {
      {body.pelvis, "pelvis"},     {body.lumbar_thoracic, "lumbar_thoracic"},
      {body.clavicle, "clavicle"}, {body.upper_arm, "upper_arm"},
      {body.forearm, "forearm"},   {body.hand, "hand"},
      {body.trunk, "trunk"}};
  for (const auto& [v, name] : lengths) {
    check_finite(v, name);
    if (v < 0)
      throw InvalidArgument(std::string(name) + " length is " + format_number(v) + " m; it must be >= 0");
    // A human link is millimetres to a metre: beyond these bounds the input is a unit mistake, and the
    // resolved-motion steps lose precision (the damping of the pseudo-inverse is absolute).
    if (v != 0 && (v < min_link_length || v > max_link_length))
      throw InvalidArgument(std::string(name) + " length is " + format_number(v) +
                            " m; a link must be 0 or within [" + format_number(min_link_length) + ", " +
                            format_number(max_link_length) + "] m");
  }
  if (body.upper_arm + body.forearm + body.hand <= 0)
    throw InvalidArgument("the arm has no length (upper_arm + forearm + hand = 0)");
  if (trunk == TrunkModel::two_segment) {
    if (!(body.pelvis > 0) || !(body.lumbar_thoracic > 0))
      throw InvalidArgument("the two-segment trunk needs pelvis > 0 and lumbar_thoracic > 0 (m)");
    pelvis_ = body.pelvis;
    lumbar_ = body.lumbar_thoracic;
  } else {
    pelvis_ = 0.0;
    // The one-segment trunk's length: given, or the two-segment trunk's hip → sternum distance at rest
    // (pelvis 29.989° back, lumbar-thoracic link brought over the hip: law of sines, the paper's eq (1)).
    if (body.trunk > 0) {
      lumbar_ = body.trunk;
    } else {
      const double pf = 29.989 * deg;
      const double s = body.pelvis * std::sin(pf) / body.lumbar_thoracic;
      if (!(body.lumbar_thoracic > 0) || s >= 1)
        throw InvalidArgument(
            "the one-segment trunk needs trunk > 0 (m), or lumbar_thoracic > pelvis·sin 29.989°");
      lumbar_ = body.pelvis * std::cos(pf) + body.lumbar_thoracic * std::sqrt(1 - s * s);
    }
  }
}

void reach_kinematics(const ReachModel& model, const ReachVector& q, ReachKinematics& out, bool jacobians) {
  const ReachBody& b = model.body();
  const Vector3d X = Vector3d::UnitX(), Y = Vector3d::UnitY(), Z = Vector3d::UnitZ();
  // Each joint: its axis in the world and a point on it (for the Jacobian columns ω × (p − o)).
  std::array<Vector3d, reach_dof> axis, origin;
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
  auto joint = [&](int i, const Vector3d& local_axis) {
    axis[i] = R * local_axis;
    origin[i] = p;
    R = R * rot(local_axis, q[i]);
  };
  out.points.col(hip) = p;
  joint(PF, -X);  // F(PF) = Rx(−PF): +Z toward +Y
  joint(PB, Y);   // B(PB) = Ry(PB): +Z toward +X
  p += model.pelvis_length() * (R * Z);
  out.points.col(l5s1) = p;
  joint(LF, -X);
  joint(LB, Y);
  joint(LR, Z);
  p += model.lumbar_thoracic_length() * (R * Z);
  out.points.col(sternum) = p;
  p += b.clavicle * (R * X);
  out.points.col(shoulder) = p;
  joint(SF, X);   // the hanging arm (−Z) swings toward +Y
  joint(SA, -Y);  // ... and toward +X
  joint(SR, Z);
  p += b.upper_arm * (R * -Z);
  out.points.col(elbow) = p;
  joint(EF, X);
  p += b.forearm * (R * -Z);
  out.points.col(wrist) = p;
  joint(WF, Y);  // toward −X, the palm (facing in) side
  p += b.hand * (R * -Z);
  out.points.col(hand_tip) = p;
  if (!jacobians) return;
  const Vector3d tip = out.points.col(hand_tip), st = out.points.col(sternum);
  for (int i = 0; i < reach_dof; ++i) {
    if (!model.free(i)) {
      out.hand_jacobian.col(i).setZero();
      out.sternum_jacobian.col(i).setZero();
      continue;
    }
    out.hand_jacobian.col(i) = axis[i].cross(tip - origin[i]);
    out.sternum_jacobian.col(i) = i <= LR ? Vector3d(axis[i].cross(st - origin[i])) : Vector3d::Zero();
  }
}

}  // namespace manikin::reach
