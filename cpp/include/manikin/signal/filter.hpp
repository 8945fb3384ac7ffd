#pragma once
/// @file
/// Zero-lag low-pass filtering and numerical differentiation of sampled signals (for marker data): signal
/// processing, its own room (the dynamics read its results, nothing in it is mechanics).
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

/// First (derivative = 1) or second (2) time derivative of each column of x (T × K), sampled every dt s:
/// central differences inside, second-order one-sided differences at the ends (T ≥ 3 for the first
/// derivative, T ≥ 4 for the second). Equal to numpy.gradient(x, dt, axis=0, edge_order=2) for the first.
RowMatrixXd differentiate(const Eigen::Ref<const RowMatrixXd>& x, double dt, int derivative);

}  // namespace manikin::signal
