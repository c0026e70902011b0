// The vellum executable against the docs/architecture.md §6 contract: exit codes 0/1/2, the
// error message format, no output on error, stdin/stdout, --width scaling, compare; batch mode
// (issue #13): output names, a bad document amid good ones, --list, --jobs, bounded memory;
// progress on stderr.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "vellum/image/png.h"

namespace vellum {
namespace {

namespace fs = std::filesystem;

struct RunResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        if (c == '\'') {
            q += "'\\''";
        } else {
            q += c;
        }
    }
    return q + "'";
}

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(VELLUM_TEST_OUT_DIR) / "cli" / info->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    // Runs `vellum ARGS` through the shell (so tests can pipe), capturing stdout and stderr.
    RunResult run(const std::string& args, const std::string& stdin_file = "") {
        const fs::path out = dir_ / "stdout";
        const fs::path err = dir_ / "stderr";
        std::string cmd = quote(VELLUM_CLI_PATH) + " " + args + " >" + quote(out.string()) + " 2>" +
                          quote(err.string());
        if (!stdin_file.empty()) cmd += " <" + quote(stdin_file);
        const int status = std::system(cmd.c_str());
        RunResult r;
        r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = read_file(out);
        r.err = read_file(err);
        return r;
    }

    static std::string fixture(const std::string& name) {
        return std::string(VELLUM_FIXTURES_DIR) + "/svg/" + name;
    }

    fs::path dir_;
};

TEST_F(Cli, VersionAndHelp) {
    const RunResult v = run("--version");
    EXPECT_EQ(v.exit_code, 0);
    EXPECT_EQ(v.out.rfind("vellum ", 0), 0u) << v.out;
    const RunResult h = run("--help");
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("vellum render INPUT -o OUTPUT.png"), std::string::npos);
    EXPECT_NE(h.out.find("vellum compare A.png B.png"), std::string::npos);
}

TEST_F(Cli, BadUsageExitsTwo) {
    for (const char* args :
         {"", "frobnicate", "render", "render in.svg", "render in.svg -o x.png --backend vulkan",
          "render in.svg -o x.png --width 10 --zoom 2", "render in.svg -o x.png --width -3",
          "render in.svg -o x.png --bogus", "render in.svg -o x.png --background notacolour",
          "render in.svg -o x.png --text-mode glyphs", "render in.svg -o x.png --text-mode",
          "compare a.png"}) {
        const RunResult r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_EQ(r.err.rfind("vellum: error: ", 0), 0u) << args << ": " << r.err;
        EXPECT_NE(r.err.find("--help"), std::string::npos) << args;
    }
}

TEST_F(Cli, RendersWithCairo) {
    const fs::path png = dir_ / "out.png";
    const RunResult r = run("render " + quote(fixture("solid-rect.svg")) + " -o " +
                            quote(png.string()) + " --backend cairo");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Result<Pixmap> img = read_png(png.string());
    ASSERT_TRUE(img.ok()) << img.error().message;
    EXPECT_EQ(img->width(), 200);
    EXPECT_EQ(img->height(), 100);
    // Pixel probes far from edges hold under any antialiasing: exactly the fill, exactly
    // the transparent background.
    EXPECT_EQ(img->at(50, 50), (Rgba8{0, 128, 0, 255}));
    EXPECT_EQ(img->at(150, 50), (Rgba8{0, 0, 0, 0}));
}

