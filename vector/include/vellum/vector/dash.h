#pragma once

#include <optional>
#include <span>
#include <vector>

#include "vellum/vector/path.h"

namespace vellum {

/// Normalises an SVG dash array: returns the even-length pattern, or an empty vector when the
/// array means "solid" (empty, any negative value, or a zero sum). Odd arrays repeat once.
std::vector<float> normalize_dashes(std::span<const float> dashes);

/// Cuts `path` into its dashes. `dashes` must be normalised (even length, non-negative, positive
/// sum). The pattern starts `offset` into the period (negative or larger offsets wrap), restarts
/// at each subpath, follows the true curve length (curves are cut at the parameter of the exact
/// arc length within `tolerance`), and a dash that runs over the closing corner of a closed
/// subpath continues into its first segment, so a join is drawn there and not two caps. Zero-
/// length dashes are kept as zero-length subpaths, so round and square caps draw dots. Returns
/// nullopt when no dash is on.
std::optional<Path> dash_path(const Path& path, std::span<const float> dashes, float offset,
                              float tolerance);

}  // namespace vellum
