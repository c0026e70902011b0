// One document, read to written (render_document.h).
#include "render_document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

#include "vellum/image/output_path.h"
#include "vellum/image/png.h"
#include "vellum/scene/work_budget.h"
#include "vellum/svg/svg.h"

namespace vellum::cli {
namespace {

// In a batch, every message names its document; the reader's and the writer's already do.
std::string named(const DocumentContext& context, const std::string& file, std::string message) {
    if (!context.name_files || std::string_view(message).substr(0, file.size()) == file) {
        return message;
    }
    return file + ": " + message;
}

// The output size: --width keeps the aspect with the height rounded (resvg's harness);
// otherwise the document size, rounded up so nothing is cut.
std::pair<double, double> output_size(const RenderArgs& args, double w, double h) {
    if (args.width_px) return {*args.width_px, std::max(1.0, std::round(*args.width_px * h / w))};
    if (args.height_px) {
        return {std::max(1.0, std::round(*args.height_px * w / h)), *args.height_px};
    }
    if (args.zoom) {
        return {std::max(1.0, std::round(w * *args.zoom)),
                std::max(1.0, std::round(h * *args.zoom))};
    }
    return {std::ceil(w), std::ceil(h)};
}

}  // namespace

Result<GlRenderer*> Renderers::gl() {
    if (!gl_) {
        gl_.emplace(GlRenderer::create(args_.gl_context));
        // Which GL draws (a GPU, or llvmpipe when EGL fell back to Mesa's software device).
        if (*gl_ && args_.verbose()) {
            std::fprintf(stderr, "vellum: GL: %s\n", gl_->value()->description().c_str());
        }
    }
    if (!*gl_) return gl_->error();
    return gl_->value().get();
}

int render_document(const DocumentContext& context, Renderers& renderers, const std::string& input,
                    const std::string& output) {
    const RenderArgs& args = context.args;
    const std::string filename = input == "-" ? "<stdin>" : input;
    const auto fail = [&](std::string message) {
        return input_error(named(context, filename, std::move(message)));
    };
    SvgOptions svg_options;
    svg_options.filename = filename;
    svg_options.fonts = context.fonts;
    svg_options.allow_external = args.allow_external;
    svg_options.resource_dirs = args.resource_dirs;
    // Images decode no larger than drawn at the requested output size (svg.h, OutputHint).
    svg_options.output = {args.width_px, args.height_px, args.zoom};
    Result<SvgDocument> doc = [&] {
        std::unique_lock<std::mutex> lock;
        if (context.parse_mutex != nullptr) lock = std::unique_lock(*context.parse_mutex);
        return load_svg(input, svg_options);
    }();
    if (!doc) return fail(doc.error().message);
    if (args.verbose()) {
        for (const Diagnostic& d : doc->diagnostics) {
            std::fprintf(stderr, "vellum: warning: %s:%d:%d: %s\n", filename.c_str(), d.pos.line,
                         d.pos.column, d.message.c_str());
        }
    }
    const Scene& scene = doc->scene;
    const double w = scene.width;
    const double h = scene.height;
    // Size errors name where the size is declared: the root element.
    const std::string size_at = scene.source.line > 0
                                    ? filename + ":" + std::to_string(scene.source.line) + ":" +
                                          std::to_string(scene.source.column)
                                    : filename;
    if (!(w > 0.0) || !(h > 0.0)) return fail(size_at + ": empty document (no size)");
    const auto [out_w, out_h] = output_size(args, w, h);
    const bool cairo = args.backend == "cairo";
    const double max_side = cairo ? kMaxCairoSidePx : kMaxGlSidePx;
    if (out_w > max_side || out_h > max_side || out_w * out_h > kMaxGlPixels) {
        return fail(size_at + ": output size " + format_px(out_w) + "x" + format_px(out_h) +
                    " exceeds the " +
                    (cairo ? std::to_string(kMaxCairoSidePx) + " px per side limit of "
                                                               "the cairo backend"
                           : std::string("limit of 2^31 pixels")));
    }
    if (out_w * out_h > args.max_pixels) {
        return fail(size_at + ": output size " + format_px(out_w) + "x" + format_px(out_h) +
                    " exceeds " + format_px(args.max_pixels) +
                    " pixels (raise the limit with --max-pixels N)");
    }
    // A bad output (a missing folder, a directory) is refused before any rendering.
    if (const Status st = check_output_path(output); !st) return fail(st.error().message);
    RenderOptions options;
    options.width_px = static_cast<int>(out_w);
    options.height_px = static_cast<int>(out_h);
    options.view = Transform::scale(out_w / w, out_h / h);
    options.background = args.background;
    options.antialias = args.antialias;
    options.text_mode = args.text_mode;
    options.halftone = args.halftone;
    options.max_work = args.max_work;
    // The work budget once here, before any GL work, so a hostile document fails in
    // milliseconds; the renderers then skip it. From the report rather than through
    // check_work_budget, to name the first item past the limit as FILE:LINE:COL; no walk at
    // all with --max-work 0.
    if (options.max_work > 0.0) {
        const WorkReport report = estimate_work(scene, options, options.max_work);
        if (const Status st = check_work_report(report, options.max_work); !st) {
            const SourcePos& at = report.first_over_source;
            const std::string where = at.line > 0 ? filename + ":" + std::to_string(at.line) + ":" +
                                                        std::to_string(at.column)
                                                  : filename;
            return fail(where + ": " + st.error().message +
                        " (raise the limit with --max-work N; 0 = no limit)");
        }
    }
    options.max_work = 0.0;
    ProgressReporter progress(
        context.progress, filename,
        std::chrono::milliseconds(static_cast<long long>(args.progress_delay_s * 1000.0)));
    options.progress = [&progress](double fraction) { progress.update(fraction); };
    // Parts of the scene a renderer left out (RenderWarning), each printed once.
    std::set<std::tuple<int, int, std::string>> warned;
    options.on_warning = [&](const RenderWarning& warning) {
        if (!warned.emplace(warning.source.line, warning.source.column, warning.message).second) {
            return;
        }
        std::fprintf(stderr, "vellum: warning: %s:%d:%d: %s\n", filename.c_str(),
                     warning.source.line, warning.source.column, warning.message.c_str());
    };

    if (cairo) {
        // Cairo renders the frame in one call: its progress is the start and the end.
        progress.update(0.0);
        Result<Pixmap> pixmap = renderers.cairo().render(scene, options);
        if (!pixmap) return fail(pixmap.error().message);
        if (const Status st = write_png(*pixmap, output); !st) return fail(st.error().message);
        progress.update(1.0);
        return kExitOk;
    }
    Result<GlRenderer*> gl = renderers.gl();
    if (!gl) return fail("GL backend: " + gl.error().message);
    // Tiled and streamed: outputs past the largest framebuffer render band by band.
    if (const Status st = gl.value()->render_to_png(scene, options, output); !st) {
        return fail(st.error().message);
    }
    return kExitOk;
}

}  // namespace vellum::cli