TEST_F(Cli, GlRendersPastTheLargestFramebufferInTiles) {
    // 20000 px is wider than llvmpipe's 16384 px framebuffer limit, so the GL backend must
    // render tiles and stream them into the PNG; the seam at x = 10000 must be exact.
    const fs::path png = dir_ / "out.png";
    const RunResult r = run("render " + quote(fixture("banner.svg")) + " -o " +
                            quote(png.string()) + " --width 20000");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Result<Pixmap> img = read_png(png.string());
    ASSERT_TRUE(img.ok()) << img.error().message;
    ASSERT_EQ(img->width(), 20000);
    ASSERT_EQ(img->height(), 100);
    // Pixel-aligned edges: exact colours on both sides of the seam and at the far end.
    EXPECT_EQ(img->at(0, 50), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(img->at(9999, 99), (Rgba8{0, 0, 255, 255}));
    EXPECT_EQ(img->at(10000, 0), (Rgba8{255, 0, 0, 255}));
    EXPECT_EQ(img->at(19999, 50), (Rgba8{255, 0, 0, 255}));
}

TEST_F(Cli, CairoRefusesOutputsPastItsLimit) {
    const fs::path png = dir_ / "out.png";
    const RunResult r = run("render " + quote(fixture("banner.svg")) + " -o " +
                            quote(png.string()) + " --width 20000 --backend cairo");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("limit"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
}

TEST_F(Cli, WidthKeepsAspectAndBackgroundPaints) {
    const fs::path png = dir_ / "out.png";
    const RunResult r = run("render " + quote(fixture("solid-rect.svg")) + " -o " +
                            quote(png.string()) + " --backend cairo --width 51 --background white");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Result<Pixmap> img = read_png(png.string());
    ASSERT_TRUE(img.ok());
    EXPECT_EQ(img->width(), 51);
    EXPECT_EQ(img->height(), 26);  // round(51 · 100 / 200) = round(25.5)
    EXPECT_EQ(img->at(45, 13), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(img->at(5, 13), (Rgba8{0, 128, 0, 255}));
}

TEST_F(Cli, MalformedInputExitsOneWithPositionAndNoOutput) {
    const fs::path png = dir_ / "out.png";
    const std::string input = fixture("malformed-unclosed-tag.svg");
    const RunResult r =
        run("render " + quote(input) + " -o " + quote(png.string()) + " --backend cairo");
    EXPECT_EQ(r.exit_code, 1);
    // "vellum: error: FILE:LINE:COL: what"
    const std::string prefix = "vellum: error: " + input + ":3:";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(png));
}

TEST_F(Cli, WorkBudgetErrorNamesThePosition) {
    const fs::path png = dir_ / "out.png";
    // The third copy of the dashed circle takes the total past the default limit: the
    // <circle> start tag on line 6, column 5 of the fixture (inside <defs>, instanced by use).
    const std::string input =
        std::string(VELLUM_FIXTURES_DIR) + "/fuzz/work-dashed-circles-use.svg";
    const RunResult r =
        run("render " + quote(input) + " -o " + quote(png.string()) + " --backend cairo");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("vellum: error: " + input + ":6:5: the scene needs about ", 0), 0u)
        << r.err;
    const std::string tail = "(raise the limit with --max-work N; 0 = no limit)\n";
    ASSERT_GE(r.err.size(), tail.size()) << r.err;
    EXPECT_EQ(r.err.substr(r.err.size() - tail.size()), tail) << r.err;
    EXPECT_FALSE(fs::exists(png));

    // The root's opacity layer comes first past a limit of 100 (100 × 100 px at 1/32 a pixel):
    // the root is no element node, so the message names the file alone.
    const fs::path faded = dir_ / "faded.svg";
    std::ofstream(faded) << "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100' "
                            "opacity='0.5'>\n  <rect width='10' height='10'/>\n</svg>\n";
    const RunResult u = run("render " + quote(faded.string()) + " -o " + quote(png.string()) +
                            " --backend cairo --max-work 100");
    EXPECT_EQ(u.exit_code, 1);
    EXPECT_EQ(u.err.rfind("vellum: error: " + faded.string() + ": the scene needs ", 0), 0u)
        << u.err;
    EXPECT_FALSE(fs::exists(png));
}

TEST_F(Cli, MissingInputExitsOne) {
    const fs::path png = dir_ / "out.png";
    const RunResult r = run("render " + quote((dir_ / "absent.svg").string()) + " -o " +
                            quote(png.string()) + " --backend cairo");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("vellum: error: ", 0), 0u);
    EXPECT_FALSE(fs::exists(png));
}

TEST_F(Cli, UnwritableOutputExitsOne) {
    const RunResult r =
        run("render " + quote(fixture("solid-rect.svg")) + " -o " +
            quote((dir_ / "no" / "such" / "dir.png").string()) + " --backend cairo");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("vellum: error: ", 0), 0u);
}

