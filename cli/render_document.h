#pragma once

// The render of one document: read, size, budget, render, write. Shared by the one-document
// command and the batch driver (batch.h).

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "args.h"
#include "progress.h"
#include "vellum/cairo_ref/cairo_renderer.h"
#include "vellum/gl_backend/gl_renderer.h"
#include "vellum/text/font_database.h"

namespace vellum::cli {

/// One thread's renderers, made on first use and kept for every later document: a GL context
/// keeps its compiled programs, targets and textures from document to document. Used from one
/// thread at a time (its GL context is made current on the rendering thread).
class Renderers {
  public:
    explicit Renderers(const RenderArgs& args) : args_(args) {}
    Renderers(const Renderers&) = delete;
    Renderers& operator=(const Renderers&) = delete;

    /// The GL renderer, made on the first call (a process rendering only failing documents
    /// never loads Mesa); the error of making it is kept and returned again. --verbose names
    /// the renderer once.
    Result<GlRenderer*> gl();
    CairoRenderer& cairo() { return cairo_; }

  private:
    const RenderArgs& args_;
    std::optional<Result<std::unique_ptr<GlRenderer>>> gl_;
    CairoRenderer cairo_;
};

/// What every document of a run shares.
struct DocumentContext {
    const RenderArgs& args;
    /// The fonts text is laid out with; guarded by parse_mutex (it is not thread-safe).
    text::FontDatabase* fonts = nullptr;
    /// Held while a document is read and parsed: libxml2's external entity loader is process
    /// wide (svg.h: parse_svg is not thread-safe), and the font database is used only there.
    std::mutex* parse_mutex = nullptr;
    ProgressStyle progress = ProgressStyle::kOff;
    /// Batch mode: messages that do not name the file already get "INPUT: " in front.
    bool name_files = false;
};

/// Renders `input` to `output` ("-": stdin, stdout); errors and (with --verbose) the
/// document's warnings go to stderr. Returns kExitOk or kExitBadInput (nothing written).
int render_document(const DocumentContext& context, Renderers& renderers, const std::string& input,
                    const std::string& output);

}  // namespace vellum::cli
