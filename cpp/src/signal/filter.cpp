#include "manikin/signal/filter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "manikin/core/check.hpp"

namespace manikin::signal {
namespace {

using Complex = std::complex<double>;

/// Coefficients of the monic polynomial with the given roots, highest power first (numpy.poly).
std::vector<Complex> poly(const std::vector<Complex>& roots) {
  std::vector<Complex> c{1.0};
  for (const Complex& r : roots) {
    std::vector<Complex> next(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i] += c[i];
      next[i + 1] -= r * c[i];
    }
    c = std::move(next);
  }
  return c;
}

/// Direct form II transposed, in place over `y` (scipy.signal.lfilter with initial state zi).
void lfilter(const Eigen::VectorXd& b, const Eigen::VectorXd& a, std::vector<double>& y, Eigen::VectorXd z) {
  const Eigen::Index n = b.size() - 1;
  for (double& v : y) {
    const double x = v;
    const double out = b[0] * x + (n > 0 ? z[0] : 0.0);
    for (Eigen::Index i = 0; i + 1 < n; ++i) z[i] = b[i + 1] * x - a[i + 1] * out + z[i + 1];
    if (n > 0) z[n - 1] = b[n] * x - a[n] * out;
    v = out;
  }
}

}  // namespace

FilterCoefficients butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 1 || order > 10)
    throw InvalidArgument("order is " + std::to_string(order) + "; it must be 1 to 10");
  check_positive(sample_rate_hz, "sample rate");
  check_positive(cutoff_hz, "cutoff_hz");
  const double nyquist = sample_rate_hz / 2.0;
  if (!(cutoff_hz < nyquist))
    throw InvalidArgument("cutoff_hz is " + format_number(cutoff_hz) +
                          "; it must be below the Nyquist frequency " + format_number(nyquist) +
                          " Hz of a signal sampled at " + format_number(sample_rate_hz) + " Hz");
  const double wn = cutoff_hz / nyquist;
  const double pi = std::acos(-1.0);
  // Analog prototype poles (scipy.signal.buttap), pre-warped to the cutoff, then the bilinear transform with
  // fs = 2 (scipy's normalisation).
  const double warped = 4.0 * std::tan(pi * wn / 2.0);
  std::vector<Complex> poles, zeros(static_cast<std::size_t>(order), Complex(-1.0, 0.0));
  Complex gain = std::pow(warped, order);
  Complex denominator = 1.0;
  for (int m = -order + 1; m < order; m += 2) {
    const Complex p = -std::exp(Complex(0.0, pi * m / (2.0 * order))) * warped;
    poles.push_back((4.0 + p) / (4.0 - p));
    denominator *= (4.0 - p);
  }
  gain /= denominator;
  const auto bz = poly(zeros), az = poly(poles);
  FilterCoefficients f;
  f.b.resize(order + 1);
  f.a.resize(order + 1);
  for (int i = 0; i <= order; ++i) {
    f.b[i] = (gain.real() * bz[static_cast<std::size_t>(i)]).real();
    f.a[i] = az[static_cast<std::size_t>(i)].real();
  }
  return f;
}

RowMatrixXd filtfilt(const FilterCoefficients& f, const Eigen::Ref<const RowMatrixXd>& x) {
  const Eigen::Index n = f.a.size();
  if (f.b.size() != n || n < 1 || f.a[0] != 1.0)
    throw InvalidArgument("filter coefficients must have equal lengths and a[0] = 1");
  check_all_finite(x, "signal");
  const Eigen::Index edge = 3 * n, frames = x.rows();
  if (frames <= edge)
    throw InvalidArgument("the signal has " + std::to_string(frames) +
                          " samples; a zero-lag filter of order " + std::to_string(n - 1) +
                          " needs more than " + std::to_string(edge) + " (it extends each end by that many)");
  // Steady-state initial conditions (scipy.signal.lfilter_zi): (I − companion(a)ᵀ) zi = b[1:] − a[1:] b[0].
  Eigen::VectorXd zi = Eigen::VectorXd::Zero(n - 1);
  if (n > 1) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n - 1, n - 1);
    for (Eigen::Index j = 0; j < n - 1; ++j) m(j, 0) += f.a[j + 1];  // −companionᵀ: first column −(−a)
    for (Eigen::Index j = 0; j + 1 < n - 1; ++j) m(j, j + 1) -= 1.0;
    const Eigen::VectorXd rhs = f.b.tail(n - 1) - f.a.tail(n - 1) * f.b[0];
    zi = m.partialPivLu().solve(rhs);
  }
  RowMatrixXd out(frames, x.cols());
  std::vector<double> ext(static_cast<std::size_t>(frames + 2 * edge));
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double first = x(0, c), last = x(frames - 1, c);
    for (Eigen::Index i = 0; i < edge; ++i) ext[static_cast<std::size_t>(i)] = 2.0 * first - x(edge - i, c);
    for (Eigen::Index i = 0; i < frames; ++i) ext[static_cast<std::size_t>(edge + i)] = x(i, c);
    for (Eigen::Index i = 0; i < edge; ++i)
      ext[static_cast<std::size_t>(edge + frames + i)] = 2.0 * last - x(frames - 2 - i, c);
    lfilter(f.b, f.a, ext, zi * ext.front());
    std::reverse(ext.begin(), ext.end());
    lfilter(f.b, f.a, ext, zi * ext.front());
    std::reverse(ext.begin(), ext.end());
    for (Eigen::Index i = 0; i < frames; ++i) out(i, c) = ext[static_cast<std::size_t>(edge + i)];
  }
  check_result_finite(out, "filtered signal");
  return out;
}

RowMatrixXd differentiate(const Eigen::Ref<const RowMatrixXd>& x, double dt, int derivative) {
  check_positive(dt, "dt");
  check_all_finite(x, "signal");
  const Eigen::Index t = x.rows();
  if (derivative != 1 && derivative != 2)
    throw InvalidArgument("derivative is " + std::to_string(derivative) + "; it must be 1 or 2");
  const Eigen::Index needed = derivative == 1 ? 3 : 4;
  if (t < needed)
    throw InvalidArgument("the signal has " + std::to_string(t) + " samples; derivative " +
                          std::to_string(derivative) + " needs at least " + std::to_string(needed));
  RowMatrixXd d(t, x.cols());
  if (derivative == 1) {
    d.row(0) = (-3.0 * x.row(0) + 4.0 * x.row(1) - x.row(2)) / (2.0 * dt);
    for (Eigen::Index i = 1; i + 1 < t; ++i) d.row(i) = (x.row(i + 1) - x.row(i - 1)) / (2.0 * dt);
    d.row(t - 1) = (3.0 * x.row(t - 1) - 4.0 * x.row(t - 2) + x.row(t - 3)) / (2.0 * dt);
  } else {
    const double h2 = dt * dt;
    d.row(0) = (2.0 * x.row(0) - 5.0 * x.row(1) + 4.0 * x.row(2) - x.row(3)) / h2;
    for (Eigen::Index i = 1; i + 1 < t; ++i) d.row(i) = (x.row(i + 1) - 2.0 * x.row(i) + x.row(i - 1)) / h2;
    d.row(t - 1) = (2.0 * x.row(t - 1) - 5.0 * x.row(t - 2) + 4.0 * x.row(t - 3) - x.row(t - 4)) / h2;
  }
  check_result_finite(d, "derivative");
  return d;
}

}  // namespace manikin::signal
