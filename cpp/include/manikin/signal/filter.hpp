#pragma once
/// @file
/// Zero-lag low-pass filtering and numerical differentiation of sampled signals (for marker data): signal
/// processing, its own room (the dynamics read its results, nothing in it is mechanics).
///
/// manikin.lowpass runs butterworth_lowpass_sections and sosfiltfilt (second-order sections, sound at low
/// cutoffs); the transfer-function pair below is kept for the record (it loses its gain at low cutoffs).
///
/// butterworth_lowpass designs the digital Butterworth filter that scipy.signal.butter(order, cutoff /
/// (rate / 2)) designs (analog prototype, pre-warped bilinear transform). filtfilt runs it forward and
/// backward as scipy.signal.filtfilt(b, a, x, axis=0) does with its defaults: odd extension of 3·(order+1)
/// samples at each end, initial states from lfilter_zi scaled by the first sample of each pass. A signal
/// must be longer than that extension.

#include <Eigen/Core>

#include "manikin/core/math.hpp"

namespace manikin::signal {

using manikin::RowMatrixXd;

/// Transfer-function coefficients, a[0] = 1.
struct FilterCoefficients {
  Eigen::VectorXd b, a;
};

/// Low-pass Butterworth of `order` (1..10) with cutoff `cutoff_hz` for a signal sampled at `sample_rate_hz`.
/// Throws InvalidArgument unless 0 < cutoff < rate / 2 (the Nyquist frequency).
FilterCoefficients butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz);

/// Zero-phase filtering of each column of x (T × K, T samples). Throws InvalidArgument when T is not
/// larger than the 3·max(len(a), len(b)) samples of edge extension, or x is not finite.
RowMatrixXd filtfilt(const FilterCoefficients& filter, const Eigen::Ref<const RowMatrixXd>& x);

/// The smallest cutoff, as a fraction of the Nyquist frequency, that butterworth_lowpass_sections takes:
/// below it a section's denominator, 1 + a1 + a2 ≈ (π wn / 2)², loses its digits to cancellation (its terms
/// are of order 1) and the filter's gain at 0 Hz drifts from 1 by more than 1e-6 (tests/test_kinetics.py
/// measures it over the whole allowed range). A lower cutoff wants a lower sample rate (decimate first).
inline constexpr double min_normalized_cutoff = 1e-4;

/// Second-order sections (scipy.signal.butter(..., output="sos")): one row [b0, b1, b2, 1, a1, a2] per
/// section, cascaded; the gain in the first section; an odd order's real pole in a first-order section.
using SecondOrderSections = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

/// The Butterworth low-pass of butterworth_lowpass as second-order sections, numerically sound at low
/// cutoffs where the transfer function's coefficients are not (its gain at 0 Hz was 0.925 at wn = 1e-4).
/// Throws InvalidArgument unless 1 <= order <= 10 and min_normalized_cutoff <= cutoff / (rate / 2) < 1.
SecondOrderSections butterworth_lowpass_sections(int order, double cutoff_hz, double sample_rate_hz);

/// Zero-phase filtering of each column of x (T × K) by the sections, as scipy.signal.sosfiltfilt(sos, x,
/// axis=0) with its defaults: odd extension of 3·(2·sections + 1 − min(#b2 = 0, #a2 = 0)) samples at each
/// end (3·(order + 1) for a Butterworth), initial states from sosfilt_zi scaled by the first sample of each
/// pass. Throws InvalidArgument when T is not larger than the extension, or x is not finite.
RowMatrixXd sosfiltfilt(const SecondOrderSections& sections, const Eigen::Ref<const RowMatrixXd>& x);

/// First (derivative = 1) or second (2) time derivative of each column of x (T × K), sampled every dt s:
/// central differences inside, second-order one-sided differences at the ends (T ≥ 3 for the first
/// derivative, T ≥ 4 for the second). Equal to numpy.gradient(x, dt, axis=0, edge_order=2) for the first.
RowMatrixXd differentiate(const Eigen::Ref<const RowMatrixXd>& x, double dt, int derivative);

}  // namespace manikin::signal
