// The vellum executable against the docs/architecture.md §6 contract: exit codes 0/1/2, the error
// message format, no output on error, stdin/stdout, --width scaling, compare.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace
}  // namespace vellum
