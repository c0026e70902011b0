#pragma once
// Font locations for the text tests: DejaVu from Debian's fonts-dejavu-core (installed in CI),
// the resvg corpus fonts from ../shared when present.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "vellum/text/font.h"

namespace vellum::text::testing {

inline const std::filesystem::path kDejaVuDir = "/usr/share/fonts/truetype/dejavu";
inline const std::filesystem::path kCorpusFontsDir = VELLUM_SHARED_FONTS_DIR;

inline std::filesystem::path dejavu(const std::string& file) { return kDejaVuDir / file; }
inline std::filesystem::path corpus(const std::string& file) { return kCorpusFontsDir / file; }
inline bool have_dejavu() { return std::filesystem::exists(dejavu("DejaVuSans.ttf")); }
inline bool have_corpus() { return std::filesystem::exists(corpus("NotoSans-Regular.ttf")); }

/// Loads a font that the test needs; fails the test (not a skip) when it cannot.
inline FontPtr load_or_fail(const std::filesystem::path& path, int index = 0) {
    auto font = Font::from_file(path, index);
    EXPECT_TRUE(font.ok()) << path << ": " << (font.ok() ? "" : font.error().message);
    return font.ok() ? font.value() : nullptr;
}

}  // namespace vellum::text::testing

#define VELLUM_REQUIRE_DEJAVU()                                                 \
    do {                                                                        \
        if (!::vellum::text::testing::have_dejavu())                            \
            GTEST_SKIP() << "DejaVu fonts missing (install fonts-dejavu-core)"; \
    } while (0)
#define VELLUM_REQUIRE_CORPUS()                                       \
    do {                                                              \
        if (!::vellum::text::testing::have_corpus())                  \
            GTEST_SKIP() << "resvg corpus fonts missing: "            \
                         << ::vellum::text::testing::kCorpusFontsDir; \
    } while (0)
