#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vellum/base/result.h"

namespace vellum {

/// The canonical form of `path` (absolute, every symlink and ".." resolved, as realpath(3)),
/// or kIo naming the path and the reason ("PATH: No such file or directory") when some part
/// of it does not exist or cannot be searched. An empty path is an error (kInvalid).
Result<std::string> canonical_path(const std::string& path);

/// Whether `path` is `root` itself or lies in its tree, comparing whole components ("/a/bc"
/// is not under "/a/b"). Both must be canonical (canonical_path()); nothing is resolved here.
bool path_is_within(std::string_view path, std::string_view root);

/// Whether canonical `path` lies in the tree of any of the canonical `roots`.
bool path_is_within_any(std::string_view path, const std::vector<std::string>& roots);

}  // namespace vellum
