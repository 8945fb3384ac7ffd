#include <gtest/gtest.h>

#include <cmath>

#include "manikin/kinematics/markers.hpp"
#include "manikin/signal/filter.hpp"
#include "test_util.hpp"

using namespace manikin::signal;
using manikin::test::error_of;

TEST(Filter, ButterworthMatchesScipyDesign) {
  // scipy.signal.butter(2, 0.2) and butter(4, 0.1), printed by SciPy 1.17.
  const auto f2 = butterworth_lowpass(2, 0.2 * 50.0, 100.0);
  const double b2[] = {0.0674552738890719, 0.1349105477781438, 0.0674552738890719};
  const double a2[] = {1.0, -1.1429805025399011, 0.41280159809618877};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f2.b[i], b2[i], 1e-15);
    EXPECT_NEAR(f2.a[i], a2[i], 1e-14);
  }
  const auto f4 = butterworth_lowpass(4, 0.1 * 500.0, 1000.0);
  const double b4[] = {0.00041659920440659937, 0.0016663968176263975, 0.002499595226439596,
                       0.0016663968176263975, 0.00041659920440659937};
  const double a4[] = {1.0, -3.180638548874719, 3.8611943489942133, -2.112155355110969, 0.43826514226197977};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(f4.b[i], b4[i], 1e-16);
    EXPECT_NEAR(f4.a[i], a4[i], 1e-13);
  }
}

TEST(Filter, FiltfiltKeepsConstantsAndLinesAndRemovesHighFrequencies) {
  const auto f = butterworth_lowpass(4, 6.0, 100.0);
  RowMatrixXd x(200, 2);
  for (int t = 0; t < 200; ++t) {
    x(t, 0) = 3.0;  // a constant passes exactly (steady-state initial conditions, unit DC gain)
    x(t, 1) = std::sin(2 * M_PI * 1.0 * t / 100.0) + 0.5 * std::sin(2 * M_PI * 40.0 * t / 100.0);
  }
  const auto y = filtfilt(f, x);
  for (int t = 0; t < 200; ++t) EXPECT_NEAR(y(t, 0), x(t, 0), 1e-9);
  double worst = 0.0;
  for (int t = 20; t < 180; ++t) worst = std::max(worst, std::abs(y(t, 1) - std::sin(2 * M_PI * t / 100.0)));
  EXPECT_LT(worst, 0.01);
  EXPECT_NE(error_of([&] { butterworth_lowpass(4, 50.0, 100.0); }).find("below the Nyquist frequency 50 Hz"),
            std::string::npos);
  EXPECT_NE(error_of([&] { filtfilt(f, x.topRows(15)); }).find("needs more than 15"), std::string::npos);
}

TEST(Filter, DifferentiationIsExactForLowOrderPolynomials) {
  const double dt = 0.1;
  RowMatrixXd x(6, 1), cubic(6, 1);
  for (int t = 0; t < 6; ++t) {
    const double s = t * dt;
    x(t, 0) = 2.0 + 3.0 * s - 4.0 * s * s;
    cubic(t, 0) = s * s * s - s;
  }
  const auto d1 = differentiate(x, dt, 1);
  const auto d2 = differentiate(cubic, dt, 2);
  for (int t = 0; t < 6; ++t) {
    EXPECT_NEAR(d1(t, 0), 3.0 - 8.0 * t * dt, 1e-12);
    EXPECT_NEAR(d2(t, 0), 6.0 * t * dt, 1e-10);
  }
  EXPECT_NE(error_of([&] { differentiate(x.topRows(3), dt, 2); }).find("needs at least 4"),
            std::string::npos);
}

TEST(Markers, AnglesAndLengthsFromJointsAreUnwrapped) {
  using manikin::kinematics::chain_from_joints;
  RowMatrixXd joints(3, 6);
  joints << 0, 0, -1, 0.01, -1, 1.01,  //
      0, 0, -1, -0.01, -1, 0.99,       //
      0, 0, 1, 0, 1, 2;                //
  const auto c = chain_from_joints(joints);
  EXPECT_NEAR(c.theta(0, 0), M_PI - 0.01, 1e-4);
  EXPECT_NEAR(c.theta(1, 0), M_PI + 0.01, 1e-4);  // continues past π instead of jumping to −π
  EXPECT_NEAR(c.length(2, 1), 2.0, 1e-15);
  EXPECT_NE(error_of([&] { chain_from_joints(RowMatrixXd::Zero(2, 4)); }).find("coincide"),
            std::string::npos);
}
