// Canonical paths and tree containment (path_policy.h), the ground of the SVG image policy.

#include "vellum/base/path_policy.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace vellum {
namespace {

namespace fs = std::filesystem;

TEST(PathPolicy, WithinComparesWholeComponents) {
    EXPECT_TRUE(path_is_within("/a/b", "/a/b"));
    EXPECT_TRUE(path_is_within("/a/b/c.png", "/a/b"));
    EXPECT_TRUE(path_is_within("/a/b/c/d.png", "/a/b"));
    EXPECT_FALSE(path_is_within("/a/bc/d.png", "/a/b"));  // a sibling sharing a prefix
    EXPECT_FALSE(path_is_within("/a", "/a/b"));
    EXPECT_FALSE(path_is_within("/etc/shadow", "/a/b"));
    EXPECT_TRUE(path_is_within("/etc/shadow", "/"));
    EXPECT_FALSE(path_is_within("/a/b", ""));
    EXPECT_TRUE(path_is_within_any("/r/x.png", {"/a", "/r"}));
    EXPECT_FALSE(path_is_within_any("/q/x.png", {"/a", "/r"}));
    EXPECT_FALSE(path_is_within_any("/q/x.png", {}));
}

TEST(PathPolicy, CanonicalResolvesDotDotAndSymlinks) {
    const fs::path dir = fs::path(VELLUM_TEST_OUT_DIR) / "base" / "canonical";
    fs::remove_all(dir);
    fs::create_directories(dir / "doc");
    fs::create_directories(dir / "outside");
    std::ofstream(dir / "outside" / "secret.txt") << "secret";
    fs::create_symlink(dir / "outside" / "secret.txt", dir / "doc" / "link.png");
    const std::string root = canonical_path((dir / "doc").string()).value();
    // ".." out of the folder and a link out of it both land outside once resolved.
    const Result<std::string> up =
        canonical_path((dir / "doc" / ".." / "outside" / "secret.txt").string());
    ASSERT_TRUE(up.ok()) << up.error().message;
    EXPECT_FALSE(path_is_within(*up, root));
    const Result<std::string> link = canonical_path((dir / "doc" / "link.png").string());
    ASSERT_TRUE(link.ok());
    EXPECT_EQ(*link, *up);
    EXPECT_FALSE(path_is_within(*link, root));
    // A missing file says so.
    const std::string missing = (dir / "doc" / "absent.png").string();
    const Result<std::string> none = canonical_path(missing);
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(none.error().code, ErrorCode::kIo);
    EXPECT_EQ(none.error().message, missing + ": No such file or directory");
    EXPECT_FALSE(canonical_path("").ok());
}

}  // namespace
}  // namespace vellum
