// The render driver: one document or a batch (batch.h).
#include "batch.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <system_error>
#include <thread>

#include "fonts.h"
#include "render_document.h"
#include "vellum/base/bounded_read.h"
#include "vellum/base/path_policy.h"

namespace vellum::cli {
namespace {

namespace fs = std::filesystem;

bool ends_with_ci(const std::string& s, std::string_view suffix) {
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.begin(), suffix.end(), s.end() - static_cast<long>(suffix.size()),
                      [](char a, char b) {
                          return std::tolower(static_cast<unsigned char>(a)) ==
                                 std::tolower(static_cast<unsigned char>(b));
                      });
}

// --list: one path a line; a final '\r' (a list written on Windows) and empty lines dropped.
// Read through the bounded reader like every input (a list of 64 MiB is a million paths).
Status read_list(const std::string& path, std::vector<std::string>& inputs) {
    ReadOptions read;
    read.allow_streams = true;  // --list <(find ...) and --list - are the point
    Result<std::vector<std::uint8_t>> bytes = path == "-"
                                                  ? read_fd_bounded(0, read.limit_bytes, "<stdin>")
                                                  : read_file_bounded(path, read);
    if (!bytes) return bytes.error();
    std::string line;
    for (std::size_t i = 0; i <= bytes->size(); ++i) {
        if (i < bytes->size() && (*bytes)[i] != '\n') {
            line.push_back(static_cast<char>((*bytes)[i]));
            continue;
        }
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty()) inputs.push_back(line);
        line.clear();
    }
    return Ok{};
}

}  // namespace

std::vector<std::string> batch_output_paths(const std::vector<std::string>& inputs,
                                            const std::string& outdir,
                                            std::vector<std::string>& renames) {
    std::vector<std::string> outputs;
    std::set<std::string> taken;
    std::map<std::string, std::string> owner;  // name -> the input that took it
    for (const std::string& input : inputs) {
        std::string stem = fs::path(input).filename().string();
        for (std::string_view ext : {".svgz", ".svg"}) {
            if (ends_with_ci(stem, ext) && stem.size() > ext.size()) {
                stem.resize(stem.size() - ext.size());
                break;
            }
        }
        if (stem.empty()) stem = "document";
        std::string name = stem;
        for (int n = 2; taken.count(name) != 0; ++n) name = stem + "-" + std::to_string(n);
        const std::string path = (fs::path(outdir) / (name + ".png")).string();
        if (name != stem) {
            const std::string wanted = (fs::path(outdir) / (stem + ".png")).string();
            renames.push_back(owner[stem] + " and " + input + " both name " + wanted + "; " +
                              input + " goes to " + path);
        }
        taken.insert(name);
        owner.emplace(name, input);
        outputs.push_back(path);
    }
    return outputs;
}

int run_render(RenderArgs& args) {
    if (args.list_file) {
        if (const Status st = read_list(*args.list_file, args.inputs); !st) {
            return input_error("--list " + st.error().message);
        }
    }
    // A folder that does not resolve allows nothing (SvgOptions::resource_dirs): say so, since
    // its images would be refused with no other hint than --verbose's.
    for (const std::string& dir : args.resource_dirs) {
        if (Result<std::string> c = canonical_path(dir); !c) {
            std::fprintf(stderr, "vellum: warning: --resources-dir %s\n",
                         c.error().message.c_str());
        }
    }
    std::error_code ec;
    const bool to_directory =
        args.output.ends_with('/') || (args.output != "-" && fs::is_directory(args.output, ec));
    const bool batch = args.inputs.size() != 1 || args.list_file || to_directory;
    if (batch && !to_directory) {
        return usage_error("several inputs need -o DIR/ (a directory, or a path ending in '/')");
    }
    if (batch && std::find(args.inputs.begin(), args.inputs.end(), "-") != args.inputs.end()) {
        return usage_error(
            "'-' (stdin) is not a batch input: name the files, or list them "
            "with --list -");
    }
    const std::unique_ptr<text::FontDatabase> fonts = make_font_database(args.fonts);
    std::mutex parse_mutex;
    DocumentContext context{args, fonts.get(), &parse_mutex};
    const int threads = std::max(1, std::min<int>(args.jobs, static_cast<int>(args.inputs.size())));
    // A bar redrawn in place only while nothing else writes to stderr.
    context.progress = progress_style(args.chatter == Chatter::kQuiet, threads == 1);
    if (!batch) {
        Renderers renderers(args);
        return render_document(context, renderers, args.inputs[0], args.output);
    }
    context.name_files = true;
    if (!fs::is_directory(args.output, ec) && !fs::create_directories(args.output, ec)) {
        return input_error("cannot make the output directory " + args.output +
                           (ec ? ": " + ec.message() : std::string()));
    }
    std::vector<std::string> renames;
    const std::vector<std::string> outputs = batch_output_paths(args.inputs, args.output, renames);
    if (args.chatter != Chatter::kQuiet) {
        for (const std::string& r : renames)
            std::fprintf(stderr, "vellum: warning: %s\n", r.c_str());
    }
    // Documents are handed out in order; each thread keeps its renderers (and so its GL
    // context, programs and targets) for all the documents it takes.
    std::atomic<std::size_t> next{0};
    std::atomic<bool> any_failed{false};
    const auto work = [&] {
        Renderers renderers(args);
        for (std::size_t i = next++; i < args.inputs.size(); i = next++) {
            if (render_document(context, renderers, args.inputs[i], outputs[i]) != kExitOk) {
                any_failed = true;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return any_failed ? kExitBadInput : kExitOk;
}

}  // namespace vellum::cli
