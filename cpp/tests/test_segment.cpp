#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "manikin/body/segment.hpp"
#include "manikin/core/error.hpp"
#include "test_util.hpp"

using manikin::InvalidArgument;
using manikin::body::Segment;
using manikin::test::error_of;

TEST(Segment, InertiaFromRadiusOfGyration) {
  const Segment s{"thigh", 0.4, 8.0, 0.43, 0.323};
  EXPECT_DOUBLE_EQ(s.com_distance(), 0.172);
  EXPECT_DOUBLE_EQ(s.inertia(), 8.0 * (0.323 * 0.4) * (0.323 * 0.4));
  EXPECT_DOUBLE_EQ(s.inertia_proximal(), s.inertia() + 8.0 * 0.172 * 0.172);
}

TEST(Segment, MissingGyrationIsAnErrorOnlyWhenInertiaIsNeeded) {
  const Segment s{"torso", 0.5, 40.0, 0.38, std::nullopt};
  EXPECT_NO_THROW(validate(s));
  EXPECT_NE(error_of([&] { (void)s.inertia(); }).find("no radius of gyration"), std::string::npos);
}

TEST(Segment, ValidationNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([] { validate(Segment{"a", -1.0, 1.0, 0.5, {}}); }),
            "segment 'a': length is -1; it must be > 0");
  EXPECT_EQ(error_of([] { validate(Segment{"a", 0.0, 1.0, 0.5, {}}); }),
            "segment 'a': length is 0; it must be > 0");
  EXPECT_EQ(error_of([] { validate(Segment{"a", 1.0, 0.0, 0.5, {}}); }),
            "segment 'a': mass is 0; it must be > 0");
  EXPECT_EQ(error_of([] { validate(Segment{"a", 1.0, 1.0, 1.5, {}}); }),
            "segment 'a': com is 1.5; it must be in [0, 1]");
  EXPECT_EQ(error_of([&] { validate(Segment{"a", nan, 1.0, 0.5, {}}); }),
            "segment 'a': length is nan; it must be finite");
  EXPECT_EQ(error_of([&] { validate(Segment{"a", 1.0, inf, 0.5, {}}); }),
            "segment 'a': mass is inf; it must be finite");
  EXPECT_EQ(error_of([&] { validate(Segment{"a", 1.0, 1.0, 0.5, -0.2}); }),
            "segment 'a': gyration is -0.2; it must be > 0");
  EXPECT_EQ(error_of([] { validate(Segment{"", 1.0, 1.0, 0.5, {}}); }), "segment name is empty");
  EXPECT_EQ(error_of([] { validate(Segment{std::string("a\0b", 3), 1.0, 1.0, 0.5, {}}); }),
            "segment name contains the control character \\x00; names must be printable text");
}

TEST(Segment, ErrorsDeriveFromTheProjectBaseClass) {
  try {
    validate(Segment{"a", -1.0, 1.0, 0.5, {}});
    FAIL() << "no exception";
  } catch (const manikin::Error&) {
    SUCCEED();
  }
}
