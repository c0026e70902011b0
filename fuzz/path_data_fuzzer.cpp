// Fuzzes the SVG path-data parser: whatever it accepts must be a finite path (the parser's
// contract in path_data.h), so a non-finite point is reported as a crash.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "vellum/svg/path_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view d(reinterpret_cast<const char*>(data), size);
    const vellum::PathDataResult result = vellum::parse_path_data(d);
    if (result.path) {
        for (const vellum::Point& p : result.path->points()) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
        }
    }
    return 0;
}