TEST_F(Cli, StdinToStdout) {
    const RunResult r = run("render - -o - --backend cairo", fixture("solid-rect.svg"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Result<Pixmap> img = decode_png(std::span<const std::uint8_t>(
        reinterpret_cast<const std::uint8_t*>(r.out.data()), r.out.size()));
    ASSERT_TRUE(img.ok()) << img.error().message;
    EXPECT_EQ(img->width(), 200);
    // Errors on stdin are reported as <stdin>.
    const RunResult bad =
        run("render - -o - --backend cairo", fixture("malformed-unclosed-tag.svg"));
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_EQ(bad.err.rfind("vellum: error: <stdin>:3:", 0), 0u) << bad.err;
    EXPECT_TRUE(bad.out.empty());
}

TEST_F(Cli, VerboseWarnsWithPositions) {
    const fs::path png = dir_ / "out.png";
    const std::string input = fixture("unsupported-element.svg");
    const RunResult quiet =
        run("render " + quote(input) + " -o " + quote(png.string()) + " --backend cairo");
    EXPECT_EQ(quiet.exit_code, 0);
    EXPECT_TRUE(quiet.err.empty()) << quiet.err;
    const RunResult r =
        run("render " + quote(input) + " -o " + quote(png.string()) + " --backend cairo --verbose");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.err.find("vellum: warning: " + input + ":2:3: <blink>"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("vellum: warning: " + input + ":3:32: invalid fill"), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(png));
}

TEST_F(Cli, VerboseNamesTheGlRenderer) {
    // So a log shows whether EGL reached a GPU or fell back to llvmpipe.
    const fs::path png = dir_ / "out.png";
    const std::string input = quote(fixture("solid-rect.svg"));
    const RunResult quiet = run("render " + input + " -o " + quote(png.string()) + " --backend gl");
    EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
    EXPECT_EQ(quiet.err.find("GL:"), std::string::npos) << quiet.err;
    const RunResult r =
        run("render " + input + " -o " + quote(png.string()) + " --backend gl --verbose");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::size_t at = r.err.find("vellum: GL: ");
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_GT(r.err.find('\n', at), at + std::string_view("vellum: GL: ").size()) << r.err;
}

TEST_F(Cli, FontFlagsAreAccepted) {
    const fs::path png = dir_ / "out.png";
    const RunResult r =
        run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(png.string()) +
            " --backend cairo --skip-system-fonts --font-dir /nonexistent "
            "--font-family 'Noto Serif' --serif-family 'Noto Serif' "
            "--sans-serif-family 'Noto Sans' --cursive-family Yellowtail "
            "--fantasy-family 'Sedgwick Ave Display' --monospace-family "
            "'Noto Mono'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(Cli, TextModesAreAccepted) {
    for (const char* backend : {"gl", "cairo"}) {
        for (const char* mode : {"auto", "outline", "atlas"}) {
            const fs::path png = dir_ / "out.png";
            const RunResult r =
                run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(png.string()) +
                    " --backend " + backend + " --text-mode " + mode);
            EXPECT_EQ(r.exit_code, 0) << backend << " " << mode << ": " << r.err;
        }
    }
}

TEST_F(Cli, CompareReportsStats) {
    const fs::path a = dir_ / "a.png";
    const fs::path b = dir_ / "b.png";
    ASSERT_EQ(run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(a.string()) +
                  " --backend cairo")
                  .exit_code,
              0);
    ASSERT_EQ(run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(b.string()) +
                  " --backend cairo --background white")
                  .exit_code,
              0);
    const RunResult same = run("compare " + quote(a.string()) + " " + quote(a.string()));
    EXPECT_EQ(same.exit_code, 0);
    EXPECT_NE(same.out.find("max_channel_diff=0 "), std::string::npos) << same.out;
    const fs::path diff = dir_ / "diff.png";
    const RunResult differ = run("compare " + quote(a.string()) + " " + quote(b.string()) +
                                 " --json --diff " + quote(diff.string()));
    EXPECT_EQ(differ.exit_code, 0);
    EXPECT_NE(differ.out.find("\"max_channel_diff\": 255"), std::string::npos) << differ.out;
    // Half the image (the transparent half turned white) differs.
    EXPECT_NE(differ.out.find("\"pixels_over_threshold\": 10000"), std::string::npos) << differ.out;
    EXPECT_TRUE(fs::exists(diff));
    const RunResult missing = run("compare " + quote(a.string()) + " /nonexistent.png");
    EXPECT_EQ(missing.exit_code, 1);
}

TEST_F(Cli, OutputSizeIsCappedByDefaultAndTheFlagMovesTheCap) {
    // A document declaring a 20000 px square would take minutes: the default budget of 2^26
    // pixels refuses it with a clear error (issue #6 hardening), before any rendering.
    const fs::path huge = dir_ / "huge.svg";
    std::ofstream(huge) << "<svg xmlns='http://www.w3.org/2000/svg' width='20000' "
                           "height='20000'><rect width='10' height='10'/></svg>";
    const fs::path png = dir_ / "out.png";
    const RunResult r = run("render " + quote(huge.string()) + " -o " + quote(png.string()));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("exceeds 67108864 pixels"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--max-pixels"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
    // 100 × 50 = 5000 pixels: one below the cap refuses, at the cap renders.
    const std::string small = quote(fixture("solid-rect.svg")) + " -o " + quote(png.string()) +
                              " --width 100 --backend cairo";
    ASSERT_EQ(run("render " + small).exit_code, 0);
    const auto img = read_png(png.string());
    ASSERT_TRUE(img.ok());
    const long long pixels = static_cast<long long>(img->width()) * img->height();
    EXPECT_EQ(run("render " + small + " --max-pixels " + std::to_string(pixels)).exit_code, 0);
    EXPECT_EQ(run("render " + small + " --max-pixels " + std::to_string(pixels - 1)).exit_code, 1);
    EXPECT_EQ(run("render " + small + " --max-pixels 0").exit_code, 2);
    EXPECT_EQ(run("render " + small + " --max-pixels lots").exit_code, 2);
}

// --halftone CELL[,ANGLE] and --halftone-mode (image/halftone.h): both backends print only
// ink or paper, gray mode only black or white; bad values are usage errors (exit 2, like every
// other bad flag value) and write nothing.
TEST_F(Cli, HalftoneFlags) {
    EXPECT_NE(run("--help").out.find("--halftone CELL[,ANGLE]"), std::string::npos);
    const fs::path png = dir_ / "out.png";
    const std::string base =
        "render " + quote(fixture("halftone-gradient.svg")) + " -o " + quote(png.string());
    const std::pair<const char*, const char*> runs[] = {
        {"gl", "--halftone 6,45 --halftone-mode gray"},
        {"cairo", "--halftone 6,45 --halftone-mode gray"},
        {"cairo", "--halftone 8,15"},
        {"cairo", "--halftone 9 --halftone-mode color"},
    };  // one GL run: each starts a context (~1 s); gl_halftone_tests covers GL's colour mode
    for (const auto& [backend, flags] : runs) {
        const std::string args = base + " --backend " + backend + " " + flags;
        const RunResult r = run(args);
        ASSERT_EQ(r.exit_code, 0) << args << ": " << r.err;
        const Result<Pixmap> img = read_png(png.string());
        ASSERT_TRUE(img.ok()) << img.error().message;
        EXPECT_EQ(img->width(), 512);
        const bool gray = std::string(flags).find("gray") != std::string::npos;
        int ink = 0;
        for (const Rgba8& p : img->pixels()) {
            ASSERT_EQ(p.a, 255) << args;
            ASSERT_TRUE((p.r == 0 || p.r == 255) && (p.g == 0 || p.g == 255) &&
                        (p.b == 0 || p.b == 255))
                << args;
            if (gray) {
                ASSERT_TRUE(p.r == p.g && p.g == p.b) << args;
            }
            ink += p.r == 0 ? 1 : 0;
        }
        // The scene is mid-toned: a good share of ink and of paper (not all one way).
        EXPECT_GT(ink, 512 * 384 / 5) << args;
        EXPECT_LT(ink, 512 * 384 * 4 / 5) << args;
    }
    fs::remove(png);
    for (const char* bad :
         {"--halftone 1", "--halftone 300", "--halftone 0", "--halftone abc", "--halftone 6,",
          "--halftone 6,nan", "--halftone 6,inf", "--halftone 6,45,1", "--halftone",
          "--halftone-mode sepia", "--halftone-mode"}) {
        const RunResult r = run(base + " " + bad);
        EXPECT_EQ(r.exit_code, 2) << bad;
        EXPECT_EQ(r.err.rfind("vellum: error: ", 0), 0u) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("halftone"), std::string::npos) << bad << ": " << r.err;
        EXPECT_FALSE(fs::exists(png)) << bad;
    }
}

