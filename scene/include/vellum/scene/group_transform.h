#pragma once

// The one rule both renderers apply to a group's transform before drawing its content
// (issue #12): which groups are drawn, which draw nothing as SVG says, and which are left out
// with a RenderWarning because no renderer can draw them.

#include <cstdint>
#include <string>

#include "vellum/vector/transform.h"

namespace vellum {

/// How a renderer treats a group whose coordinates map to the output pixels through
/// `to_device` (view · … · group transform).
enum class GroupTransform : std::uint8_t {
    /// Finite, with a determinant a double holds as a normal number: drawn.
    kDrawable,
    /// Exactly singular (scale(0), a zero row or column, parallel axes): SVG renders nothing,
    /// so the group draws nothing and no warning is given.
    kSingular,
    /// A non-finite entry, or a determinant that overflows or underflows a double (155 nested
    /// scale(10), 90 nested viewports of 1/100 each): no finite inverse, which Cairo refuses
    /// (INVALID_MATRIX, once for the whole document) and GL's paint mapping needs, so the
    /// group is left out alone with a RenderWarning (group_transform_warning).
    kOutOfRange,
};

/// Classifies `to_device` (GroupTransform). The determinant is judged in long double (x86:
/// 15-bit exponent) so an underflow to zero in double is told apart from a true singularity.
GroupTransform classify_group_transform(const Transform& to_device);

/// The RenderWarning message for a kOutOfRange group: "group left out: its transform to the
/// output has determinant 1e+310, past what a double inverts".
std::string group_transform_warning(const Transform& to_device);

}  // namespace vellum
