#pragma once

#include <variant>

#include "vellum/fill/color.h"

namespace vellum {

/// A single colour everywhere.
struct SolidPaint {
    /// Default: opaque black.
    Color color;
    friend bool operator==(const SolidPaint&, const SolidPaint&) = default;
};

/// What fills a shape or a stroke. Gradients, patterns and hatches join this variant as they
/// land (issue #4).
using Paint = std::variant<SolidPaint>;

}  // namespace vellum
