// The group-transform rule both renderers share (scene/group_transform.h, issue #12).

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "vellum/scene/group_transform.h"

namespace vellum {
namespace {

TEST(GroupTransform, OrdinaryTransformsAreDrawable) {
    EXPECT_EQ(classify_group_transform(Transform()), GroupTransform::kDrawable);
    EXPECT_EQ(classify_group_transform(Transform::rotate(0.7) * Transform::scale(1e30, 1e-30)),
              GroupTransform::kDrawable);
    // 1e150 per axis: a determinant of 1e300 is still a double.
    EXPECT_EQ(classify_group_transform(Transform::scale(1e150, 1e150)), GroupTransform::kDrawable);
}

TEST(GroupTransform, ExactlySingularDrawsNothingWithoutAWarning) {
    EXPECT_EQ(classify_group_transform(Transform::scale(0.0, 1.0)), GroupTransform::kSingular);
    EXPECT_EQ(classify_group_transform(Transform(1, 2, 2, 4, 5, 6)), GroupTransform::kSingular);
}

TEST(GroupTransform, DeterminantPastADoubleIsOutOfRange) {
    // 155 nested scale(10): the determinant overflows.
    EXPECT_EQ(classify_group_transform(Transform::scale(1e155, 1e155)),
              GroupTransform::kOutOfRange);
    // 90 nested viewports of 1/100: it underflows to zero, which is not a true singularity.
    EXPECT_EQ(classify_group_transform(Transform::scale(1e-180, 1e-180)),
              GroupTransform::kOutOfRange);
    // Subnormal: Cairo would accept it and then fail on the inverse's first use.
    EXPECT_EQ(classify_group_transform(Transform::scale(1e-155, 1e-155)),
              GroupTransform::kOutOfRange);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(classify_group_transform(Transform(1, 0, 0, 1, nan, 0)), GroupTransform::kOutOfRange);
}

TEST(GroupTransform, TheWarningNamesTheDeterminant) {
    EXPECT_EQ(group_transform_warning(Transform::scale(1e155, 1e155)),
              "group left out: its transform to the output has determinant 1e+310, past what a "
              "double inverts");
}

}  // namespace
}  // namespace vellum
