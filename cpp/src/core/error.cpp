#include <charconv>
#include <cmath>
#include <string>

#include "manikin/core/check.hpp"

namespace manikin {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void check_finite(double value, std::string_view name) {
  if (!std::isfinite(value))
    throw InvalidArgument(std::string(name) + " is " + format_number(value) + "; it must be finite");
}

void check_positive(double value, std::string_view name) {
  check_finite(value, name);
  if (!(value > 0.0))
    throw InvalidArgument(std::string(name) + " is " + format_number(value) + "; it must be > 0");
}

void check_in_range(double value, double lo, double hi, std::string_view name) {
  check_finite(value, name);
  if (value < lo || value > hi)
    throw InvalidArgument(std::string(name) + " is " + format_number(value) + "; it must be in [" +
                          format_number(lo) + ", " + format_number(hi) + "]");
}

void check_count(long long value, long long lo, long long hi, std::string_view name) {
  if (value < lo || value > hi)
    throw InvalidArgument(std::string(name) + " is " + std::to_string(value) + "; it must be in [" +
                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void check_choice(std::string_view value, std::string_view name,
                  std::initializer_list<std::string_view> choices) {
  for (const auto c : choices)
    if (value == c) return;
  std::string list;
  for (const auto c : choices) list += (list.empty() ? "'" : ", '") + std::string(c) + "'";
  throw InvalidArgument(std::string(name) + " is '" + std::string(value) + "'; expected one of [" + list +
                        "]");
}

}  // namespace manikin
