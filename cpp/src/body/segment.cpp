#include "manikin/body/segment.hpp"

#include <cmath>

#include "manikin/core/check.hpp"

namespace manikin::body {

void validate(const Segment& s) {
  if (s.name.empty()) throw InvalidArgument("segment name is empty");
  const std::string prefix = "segment '" + s.name + "': ";
  check_positive(s.length, prefix + "length");
  check_positive(s.mass, prefix + "mass");
  check_in_range(s.com, 0.0, 1.0, prefix + "com");
  if (s.gyration) {
    check_positive(*s.gyration, prefix + "gyration");
    if (!std::isfinite(s.inertia()))
      throw InvalidArgument(prefix + "the moment of inertia mass·(gyration·length)² overflows; the values are too large");
  }
}

double Segment::inertia() const {
  if (!gyration)
    throw InvalidArgument("segment '" + name +
                          "' has no radius of gyration, so its moment of inertia is unknown; give one "
                          "(gyration, fraction of length) or use a table that has it");
  const double k = *gyration * length;
  return mass * k * k;
}

double Segment::inertia_proximal() const {
  const double r = com_distance();
  return inertia() + mass * r * r;
}

}  // namespace manikin::body
