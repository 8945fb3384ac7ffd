#pragma once
/// @file
/// The revised NIOSH lifting equation (Waters, Putz-Anderson, Garg & Fine 1993, Ergonomics 36:749; the
/// Applications Manual, DHHS (NIOSH) Pub. 94-110, 1994, revised 2021; public domain):
///
///   RWL = LC · HM · VM · DM · AM · FM · CM,   LI = load / RWL,
///
/// metric: LC = 23 kg, HM = 25/H, VM = 1 − 0.003 |V − 75|, DM = 0.82 + 4.5/D (H, V, D in cm);
/// U.S.:   LC = 51 lb, HM = 10/H, VM = 1 − 0.0075 |V − 30|, DM = 0.82 + 1.8/D (in);
/// both:   AM = 1 − 0.0032 A (A in degrees), FM and CM from the manual's Tables 5 and 7.
///
/// The multipliers are continuous (no binning). The manual's limits: H below 25 cm (10 in) counts as 25
/// (HM = 1), above 63 cm (25 in) HM = 0; V above 175 cm (70 in) VM = 0 (V < 0 is refused); D below 25 cm
/// (10 in) counts as 25 (DM = 1), above 175 cm (70 in) DM = 0; A above 135° AM = 0; F above 15 lifts/min
/// FM = 0; F below 0.2 lifts/min counts as 0.2. A multiplier of 0 makes the RWL 0 and the LI infinite:
/// the task lies outside the equation's range, and LiftingResult::outside says which variable put it there.
///
/// Inputs are SI (m, rad, kg) whatever the units of the equation; the U.S. form converts them to inches
/// and pounds exactly, and its RWL is given back in kg.

#include <string>
#include <vector>

#include "manikin/core/fields.hpp"

