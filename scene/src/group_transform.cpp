#include "vellum/scene/group_transform.h"

#include <cfloat>
#include <cmath>
#include <cstdio>

namespace vellum {

GroupTransform classify_group_transform(const Transform& to_device) {
    if (!to_device.is_finite()) return GroupTransform::kOutOfRange;
    // Exact enough for the question asked: the products of two doubles cannot overflow or
    // underflow in long double's range (±1e4932), so zero here means singular in fact.
    const long double exact = static_cast<long double>(to_device.a()) * to_device.d() -
                              static_cast<long double>(to_device.b()) * to_device.c();
    if (exact == 0.0L) return GroupTransform::kSingular;
    const double det = to_device.determinant();
    // DBL_MIN: below it the inverse's entries (adjugate / det) overflow or lose their
    // precision; Cairo's own test is only det ≠ 0 and finite, which a subnormal passes and its
    // inverse then fails on the first pattern matrix.
    if (!std::isfinite(det) || std::fabs(det) < DBL_MIN) return GroupTransform::kOutOfRange;
    return GroupTransform::kDrawable;
}

std::string group_transform_warning(const Transform& to_device) {
    char buf[160];
    if (!to_device.is_finite()) {
        std::snprintf(buf, sizeof buf, "group left out: its transform to the output is not finite");
    } else {
        const long double det = static_cast<long double>(to_device.a()) * to_device.d() -
                                static_cast<long double>(to_device.b()) * to_device.c();
        std::snprintf(buf, sizeof buf,
                      "group left out: its transform to the output has determinant %.3Lg, "
                      "past what a double inverts",
                      det);
    }
    return buf;
}

}  // namespace vellum