// Small documents that take different paths through a renderer: a solid fill, a gradient, a
// curved stroke, a group layer, a clip, a pattern; sizes differ so targets are remade.
std::string batch_document(int i) {
    const int size = 24 + 8 * (i % 5);
    const std::string head = "<svg xmlns='http://www.w3.org/2000/svg' width='" +
                             std::to_string(size) + "' height='" + std::to_string(size) + "'>";
    switch (i % 6) {
        case 0:
            return head + "<rect x='3' y='3' width='15' height='12' fill='#36c'/></svg>";
        case 1:
            return head +
                   "<linearGradient id='g'><stop offset='0' stop-color='red'/><stop offset='1' "
                   "stop-color='blue'/></linearGradient><circle cx='12' cy='12' r='10' "
                   "fill='url(#g)'/></svg>";
        case 2:
            return head +
                   "<path d='M2 20 C 8 0, 16 30, 22 4' fill='none' stroke='green' "
                   "stroke-width='3' stroke-linecap='round'/></svg>";
        case 3:
            return head +
                   "<g opacity='0.5'><rect width='16' height='16' fill='red'/><rect x='8' y='8' "
                   "width='16' height='16' fill='blue'/></g></svg>";
        case 4:
            return head +
                   "<clipPath id='c'><circle cx='12' cy='12' r='9'/></clipPath><rect width='24' "
                   "height='24' fill='purple' clip-path='url(#c)'/></svg>";
        default:
            return head +
                   "<pattern id='p' width='6' height='6' patternUnits='userSpaceOnUse'><rect "
                   "width='3' height='3' fill='orange'/></pattern><rect width='24' height='24' "
                   "fill='url(#p)'/></svg>";
    }
}

// A malformed document whose error is on line `line` (an unclosed start tag before it).
std::string malformed_document(int line) {
    std::string text = "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>\n";
    for (int i = 2; i < line; ++i) text += "<g/>\n";
    return text + "<rect width='5'\n<circle r='2'/>\n</svg>\n";
}

void write_text(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

TEST_F(Cli, BatchWritesOnePngPerInputNamedAfterIt) {
    std::vector<fs::path> inputs;
    for (int i = 0; i < 6; ++i) {
        // .svg, .svgz-named plain text (parsed by content) and upper case: the suffix goes.
        const char* ext = i == 4 ? ".SVG" : ".svg";
        inputs.push_back(dir_ / "in" / ("doc" + std::to_string(i) + ext));
        write_text(inputs.back(), batch_document(i));
    }
    for (const char* backend : {"gl", "cairo"}) {
        const fs::path out = dir_ / (std::string("out-") + backend);
        std::string args = "render";
        for (const fs::path& in : inputs) args += " " + quote(in.string());
        const RunResult r =
            run(args + " -o " + quote(out.string() + "/") + " --backend " + backend);
        ASSERT_EQ(r.exit_code, 0) << backend << ": " << r.err;
        EXPECT_TRUE(r.err.empty()) << r.err;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            const fs::path png = out / ("doc" + std::to_string(i) + ".png");
            ASSERT_TRUE(fs::exists(png)) << png;
            // The batch's GL context served the documents before: each output must still be
            // exactly what a process of its own writes.
            const fs::path alone = dir_ / "alone.png";
            const RunResult one = run("render " + quote(inputs[i].string()) + " -o " +
                                      quote(alone.string()) + " --backend " + backend);
            ASSERT_EQ(one.exit_code, 0) << one.err;
            EXPECT_EQ(read_file(png), read_file(alone)) << backend << " " << png;
        }
    }
}

