#pragma once
/// @file
/// Body thicknesses and lengths as ratios to stature from the ANSUR II public release (Gordon et al. 2014,
/// *2012 Anthropometric Survey of U.S. Army Personnel*, NATICK/TR-15/007; 4082 men, 1986 women; public
/// domain), shipped as thickness/ansur2.csv and thickness/ansur2_lengths.csv (core/shipped_data.hpp; derived
/// by scripts/derive_ansur2_thickness.py, docs/anthropometry.md). Python: manikin.anthropometry.thicknesses,
/// length.
///
/// - Thicknesses (sagittal, m): a depth where the survey measures one (chest, abdomen, buttock, head
///   length), else the diameter of a circle of the measured circumference (thigh, lower_thigh, calf,
///   upper_arm: the flexed biceps, forearm: flexed).
/// - Lengths (m): eye_below_vertex (sitting height − eye height, sitting), hand_length (wrist crease to the
///   tip of the middle finger), iliac_crest_above_hip (iliocristale − trochanterion height, standing).
///
/// `sex`: "male" or "female"; `statistic`: "mean", "p5", "p50" or "p95" of the ratio (so "p95" is a thick
/// person for their height); `stature` in [0.5, 2.5] m. Bad arguments throw InvalidArgument naming them.

#include <map>
#include <string>
#include <string_view>

namespace manikin::body {

/// The ratio to stature of an ANSUR II thickness or length (`dimension`: a thickness or length above).
double ansur2_ratio(std::string_view dimension, std::string_view sex, std::string_view statistic = "p50");

/// Every thickness (name → m) of a person of `stature` (m): ratio × stature.
std::map<std::string, double> ansur2_thicknesses(std::string_view sex, double stature,
                                                 std::string_view statistic = "p50");

/// One length or thickness (m) of a person of `stature` (m): ratio × stature.
double ansur2_length(std::string_view dimension, std::string_view sex, double stature,
                     std::string_view statistic = "p50");

}  // namespace manikin::body
