// Canonical paths and tree containment (path_policy.h), for the file-access policy of SVG
// images: a path is checked after every symlink and ".." in it is resolved, so neither can
// lead out of an allowed folder.

#include "vellum/base/path_policy.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace vellum {

Result<std::string> canonical_path(const std::string& path) {
    if (path.empty()) return make_error(ErrorCode::kInvalid, "empty path");
    // realpath(3) with a null buffer allocates the result (POSIX.1-2008), so no PATH_MAX guess.
    std::unique_ptr<char, decltype(&std::free)> resolved(::realpath(path.c_str(), nullptr),
                                                         &std::free);
    if (!resolved) return make_error(ErrorCode::kIo, path + ": " + std::strerror(errno));
    return std::string(resolved.get());
}

bool path_is_within(std::string_view path, std::string_view root) {
    if (root.empty() || path.size() < root.size() || path.substr(0, root.size()) != root) {
        return false;
    }
    // The root itself, or a whole component after it ("/" is every path's root).
    return path.size() == root.size() || root.back() == '/' || path[root.size()] == '/';
}

bool path_is_within_any(std::string_view path, const std::vector<std::string>& roots) {
    for (const std::string& root : roots) {
        if (path_is_within(path, root)) return true;
    }
    return false;
}

}  // namespace vellum