namespace manikin::ergonomics {

enum class Coupling { good, fair, poor };
/// The manual's work durations: ≤ 1 h (then recovery), 1–2 h, 2–8 h of lifting.
enum class LiftingDuration { short_duration, moderate_duration, long_duration };
enum class LiftingUnits { metric, us };

/// One lift at one end (origin or destination) of a lifting task.
struct LiftingTask {
  double mass = 0.0;              ///< the object's mass, kg
  double horizontal = 0.25;       ///< H: the hands from the midpoint between the ankles, m
  double vertical = 0.75;         ///< V: the hands above the floor, m
  double travel = 0.25;           ///< D: the vertical travel of the lift, origin to destination, m
  double asymmetry = 0.0;         ///< A: the asymmetry angle, rad
  double lifts_per_minute = 0.2;  ///< F: the frequency, lifts/min (averaged over 15 min)
  LiftingDuration duration = LiftingDuration::short_duration;
  Coupling coupling = Coupling::good;
};

struct LiftingResult {
  double hm = 0, vm = 0, dm = 0, am = 0, fm = 0, cm = 0;  ///< the multipliers
  double firwl = 0;                                       ///< the frequency-independent RWL (FM = 1), kg
  double rwl = 0;                                         ///< the recommended weight limit, kg
  double li = 0;        ///< the lifting index, load / RWL (infinite when the RWL is 0)
  std::string outside;  ///< the variables outside the equation's range (a multiplier of 0), "" if none
};

/// Every field of LiftingTask, once: name, member, meaning (units); the binding's attributes, pickling and
/// repr read this list.
template <class Visit>
void for_each_lifting_task_field(Visit&& visit) {
  using T = LiftingTask;
  visit("mass", &T::mass, "the object's mass, kg");
  visit("horizontal", &T::horizontal, "H: the hands from the midpoint between the ankles, m");
  visit("vertical", &T::vertical, "V: the hands above the floor, m");
  visit("travel", &T::travel, "D: the vertical travel of the lift, m");
  visit("asymmetry", &T::asymmetry, "A: the asymmetry angle, rad");
  visit("lifts_per_minute", &T::lifts_per_minute, "F: the frequency, lifts/min");
  visit("duration", &T::duration, "the work duration (short, moderate, long)");
  visit("coupling", &T::coupling, "the hand-to-object coupling (good, fair, poor)");
}

/// Every field of LiftingResult, once, with its layout, group and meaning (units): the binding's attributes,
/// pickling and table read this list.
template <class Visit>
void for_each_lifting_result_field(Visit&& visit) {
  using R = LiftingResult;
  using L = FieldLayout;
  visit("hm", &R::hm, L::value, "multipliers", "the horizontal multiplier");
  visit("vm", &R::vm, L::value, "multipliers", "the vertical multiplier");
  visit("dm", &R::dm, L::value, "multipliers", "the distance multiplier");
  visit("am", &R::am, L::value, "multipliers", "the asymmetric multiplier");
  visit("fm", &R::fm, L::value, "multipliers", "the frequency multiplier");
  visit("cm", &R::cm, L::value, "multipliers", "the coupling multiplier");
  visit("firwl", &R::firwl, L::value, "result", "the frequency-independent RWL (FM = 1), kg");
  visit("rwl", &R::rwl, L::value, "result", "the recommended weight limit, kg");
  visit("li", &R::li, L::value, "result", "the lifting index, load / RWL");
  visit("outside", &R::outside, L::value, "result", "the variables outside the equation's range, '' if none");
}

/// The frequency multiplier of the manual's Table 5 for `lifts_per_minute`, a duration and whether the
/// hands are low (V below 75 cm / 30 in). Between the table's frequencies it takes the next higher one
/// (the smaller multiplier), unless `interpolate`, which interpolates linearly between the two.
double frequency_multiplier(double lifts_per_minute, LiftingDuration duration, bool low,
                            bool interpolate = false);

/// The coupling multiplier of the manual's Table 7.
double coupling_multiplier(Coupling coupling, bool low);

/// The RWL and LI of one lift. Throws InvalidArgument for a non-finite or negative input, or V < 0.
LiftingResult lifting_equation(const LiftingTask& task, LiftingUnits units = LiftingUnits::metric,
                               bool interpolate_frequency = false);

/// A multi-task job (the manual's §2.4): per task the frequency-independent RWL (FM = 1), the single-task
/// RWL, their lifting indices, and the composite lifting index of the job.
struct CompositeLifting {
  std::vector<double> firwl, strwl, fili, stli;  ///< kg, kg, 1, 1: per task, in the order given
  std::vector<int> order;                        ///< the tasks by decreasing STLI (the CLI's order)
  double cli = 0;                                ///< CLI = STLI₁ + Σ_k FILI_k (1/FM_{1..k} − 1/FM_{1..k−1})
};

/// Every field of CompositeLifting, once, with its meaning (units): the binding's attributes and pickling
/// read this list (the per-task vectors are arrays; its table has a row per task).
template <class Visit>
void for_each_composite_lifting_field(Visit&& visit) {
  using R = CompositeLifting;
  using L = FieldLayout;
  visit("firwl", &R::firwl, L::array, "tasks", "per task, the frequency-independent RWL, kg");
  visit("strwl", &R::strwl, L::array, "tasks", "per task, the single-task RWL, kg");
  visit("fili", &R::fili, L::array, "tasks", "per task, the frequency-independent lifting index");
  visit("stli", &R::stli, L::array, "tasks", "per task, the single-task lifting index");
  visit("order", &R::order, L::array, "tasks", "the tasks by decreasing STLI");
  visit("cli", &R::cli, L::value, "result", "the composite lifting index");
}

/// The composite lifting index of tasks done in one job (each task's load, geometry, frequency, coupling;
/// every task of one duration). Each task at its significant end is the caller's (give that end's geometry).
/// FM_{1..k} is the frequency multiplier at the sum of the frequencies of the k most stressful tasks, in the
/// low-hands column (V < 75 cm / 30 in) when any of those k tasks has its hands low (the smaller multiplier).
CompositeLifting composite_lifting_index(const std::vector<LiftingTask>& tasks,
                                         LiftingUnits units = LiftingUnits::metric,
                                         bool interpolate_frequency = false);

}  // namespace manikin::ergonomics