TEST_F(Cli, BatchIntoAnExistingDirectoryWithoutTheSlash) {
    const fs::path out = dir_ / "out";
    fs::create_directories(out);
    const RunResult r =
        run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(out.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "solid-rect.png"));
}

TEST_F(Cli, BadDocumentInTheMiddleIsReportedAndTheBatchGoesOn) {
    const fs::path good1 = dir_ / "in" / "first.svg";
    const fs::path bad = dir_ / "in" / "broken.svg";
    const fs::path good2 = dir_ / "in" / "last.svg";
    write_text(good1, batch_document(0));
    write_text(bad, malformed_document(4));
    write_text(good2, batch_document(1));
    const fs::path missing = dir_ / "in" / "absent.svg";
    const fs::path out = dir_ / "out";
    for (const char* backend : {"gl", "cairo"}) {
        fs::remove_all(out);
        const RunResult r = run("render " + quote(good1.string()) + " " + quote(bad.string()) +
                                " " + quote(missing.string()) + " " + quote(good2.string()) +
                                " -o " + quote(out.string() + "/") + " --backend " + backend);
        EXPECT_EQ(r.exit_code, 1) << backend;
        // "vellum: error: FILE:LINE:COL: what", the line of the unclosed tag's successor.
        EXPECT_NE(r.err.find("vellum: error: " + bad.string() + ":5:"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("vellum: error: " + missing.string() + ": "), std::string::npos)
            << r.err;
        EXPECT_TRUE(fs::exists(out / "first.png")) << backend;
        EXPECT_TRUE(fs::exists(out / "last.png")) << backend;
        EXPECT_FALSE(fs::exists(out / "broken.png")) << backend;
        EXPECT_FALSE(fs::exists(out / "absent.png")) << backend;
    }
}

TEST_F(Cli, SameBasenamesNeverOverwriteEachOther) {
    const fs::path a = dir_ / "a" / "icon.svg";
    const fs::path b = dir_ / "b" / "icon.svg";
    const fs::path c = dir_ / "c" / "icon.svgz";  // a .svgz of the same name collides too
    write_text(a, batch_document(0));
    write_text(b, batch_document(1));
    write_text(c, batch_document(2));
    const fs::path out = dir_ / "out";
    const std::string inputs =
        quote(a.string()) + " " + quote(b.string()) + " " + quote(c.string());
    const RunResult r =
        run("render " + inputs + " -o " + quote(out.string() + "/") + " --backend cairo");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // In input order: the first keeps the name, the others get -2 and -3, and each rename is
    // said on stderr naming both inputs.
    const RunResult first = run("render " + quote(a.string()) + " -o " +
                                quote((dir_ / "a.png").string()) + " --backend cairo");
    const RunResult third = run("render " + quote(c.string()) + " -o " +
                                quote((dir_ / "c.png").string()) + " --backend cairo");
    ASSERT_EQ(first.exit_code + third.exit_code, 0);
    EXPECT_EQ(read_file(out / "icon.png"), read_file(dir_ / "a.png"));
    EXPECT_TRUE(fs::exists(out / "icon-2.png"));
    EXPECT_EQ(read_file(out / "icon-3.png"), read_file(dir_ / "c.png"));
    EXPECT_NE(r.err.find("vellum: warning: " + a.string() + " and " + b.string()),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find((out / "icon-3.png").string()), std::string::npos) << r.err;
    const RunResult quiet =
        run("render " + inputs + " -o " + quote(out.string() + "/") + " --backend cairo --quiet");
    EXPECT_EQ(quiet.exit_code, 0);
    EXPECT_TRUE(quiet.err.empty()) << quiet.err;
}

TEST_F(Cli, ListFileAndListOnStdin) {
    std::string list;
    for (int i = 0; i < 3; ++i) {
        const fs::path in = dir_ / "in" / ("l" + std::to_string(i) + ".svg");
        write_text(in, batch_document(i));
        list += in.string() + (i == 1 ? "\r\n\n" : "\n");  // CRLF and empty lines are fine
    }
    write_text(dir_ / "list.txt", list);
    const RunResult from_file = run("render --list " + quote((dir_ / "list.txt").string()) +
                                    " -o " + quote((dir_ / "out1").string() + "/"));
    ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
    const RunResult from_stdin =
        run("render --list - -o " + quote((dir_ / "out2").string() + "/") + " --backend cairo",
            (dir_ / "list.txt").string());
    ASSERT_EQ(from_stdin.exit_code, 0) << from_stdin.err;
    for (int i = 0; i < 3; ++i) {
        const std::string name = "l" + std::to_string(i) + ".png";
        EXPECT_TRUE(fs::exists(dir_ / "out1" / name)) << name;
        EXPECT_TRUE(fs::exists(dir_ / "out2" / name)) << name;
    }
    const RunResult no_list = run("render --list " + quote((dir_ / "absent.txt").string()) +
                                  " -o " + quote(dir_.string()));
    EXPECT_EQ(no_list.exit_code, 1);
    EXPECT_EQ(no_list.err.rfind("vellum: error: ", 0), 0u) << no_list.err;
}

TEST_F(Cli, BatchUsageErrors) {
    const std::string in = quote(fixture("solid-rect.svg"));
    for (const std::string& args :
         {"render " + in + " " + in + " -o " + quote((dir_ / "x.png").string()),
          "render " + in + " - -o " + quote(dir_.string() + "/"),
          "render " + in + " -o " + quote(dir_.string() + "/") + " --jobs 0",
          "render " + in + " -o " + quote(dir_.string() + "/") + " --jobs 9999",
          "render " + in + " -o x.png --quiet --verbose", std::string("render --list")}) {
        const RunResult r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
        EXPECT_EQ(r.err.rfind("vellum: error: ", 0), 0u) << args << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(Cli, JobsTwoWritesTheSameBytesAsJobsOne) {
    std::string inputs;
    for (int i = 0; i < 12; ++i) {
        const fs::path in = dir_ / "in" / ("j" + std::to_string(i) + ".svg");
        write_text(in, batch_document(i));
        inputs += " " + quote(in.string());
    }
    for (const char* backend : {"gl", "cairo"}) {
        const fs::path one = dir_ / (std::string(backend) + "-1");
        const fs::path two = dir_ / (std::string(backend) + "-2");
        const std::string common = std::string(" --backend ") + backend;
        const RunResult r1 = run("render" + inputs + " -o " + quote(one.string() + "/") + common);
        const RunResult r2 =
            run("render" + inputs + " -o " + quote(two.string() + "/") + common + " --jobs 2");
        ASSERT_EQ(r1.exit_code, 0) << r1.err;
        ASSERT_EQ(r2.exit_code, 0) << r2.err;
        for (int i = 0; i < 12; ++i) {
            const std::string name = "j" + std::to_string(i) + ".png";
            ASSERT_TRUE(fs::exists(one / name)) << name;
            EXPECT_EQ(read_file(one / name), read_file(two / name)) << backend << " " << name;
        }
    }
}

TEST_F(Cli, ParallelJobsReportEachParseErrorAgainstItsOwnDocument) {
    // libxml2's entity loader and error handler are set per parse (svg.cpp): documents parsed
    // at once must not swap or lose their errors. Each malformed document has its error on a
    // line of its own, so a message attached to the wrong file shows.
    std::string inputs;
    std::vector<std::pair<std::string, int>> expected;
    for (int i = 0; i < 24; ++i) {
        const fs::path in = dir_ / "in" / ("p" + std::to_string(i) + ".svg");
        if (i % 2 == 0) {
            write_text(in, batch_document(i));
        } else {
            write_text(in, malformed_document(3 + i));
            expected.emplace_back(in.string(), 4 + i);
        }
        inputs += " " + quote(in.string());
    }
    for (int round = 0; round < 3; ++round) {
        const fs::path out = dir_ / ("out" + std::to_string(round));
        const RunResult r = run("render" + inputs + " -o " + quote(out.string() + "/") +
                                " --jobs 4 --backend cairo");
        EXPECT_EQ(r.exit_code, 1);
        std::set<std::string> lines;
        std::istringstream err(r.err);
        for (std::string line; std::getline(err, line);) lines.insert(line);
        EXPECT_EQ(lines.size(), expected.size()) << r.err;
        for (const auto& [file, line] : expected) {
            const std::string prefix = "vellum: error: " + file + ":" + std::to_string(line) + ":";
            bool found = false;
            for (const std::string& l : lines) found = found || l.rfind(prefix, 0) == 0;
            EXPECT_TRUE(found) << prefix << "\n" << r.err;
        }
        for (int i = 0; i < 24; i += 2) {
            EXPECT_TRUE(fs::exists(out / ("p" + std::to_string(i) + ".png"))) << i;
        }
    }
}

// Peak RSS in KiB of `vellum ARGS` run without a shell (wait4 reports that child alone).
long peak_rss_kib(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string path = VELLUM_CLI_PATH;
    argv.push_back(path.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, path.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return -1;
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        return -1;
    }
    return usage.ru_maxrss;
}

TEST_F(Cli, BatchMemoryStaysFlatOverManyDocuments) {
    // A soak: ten times the documents must not need more memory. Per-document state (the
    // scene, the image cache, plan buffers) is freed or reused; what the GL context keeps
    // (programs, targets, atlases) is bounded by the largest document, not by the count.
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed memory in its quarantine (up to 256 MiB) before reuse, so
    // RSS grows with everything ever freed: the release build's run is the measurement.
    GTEST_SKIP() << "RSS is not meaningful under AddressSanitizer's quarantine";
#endif
    constexpr int kFew = 150;
    constexpr int kMany = 1500;
    std::string few_list;
    std::string many_list;
    for (int i = 0; i < kMany; ++i) {
        const fs::path in = dir_ / "in" / ("s" + std::to_string(i) + ".svg");
        write_text(in, batch_document(i));
        (i < kFew ? few_list : many_list) += in.string() + "\n";
    }
    many_list = few_list + many_list;
    write_text(dir_ / "few.txt", few_list);
    write_text(dir_ / "many.txt", many_list);
    for (const char* backend : {"gl", "cairo"}) {
        const long few = peak_rss_kib({"render", "--list", (dir_ / "few.txt").string(), "-o",
                                       (dir_ / "out-few").string() + "/", "--backend", backend});
        const long many = peak_rss_kib({"render", "--list", (dir_ / "many.txt").string(), "-o",
                                        (dir_ / "out-many").string() + "/", "--backend", backend});
        ASSERT_GT(few, 0) << backend;
        ASSERT_GT(many, 0) << backend;
        // 8 MiB of slack for allocator noise: a leak of 6 KiB a document would exceed it.
        EXPECT_LT(many - few, 8 * 1024) << backend << ": " << few << " KiB for " << kFew
                                        << " documents, " << many << " KiB for " << kMany;
        EXPECT_TRUE(fs::exists(dir_ / "out-many" / ("s" + std::to_string(kMany - 1) + ".png")));
    }
}

TEST_F(Cli, ProgressLinesOnStderrWhenNotATerminal) {
    // --progress-delay 0 shows progress at once; stderr is a file here, so plain lines, each
    // percentage at least the one before, ending at 100 %.
    const fs::path png = dir_ / "out.png";
    const std::string base =
        "render " + quote(fixture("banner.svg")) + " -o " + quote(png.string()) + " --width 20000";
    const RunResult r = run(base + " --progress-delay 0");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::regex line_re("vellum: .*banner\\.svg: ([0-9]+)% \\([0-9.]+ s\\)");
    std::istringstream err(r.err);
    int last = -1;
    int count = 0;
    for (std::string line; std::getline(err, line);) {
        std::smatch m;
        ASSERT_TRUE(std::regex_match(line, m, line_re)) << line;
        const int percent = std::stoi(m[1]);
        EXPECT_GT(percent, last) << r.err;
        last = percent;
        ++count;
    }
    EXPECT_GE(count, 2) << r.err;  // two 8192 px tiles and a part one: several tenths
    EXPECT_EQ(last, 100) << r.err;
    // The Cairo backend reports its start and end.
    const RunResult c = run("render " + quote(fixture("solid-rect.svg")) + " -o " +
                            quote(png.string()) + " --backend cairo --progress-delay 0");
    ASSERT_EQ(c.exit_code, 0) << c.err;
    EXPECT_NE(c.err.find(": 100% ("), std::string::npos) << c.err;
    // --quiet silences it; so does a render quicker than the default delay of a second.
    const RunResult q = run(base + " --progress-delay 0 --quiet");
    ASSERT_EQ(q.exit_code, 0);
    EXPECT_TRUE(q.err.empty()) << q.err;
    const RunResult quick =
        run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(png.string()));
    ASSERT_EQ(quick.exit_code, 0);
    EXPECT_TRUE(quick.err.empty()) << quick.err;
}

}  // namespace
}  // namespace vellum

