#pragma once

// `vellum render` over one document or many: the driver decides which, names the outputs and
// spreads the documents over --jobs threads, each with its own renderers (render_document.h).

#include <string>
#include <vector>

#include "args.h"

namespace vellum::cli {

/// One output path per input, in input order: OUTDIR/NAME.png, NAME the input's file name
/// less a final .svg or .svgz (any case). A name an earlier input took gets -2, -3, ... (the
/// first free one), so no two inputs write one file whatever the order they finish in; each
/// such rename is described in `renames` ("A and B both ...").
std::vector<std::string> batch_output_paths(const std::vector<std::string>& inputs,
                                            const std::string& outdir,
                                            std::vector<std::string>& renames);

/// Runs `vellum render` with parsed arguments: one document to -o, or a batch when there are
/// several inputs, a --list, or an -o ending in '/' or naming a directory. Returns the exit
/// status: kExitOk, kExitBadInput when any document failed (the others are still written),
/// kExitUsage for arguments that cannot work (several inputs and -o a file).
int run_render(RenderArgs& args);

}  // namespace vellum::cli
