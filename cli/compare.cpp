// `vellum compare A.png B.png`: difference statistics of two images (compare.h).
#include "compare.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "args.h"
#include "vellum/base/bounded_read.h"
#include "vellum/image/diff.h"
#include "vellum/image/png.h"

namespace vellum::cli {
namespace {

// A PNG for `compare`, through the bounded reader ("-" is stdin): the largest default render
// (--max-pixels' 2^26) stored uncompressed is 256 MiB, more than any real PNG of it.
Result<Pixmap> read_compared_png(const std::string& path) {
    constexpr std::size_t kMaxPngFileBytes = std::size_t{256} << 20;
    ReadOptions read;
    read.limit_bytes = kMaxPngFileBytes;
    read.allow_streams = true;  // compare <(vellum render ...) ref.png
    Result<std::vector<std::uint8_t>> bytes = path == "-"
                                                  ? read_fd_bounded(0, kMaxPngFileBytes, "<stdin>")
                                                  : read_file_bounded(path, read);
    if (!bytes) return bytes.error();
    Result<Pixmap> pixmap = decode_png(*bytes);
    if (!pixmap) {
        Error e = pixmap.error();
        // Name the file rather than decode_png's generic "PNG" prefix.
        if (e.message.rfind("PNG: ", 0) == 0) e.message = e.message.substr(5);
        return make_error(e.code, (path == "-" ? "<stdin>" : path) + ": " + e.message);
    }
    return pixmap;
}

}  // namespace

int run_compare(const std::vector<std::string>& argv) {
    std::vector<std::string> files;
    std::optional<std::string> diff_path;
    bool json = false;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a == "--diff") {
            if (i + 1 >= argv.size()) return usage_error("missing value for --diff");
            diff_path = argv[++i];
        } else if (a == "--json") {
            json = true;
        } else if (a.size() > 1 && a[0] == '-') {
            return usage_error("unknown option '" + a + "'");
        } else {
            files.push_back(a);
        }
    }
    if (files.size() != 2) return usage_error("compare needs exactly two PNG files");
    Result<Pixmap> a = read_compared_png(files[0]);
    if (!a) return input_error(a.error().message);
    Result<Pixmap> b = read_compared_png(files[1]);
    if (!b) return input_error(b.error().message);
    const DiffStats s = compare_images(*a, *b);
    if (diff_path) {
        if (const Status st = write_png(diff_image(*a, *b), *diff_path); !st) {
            return input_error(st.error().message);
        }
    }
    // PSNR is +inf for identical images; JSON has no infinity, so it becomes null there.
    const bool finite_psnr = std::isfinite(s.psnr_db);
    if (json) {
        std::printf(
            "{\"max_channel_diff\": %d, \"mean_abs_diff\": %.6f, \"pixels_over_threshold\": "
            "%lld, \"percent_over\": %.6f, \"psnr_db\": %s, \"edge_pixels_over\": %lld, "
            "\"interior_pixels_over\": %lld, \"pixel_count\": %lld}\n",
            s.max_channel_diff, s.mean_abs_diff, static_cast<long long>(s.pixels_over_threshold),
            s.percent_over(), finite_psnr ? std::to_string(s.psnr_db).c_str() : "null",
            static_cast<long long>(s.edge_pixels_over),
            static_cast<long long>(s.interior_pixels_over), static_cast<long long>(s.pixel_count));
    } else {
        std::printf(
            "max_channel_diff=%d mean_abs_diff=%.6f pixels_over_threshold=%lld "
            "percent_over=%.6f psnr_db=%s edge_pixels_over=%lld interior_pixels_over=%lld "
            "pixel_count=%lld\n",
            s.max_channel_diff, s.mean_abs_diff, static_cast<long long>(s.pixels_over_threshold),
            s.percent_over(), finite_psnr ? std::to_string(s.psnr_db).c_str() : "inf",
            static_cast<long long>(s.edge_pixels_over),
            static_cast<long long>(s.interior_pixels_over), static_cast<long long>(s.pixel_count));
    }
    return kExitOk;
}

}  // namespace vellum::cli