namespace vellum {
namespace {

// --resources-dir (SvgOptions::resource_dirs): an image outside the document's folder is
// refused by default, with a warning, and drawn once its folder is given.
TEST_F(Cli, ResourcesDirWidensTheImagePolicy) {
    EXPECT_NE(run("--help").out.find("--resources-dir DIR"), std::string::npos);
    fs::create_directories(dir_ / "doc");
    fs::create_directories(dir_ / "res");
    std::ofstream(dir_ / "res" / "green.svg")
        << "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
           "<rect width='10' height='10' fill='#00ff00'/></svg>";
    const fs::path doc = dir_ / "doc" / "doc.svg";
    std::ofstream(doc) << "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>\n"
                          "  <image width='10' height='10' href='../res/green.svg'/>\n</svg>\n";
    const fs::path png = dir_ / "out.png";
    const std::string base =
        "render " + quote(doc.string()) + " -o " + quote(png.string()) + " --backend cairo";
    const RunResult refused = run(base + " --verbose");
    ASSERT_EQ(refused.exit_code, 0) << refused.err;
    // The warning points at the href attribute (line 2), and names the file it refused.
    EXPECT_NE(refused.err.find(doc.string() + ":2:"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("image not rendered: image '" + doc.parent_path().string() +
                               "/../res/green.svg' is outside"),
              std::string::npos)
        << refused.err;
    EXPECT_NE(refused.err.find("is outside the document's folder"), std::string::npos)
        << refused.err;
    EXPECT_EQ(read_png(png.string())->at(5, 5), (Rgba8{0, 0, 0, 0}));
    const RunResult widened =
        run(base + " --verbose --resources-dir " + quote((dir_ / "res").string()));
    ASSERT_EQ(widened.exit_code, 0) << widened.err;
    EXPECT_EQ(widened.err.find("image not rendered"), std::string::npos) << widened.err;
    EXPECT_EQ(read_png(png.string())->at(5, 5), (Rgba8{0, 255, 0, 255}));
    // From stdin the document has no folder: only --resources-dir trees.
    const std::string abs = (dir_ / "res" / "green.svg").string();
    const fs::path piped = dir_ / "piped.svg";
    std::ofstream(piped) << "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
                            "<image width='10' height='10' href='" +
                                abs + "'/></svg>";
    const std::string from_stdin =
        "render - -o " + quote(png.string()) + " --backend cairo --verbose";
    const RunResult none = run(from_stdin, piped.string());
    ASSERT_EQ(none.exit_code, 0) << none.err;
    EXPECT_NE(none.err.find("has no folder"), std::string::npos) << none.err;
    const RunResult some =
        run(from_stdin + " --resources-dir " + quote((dir_ / "res").string()), piped.string());
    ASSERT_EQ(some.exit_code, 0) << some.err;
    EXPECT_EQ(read_png(png.string())->at(5, 5), (Rgba8{0, 255, 0, 255}));
    EXPECT_EQ(run(base + " --resources-dir").exit_code, 2);
    // A folder that does not exist is a warning (it allows nothing).
    const RunResult typo = run(base + " --resources-dir " + quote((dir_ / "nope").string()));
    EXPECT_EQ(typo.exit_code, 0);
    EXPECT_NE(typo.err.find("vellum: warning: --resources-dir " + (dir_ / "nope").string() +
                            ": No such file or directory"),
              std::string::npos)
        << typo.err;
}

// Every error names the file and the reason (issue #12, "Messages").
TEST_F(Cli, MessagesNameTheFileAndTheReason) {
    const fs::path png = dir_ / "out.png";
    const std::string to = " -o " + quote(png.string()) + " --backend cairo";
    const std::string missing = (dir_ / "absent.svg").string();
    EXPECT_EQ(run("render " + quote(missing) + to).err,
              "vellum: error: " + missing + ": No such file or directory\n");
    EXPECT_EQ(run("render " + quote(dir_.string()) + to).err,
              "vellum: error: " + dir_.string() + ": is a directory\n");
    EXPECT_EQ(run("render /dev/zero" + to).err,
              "vellum: error: /dev/zero:1:1: document is larger than the 64 MiB limit\n");
    EXPECT_FALSE(fs::exists(png));
    // The output size names the root element, where the size is declared.
    const fs::path huge = dir_ / "huge.svg";
    std::ofstream(huge) << "<?xml version='1.0'?>\n<!-- big -->\n  <svg "
                           "xmlns='http://www.w3.org/2000/svg' width='20000' height='20000'/>\n";
    const RunResult size = run("render " + quote(huge.string()) + to);
    EXPECT_EQ(
        size.err.rfind("vellum: error: " + huge.string() + ":3:3: output size 20000x20000", 0), 0u)
        << size.err;
    // Output paths: the folder and the reason, refused before rendering.
    const fs::path nowhere = dir_ / "no" / "such" / "x.png";
    const RunResult folder =
        run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(nowhere.string()));
    EXPECT_EQ(folder.exit_code, 1);
    EXPECT_EQ(folder.err, "vellum: error: " + nowhere.string() + ": cannot create a file in '" +
                              nowhere.parent_path().string() + "': No such file or directory\n");
    // -o naming a directory renders into it (a batch of one, as cp does), never over it.
    const RunResult is_dir =
        run("render " + quote(fixture("solid-rect.svg")) + " -o " + quote(dir_.string()));
    EXPECT_EQ(is_dir.exit_code, 0) << is_dir.err;
    EXPECT_TRUE(fs::is_directory(dir_));
    EXPECT_TRUE(fs::is_regular_file(dir_ / "solid-rect.png"));
    EXPECT_EQ(run("compare " + quote(missing) + " " + quote(missing)).err,
              "vellum: error: " + missing + ": No such file or directory\n");
}

// -o follows a symlink (the target gets the PNG, the link stays) and writes devices through.
TEST_F(Cli, OutputFollowsSymlinksAndWritesDevicesThrough) {
    const fs::path target = dir_ / "target.png";
    std::ofstream(target) << "old";
    const fs::path link = dir_ / "link.png";
    fs::create_symlink("target.png", link);
    const std::string in = "render " + quote(fixture("solid-rect.svg")) + " --backend cairo -o ";
    ASSERT_EQ(run(in + quote(link.string())).exit_code, 0);
    EXPECT_TRUE(fs::is_symlink(link));
    ASSERT_TRUE(read_png(target.string()).ok());
    // /dev/null stays the device (as root, a rename over it would replace the system's).
    ASSERT_EQ(run(in + "/dev/null").exit_code, 0);
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
    const RunResult full = run(in + "/dev/full");
    EXPECT_EQ(full.exit_code, 1);
    EXPECT_NE(full.err.find("/dev/full: write failed: No space left on device"), std::string::npos)
        << full.err;
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/full")));
}

}  // namespace
}  // namespace vellum
