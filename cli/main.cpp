// The vellum executable: `render` (one document, or a batch) and `compare`, the contract of
// docs/architecture.md §6. Exit codes: 0 success, 1 bad input, 2 bad usage (cli/args.h).

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "args.h"
#include "batch.h"
#include "compare.h"

namespace cli = vellum::cli;

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) return cli::usage_error("missing command");
    const std::string& command = args[0];
    if (command == "--help" || command == "-h" || command == "help") {
        std::fputs(cli::kUsage, stdout);
        return cli::kExitOk;
    }
    if (command == "--version") {
        std::printf("vellum %s\n", VELLUM_VERSION);
        return cli::kExitOk;
    }
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const std::string& a : rest) {
        if (a == "--help" || a == "-h") {
            std::fputs(cli::kUsage, stdout);
            return cli::kExitOk;
        }
    }
    if (command == "render") {
        cli::RenderArgs render_args;
        if (const std::optional<std::string> err = cli::parse_render_args(rest, render_args)) {
            return cli::usage_error(*err);
        }
        return cli::run_render(render_args);
    }
    if (command == "compare") return cli::run_compare(rest);
    return cli::usage_error("unknown command '" + command + "'");
}
