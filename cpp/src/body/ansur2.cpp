#include "manikin/body/ansur2.hpp"

#include "manikin/core/check.hpp"
#include "manikin/core/shipped_data.hpp"

namespace manikin::body {
namespace {

void check_group(std::string_view sex, std::string_view statistic) {
  check_choice(sex, "sex", {"male", "female"});
  check_choice(statistic, "statistic", {"mean", "p5", "p50", "p95"});
}

void check_stature(double stature) {
  if (!(std::isfinite(stature) && stature >= 0.5 && stature <= 2.5))
    throw InvalidArgument("stature is " + format_number(stature) +
                          " m; expected a person's, in [0.5, 2.5] m");
}

/// The row of `dimension` for `sex` in a table whose name column is `key`, or -1.
long find_row(const CsvTable& t, std::string_view key, std::string_view dimension, std::string_view sex) {
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.cell(i, key) == dimension && t.cell(i, "sex") == sex) return static_cast<long>(i);
  return -1;
}

}  // namespace

double ansur2_ratio(std::string_view dimension, std::string_view sex, std::string_view statistic) {
  check_group(sex, statistic);
  const CsvTable& thickness = shipped_table("thickness/ansur2.csv");
  if (const long i = find_row(thickness, "thickness", dimension, sex); i >= 0)
    return thickness.number(static_cast<std::size_t>(i), statistic);
  const CsvTable& lengths = shipped_table("thickness/ansur2_lengths.csv");
  if (const long i = find_row(lengths, "dimension", dimension, sex); i >= 0)
    return lengths.number(static_cast<std::size_t>(i), statistic);
  std::string names;
  for (std::size_t i = 0; i < thickness.rows.size(); ++i)
    if (thickness.cell(i, "sex") == "male")
      names += (names.empty() ? "" : ", ") + thickness.cell(i, "thickness");
  for (std::size_t i = 0; i < lengths.rows.size(); ++i)
    if (lengths.cell(i, "sex") == "male") names += ", " + lengths.cell(i, "dimension");
  throw InvalidArgument("ANSUR II has no dimension '" + std::string(dimension) + "'; it has " + names);
}

std::map<std::string, double> ansur2_thicknesses(std::string_view sex, double stature,
                                                 std::string_view statistic) {
  check_group(sex, statistic);
  check_stature(stature);
  const CsvTable& t = shipped_table("thickness/ansur2.csv");
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.cell(i, "sex") == sex) out[t.cell(i, "thickness")] = t.number(i, statistic) * stature;
  return out;
}

double ansur2_length(std::string_view dimension, std::string_view sex, double stature,
                     std::string_view statistic) {
  const double ratio = ansur2_ratio(dimension, sex, statistic);
  check_stature(stature);
  return ratio * stature;
}

}  // namespace manikin::body
