#include "manikin/body/segment.hpp"

#include <cmath>
#include <cstdio>

#include "manikin/core/check.hpp"

namespace manikin::body {

void check_name(const std::string& name, std::string_view what) {
  if (name.empty()) throw InvalidArgument(std::string(what) + " is empty");
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof(code), "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      throw InvalidArgument(std::string(what) + " contains the control character " + code +
                            "; names must be printable text");
    }
}

void validate(const Segment& s) {
  check_name(s.name, "segment name");
  const std::string prefix = "segment '" + s.name + "': ";
  check_positive(s.length, prefix + "length");
  check_positive(s.mass, prefix + "mass");
  check_in_range(s.com, 0.0, 1.0, prefix + "com");
  if (s.gyration) {
    check_positive(*s.gyration, prefix + "gyration");
    if (!std::isfinite(s.inertia()))
      throw InvalidArgument(
          prefix + "the moment of inertia mass·(gyration·length)² overflows; the values are too large");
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
