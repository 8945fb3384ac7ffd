#pragma once
// Helpers shared by the C++ tests.
#include <string>

#include "manikin/core/error.hpp"
#include "manikin/posture/posture_problem.hpp"
#include "manikin/worker/worker.hpp"

namespace manikin::test {

/// The message of the InvalidArgument that f() throws, or "<no error>".
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "<no error>";
}

/// The thesis's worker: Dendamrongvit (2002) Tables 4.1-4.2 (one side), masses from weights / 9.81, the
/// COM fractions of its Lingo listing.
inline worker::WorkerBody thesis_worker_body() {
  worker::WorkerBody b;
  b.shank = body::Segment{"shank", 0.425646566, 37.78811582 / 9.81, 0.371, {}};
  b.thigh = body::Segment{"thigh", 0.423916295, 90.51571928 / 9.81, 0.372, {}};
  b.torso = body::Segment{"torso", 0.498317931, 445.5482493 / 9.81, 0.38, {}};
  b.upper_arm = body::Segment{"upper_arm", 0.32183033, 22.84862817 / 9.81, 0.513, {}};
  b.forearm = body::Segment{"forearm", 0.252619506, 14.06069426 / 9.81, 0.39, {}};
  b.neck_head = body::Segment{"neck_head", 0.314909248, 64.15191755 / 9.81, 0.466, {}};
  b.foot.mass = 13.18190087 / 9.81;
  return b;
}

/// A task with both hands at `height` (m) and the same load (fx, fy), N, on each.
inline posture::PostureTask task(double height, double fx = 0.0, double fy = 0.0) {
  posture::PostureTask t;
  t.hand_height = height;
  t.load_r << fx, fy;
  t.load_l << fx, fy;
  return t;
}

}  // namespace manikin::test
