#include "manikin/ergonomics/lifting_equation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "manikin/core/check.hpp"
#include "manikin/core/math.hpp"

namespace manikin::ergonomics {
namespace {

// The Applications Manual's Table 5 (DHHS (NIOSH) Pub. 94-110): rows by lifts/min, columns ≤ 1 h (V < 75 cm,
// V ≥ 75 cm), ≤ 2 h (...), ≤ 8 h (...). Provenance: docs/ergonomics.md.
constexpr std::array<double, 17> fm_frequencies{0.2, 0.5, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
constexpr std::array<std::array<double, 6>, 17> fm_table{{
    {1.00, 1.00, 0.95, 0.95, 0.85, 0.85},
    {0.97, 0.97, 0.92, 0.92, 0.81, 0.81},
    {0.94, 0.94, 0.88, 0.88, 0.75, 0.75},
    {0.91, 0.91, 0.84, 0.84, 0.65, 0.65},
    {0.88, 0.88, 0.79, 0.79, 0.55, 0.55},
    {0.84, 0.84, 0.72, 0.72, 0.45, 0.45},
    {0.80, 0.80, 0.60, 0.60, 0.35, 0.35},
    {0.75, 0.75, 0.50, 0.50, 0.27, 0.27},
    {0.70, 0.70, 0.42, 0.42, 0.22, 0.22},
    {0.60, 0.60, 0.35, 0.35, 0.18, 0.18},
    {0.52, 0.52, 0.30, 0.30, 0.00, 0.15},
    {0.45, 0.45, 0.26, 0.26, 0.00, 0.13},
    {0.41, 0.41, 0.00, 0.23, 0.00, 0.00},
    {0.37, 0.37, 0.00, 0.21, 0.00, 0.00},
    {0.00, 0.34, 0.00, 0.00, 0.00, 0.00},
    {0.00, 0.31, 0.00, 0.00, 0.00, 0.00},
    {0.00, 0.28, 0.00, 0.00, 0.00, 0.00},
}};

constexpr double inch = 0.0254;       // m
constexpr double pound = 0.45359237;  // kg

/// cm or in per m: the equation's own unit of length.
double per_metre(LiftingUnits units) { return units == LiftingUnits::us ? 1.0 / inch : 100.0; }

/// The hands below knuckle height (V < 75 cm / 30 in): the low column of Tables 5 and 7.
bool hands_low(double vertical, LiftingUnits units) {
  return vertical * per_metre(units) < (units == LiftingUnits::us ? 30.0 : 75.0);
}

int column(LiftingDuration d, bool low) {
  const int base = d == LiftingDuration::short_duration ? 0 : d == LiftingDuration::moderate_duration ? 2 : 4;
  return base + (low ? 0 : 1);
}

void check_task(const LiftingTask& t) {
  for (auto [v, name] :
       {std::pair{t.mass, "mass"}, std::pair{t.horizontal, "horizontal"}, std::pair{t.vertical, "vertical"},
        std::pair{t.travel, "travel"}, std::pair{t.asymmetry, "asymmetry"},
        std::pair{t.lifts_per_minute, "lifts_per_minute"}}) {
    check_finite(v, name);
    if (v < 0) throw InvalidArgument(std::string(name) + " is " + format_number(v) + "; it must be >= 0");
  }
}

}  // namespace

double frequency_multiplier(double f, LiftingDuration duration, bool low, bool interpolate) {
  check_finite(f, "lifts_per_minute");
  if (f < 0) throw InvalidArgument("lifts_per_minute is " + format_number(f) + "; it must be >= 0");
  const int c = column(duration, low);
  if (f <= fm_frequencies.front()) return fm_table.front()[c];
  if (f > fm_frequencies.back()) return 0.0;
  std::size_t i = 1;
  while (fm_frequencies[i] < f) ++i;  // fm_frequencies[i - 1] < f <= fm_frequencies[i]
  if (!interpolate || f == fm_frequencies[i]) return fm_table[i][c];
  const double u = (f - fm_frequencies[i - 1]) / (fm_frequencies[i] - fm_frequencies[i - 1]);
  return fm_table[i - 1][c] + u * (fm_table[i][c] - fm_table[i - 1][c]);
}

double coupling_multiplier(Coupling coupling, bool low) {
  switch (coupling) {
    case Coupling::good:
      return 1.00;
    case Coupling::fair:
      return low ? 0.95 : 1.00;
    case Coupling::poor:
      return 0.90;
  }
  return 0.90;
}

LiftingResult lifting_equation(const LiftingTask& t, LiftingUnits units, bool interpolate) {
  check_task(t);
  const bool us = units == LiftingUnits::us;
  // the equation's own units: cm or in
  const double length = per_metre(units);
  const double H = t.horizontal * length, V = t.vertical * length, D = t.travel * length;
  const double A = t.asymmetry / deg;
  const double h_min = us ? 10 : 25, h_max = us ? 25 : 63, v_max = us ? 70 : 175, v_knuckle = us ? 30 : 75;
  const double d_min = us ? 10 : 25, d_max = us ? 70 : 175;
  LiftingResult r;
  std::string outside;
  auto note = [&](const std::string& s) { outside += (outside.empty() ? "" : "; ") + s; };
  r.hm = H > h_max ? 0.0 : (us ? 10.0 : 25.0) / std::max(H, h_min);
  if (H > h_max) note("H " + format_number(H) + (us ? " in" : " cm") + " > " + format_number(h_max));
  r.vm = V > v_max ? 0.0 : 1.0 - (us ? 0.0075 : 0.003) * std::abs(V - v_knuckle);
  if (V > v_max) note("V " + format_number(V) + (us ? " in" : " cm") + " > " + format_number(v_max));
  r.dm = D > d_max ? 0.0 : 0.82 + (us ? 1.8 : 4.5) / std::max(D, d_min);
  if (D > d_max) note("D " + format_number(D) + (us ? " in" : " cm") + " > " + format_number(d_max));
  r.am = A > 135.0 ? 0.0 : 1.0 - 0.0032 * A;
  if (A > 135.0) note("A " + format_number(A) + " deg > 135");
  const bool low = hands_low(t.vertical, units);
  r.fm = frequency_multiplier(t.lifts_per_minute, t.duration, low, interpolate);
  if (r.fm == 0.0)
    note("F " + format_number(t.lifts_per_minute) + " lifts/min beyond Table 5 for this duration and height");
  r.cm = coupling_multiplier(t.coupling, low);
  const double lc = us ? 51.0 * pound : 23.0;  // kg
  r.firwl = lc * r.hm * r.vm * r.dm * r.am * r.cm;
  r.rwl = r.firwl * r.fm;
  r.li = r.rwl > 0 ? t.mass / r.rwl : std::numeric_limits<double>::infinity();
  r.outside = outside;
  return r;
}

CompositeLifting composite_lifting_index(const std::vector<LiftingTask>& tasks, LiftingUnits units,
                                         bool interpolate) {
  if (tasks.empty()) throw InvalidArgument("tasks is empty; a job has at least one lifting task");
  for (const auto& t : tasks)
    if (t.duration != tasks.front().duration)
      throw InvalidArgument(
          "the tasks have different durations; the tasks of one job share the job's duration");
  const std::size_t n = tasks.size();
  CompositeLifting out;
  std::vector<bool> low(n);
  for (std::size_t k = 0; k < n; ++k) {
    const LiftingTask& one = tasks[k];
    const LiftingResult st = lifting_equation(one, units, interpolate);
    low[k] = hands_low(one.vertical, units);
    out.strwl.push_back(st.rwl);
    out.stli.push_back(st.li);
    out.firwl.push_back(st.firwl);
    out.fili.push_back(st.firwl > 0 ? one.mass / st.firwl : std::numeric_limits<double>::infinity());
  }
  out.order.resize(n);
  std::iota(out.order.begin(), out.order.end(), 0);
  std::stable_sort(out.order.begin(), out.order.end(),
                   [&](int a, int b) { return out.stli[a] > out.stli[b]; });
  const int first = out.order.front();
  out.cli = out.stli[first];
  double f = tasks[first].lifts_per_minute;
  bool any_low = low[first];
  double fm_before = frequency_multiplier(f, tasks[first].duration, any_low, interpolate);
  for (std::size_t k = 1; k < n && std::isfinite(out.cli); ++k) {
    const int j = out.order[k];
    f += tasks[j].lifts_per_minute;
    any_low = any_low || low[j];
    const double fm = frequency_multiplier(f, tasks[j].duration, any_low, interpolate);
    // beyond Table 5 (FM = 0) the job is outside the equation: the index is infinite
    out.cli = fm > 0 && fm_before > 0 ? out.cli + out.fili[j] * (1.0 / fm - 1.0 / fm_before)
                                      : std::numeric_limits<double>::infinity();
    fm_before = fm;
  }
  return out;
}

}  // namespace manikin::ergonomics
