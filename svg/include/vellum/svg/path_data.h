#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "vellum/vector/path.h"

namespace vellum {

/// The result of parsing SVG path data: the path up to the first error (SVG 1.1 F.2: render
/// up to, not including, the command in error), and the error if there was one.
struct PathDataResult {
    /// The path; nullopt when nothing before the error draws.
    std::optional<Path> path;
    /// Byte offset into the input of the first error, if any.
    std::optional<std::size_t> error_offset;
    /// What the error was; empty when none.
    std::string error;
};

/// Parses the complete SVG path-data grammar (SVG 1.1 §8.3 and SVG 2): absolute and relative
/// commands, implicit repeats, compact numbers ("1e2", ".5.5", "-.5-.5"), arc flags without
/// separators, S/T control-point reflection; arcs become cubics through PathBuilder.
PathDataResult parse_path_data(std::string_view d);

}  // namespace vellum
