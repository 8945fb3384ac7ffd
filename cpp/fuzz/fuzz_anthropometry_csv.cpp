// libFuzzer target for the anthropometric-table parser and the scaling that follows it. Any input must either
// parse into a valid table or raise manikin::Error (ParseError); any other exception, a crash, a sanitizer
// report or a non-finite scaled segment is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "manikin/body/anthropometry.hpp"
#include "manikin/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manikin::body;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  AnthropometricTable table;
  try {
    table = parse_table_csv(text, "fuzz.csv");
  } catch (const manikin::Error&) {
    return 0;
  }
  for (const bool subject : {false, true}) {
    ScaleOptions options;
    if (subject) {
      options.mass = 70.0;
      options.stature = 1.75;
    }
    try {
      for (const auto& s : scale(table, options)) {
        validate(s);
        if (!std::isfinite(s.length) || !std::isfinite(s.mass)) std::abort();
      }
    } catch (const manikin::Error&) {
    }
  }
  return 0;
}
