// SVG path-data grammar: compact numbers, implicit repeats, arc flags, S/T reflection and the
// error rule (render up to the error).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "vellum/svg/path_data.h"

namespace vellum {
namespace {

std::vector<Verb> verbs_of(const Path& p) { return {p.verbs().begin(), p.verbs().end()}; }
std::vector<Point> points_of(const Path& p) { return {p.points().begin(), p.points().end()}; }

Path parse_ok(const std::string& d) {
    PathDataResult r = parse_path_data(d);
    EXPECT_FALSE(r.error_offset.has_value()) << d << ": " << r.error;
    EXPECT_TRUE(r.path.has_value()) << d;
    return r.path.value_or(Path());
}

TEST(PathData, MoveLineClose) {
    const Path p = parse_ok("M 10 20 L 30 40 Z");
    EXPECT_EQ(verbs_of(p), (std::vector<Verb>{Verb::kMove, Verb::kLine, Verb::kClose}));
    EXPECT_EQ(points_of(p), (std::vector<Point>{{10, 20}, {30, 40}}));
}

TEST(PathData, ImplicitLinetoAfterMoveto) {
    // Pairs after M are absolute linetos, after m relative ones (SVG 1.1 §8.3.2).
    const Path abs = parse_ok("M1 2 3 4 5 6");
    EXPECT_EQ(points_of(abs), (std::vector<Point>{{1, 2}, {3, 4}, {5, 6}}));
    EXPECT_EQ(verbs_of(abs), (std::vector<Verb>{Verb::kMove, Verb::kLine, Verb::kLine}));
    const Path rel = parse_ok("m1 2 3 4 5 6");
    EXPECT_EQ(points_of(rel), (std::vector<Point>{{1, 2}, {4, 6}, {9, 12}}));
}

TEST(PathData, ImplicitRepeatsOfOtherCommands) {
    const Path p = parse_ok("M0 0 H 10 20 V 5 6 l 1 1 1 1");
    EXPECT_EQ(points_of(p),
              (std::vector<Point>{{0, 0}, {10, 0}, {20, 0}, {20, 5}, {20, 6}, {21, 7}, {22, 8}}));
}

TEST(PathData, CompactNumbers) {
    // "1e2" is 100; ".5.5" is 0.5 0.5; "-.5-.5" is -0.5 -0.5.
    EXPECT_EQ(points_of(parse_ok("M1e2 0 L0 0")), (std::vector<Point>{{100, 0}, {0, 0}}));
    EXPECT_EQ(points_of(parse_ok("M.5.5L-.5-.5")),
              (std::vector<Point>{{0.5f, 0.5f}, {-0.5f, -0.5f}}));
    EXPECT_EQ(points_of(parse_ok("M1E-1,2e+1Z")), (std::vector<Point>{{0.1f, 20}}));
    EXPECT_EQ(points_of(parse_ok("M5.,+3Z")), (std::vector<Point>{{5, 3}}));
}

TEST(PathData, ArcFlagsWithoutSeparators) {
    // "a1 1 0 00 1 1" = rx 1, ry 1, rotation 0, large 0, sweep 0, to (+1, +1).
    const PathDataResult a = parse_path_data("M0 0 a1 1 0 00 1 1");
    const PathDataResult b = parse_path_data("M0 0 a1 1 0 0 0 1 1");
    ASSERT_TRUE(a.path && b.path);
    EXPECT_FALSE(a.error_offset);
    EXPECT_EQ(*a.path, *b.path);
    EXPECT_EQ(a.path->points().back(), (Point{1, 1}));
    // Flags written together with the next number: "0 011 1" = large 0, sweep 1, x 1.
    const PathDataResult c = parse_path_data("M0 0 A5 5 0 011 1");
    ASSERT_TRUE(c.path);
    EXPECT_FALSE(c.error_offset);
    EXPECT_EQ(c.path->points().back(), (Point{1, 1}));
}

TEST(PathData, ArcFlagMustBeZeroOrOne) {
    const PathDataResult r = parse_path_data("M0 0 L 5 5 A5 5 0 2 1 10 10");
    ASSERT_TRUE(r.error_offset);
    ASSERT_TRUE(r.path);
    // Everything before the bad arc stays.
    EXPECT_EQ(verbs_of(*r.path), (std::vector<Verb>{Verb::kMove, Verb::kLine}));
}

TEST(PathData, SmoothCubicReflectsOnlyAfterCubic) {
    // After C the first control is the reflection of the previous second control.
    const Path p = parse_ok("M0 0 C 0 10 10 10 10 0 S 20 -10 20 0");
    const std::vector<Point> pts = points_of(p);
    ASSERT_EQ(pts.size(), 7u);
    EXPECT_EQ(pts[4], (Point{10, -10}));  // 2·(10,0) − (10,10)
    // After L it is the current point.
    const Path q = parse_ok("M0 0 L 10 0 S 20 -10 20 0");
    const std::vector<Point> qp = points_of(q);
    ASSERT_EQ(qp.size(), 5u);
    EXPECT_EQ(qp[2], (Point{10, 0}));
    // After Q, S does not reflect the quadratic's control either.
    const Path r = parse_ok("M0 0 Q 5 5 10 0 S 20 -10 20 0");
    EXPECT_EQ(points_of(r)[3], (Point{10, 0}));
}

TEST(PathData, SmoothQuadReflectsOnlyAfterQuad) {
    const Path p = parse_ok("M0 0 Q 5 10 10 0 T 20 0");
    const std::vector<Point> pts = points_of(p);
    ASSERT_EQ(pts.size(), 5u);
    EXPECT_EQ(pts[3], (Point{15, -10}));
    // Chained T keeps reflecting the reflected control.
    const Path t = parse_ok("M0 0 Q 5 10 10 0 T 20 0 T 30 0");
    EXPECT_EQ(points_of(t)[5], (Point{25, 10}));
    // T after C: the control is the current point.
    const Path c = parse_ok("M0 0 C 0 10 10 10 10 0 T 20 0");
    EXPECT_EQ(points_of(c)[4], (Point{10, 0}));
    // Relative T after relative q.
    const Path rel = parse_ok("m0 0 q 5 10 10 0 t 10 0");
    EXPECT_EQ(points_of(rel)[3], (Point{15, -10}));
    EXPECT_EQ(points_of(rel)[4], (Point{20, 0}));
}

TEST(PathData, ErrorTruncatesAtTheBadCommand) {
    // "L 30 x": the lineto in error is dropped, the rest before it kept.
    const PathDataResult r = parse_path_data("M 10 10 L 20 20 L 30 x L 40 40");
    ASSERT_TRUE(r.error_offset.has_value());
    EXPECT_EQ(*r.error_offset, 21u);
    EXPECT_FALSE(r.error.empty());
    ASSERT_TRUE(r.path);
    EXPECT_EQ(points_of(*r.path), (std::vector<Point>{{10, 10}, {20, 20}}));
}

TEST(PathData, MissingCoordinateInImplicitRepeat) {
    const PathDataResult r = parse_path_data("M 10 10 L 20 20 30");
    ASSERT_TRUE(r.error_offset);
    ASSERT_TRUE(r.path);
    EXPECT_EQ(points_of(*r.path), (std::vector<Point>{{10, 10}, {20, 20}}));
}

TEST(PathData, MustStartWithMoveto) {
    const PathDataResult r = parse_path_data("L 10 10");
    EXPECT_TRUE(r.error_offset);
    EXPECT_EQ(*r.error_offset, 0u);
    EXPECT_FALSE(r.path);
}

TEST(PathData, EmptyAndWhitespace) {
    const PathDataResult e = parse_path_data("");
    EXPECT_FALSE(e.path);
    EXPECT_FALSE(e.error_offset);
    const PathDataResult w = parse_path_data(" \t\r\n");
    EXPECT_FALSE(w.path);
    EXPECT_FALSE(w.error_offset);
}

TEST(PathData, NumberAfterCloseIsAnError) {
    const PathDataResult r = parse_path_data("M0 0 L 10 0 Z 5 5");
    ASSERT_TRUE(r.error_offset);
    ASSERT_TRUE(r.path);
    EXPECT_EQ(verbs_of(*r.path).back(), Verb::kClose);
}

TEST(PathData, DrawAfterCloseStartsAtSubpathStart) {
    // After Z the current point is the subpath start, so the relative l is from (1, 1).
    const Path p = parse_ok("M1 1 L 5 1 Z l 0 4");
    const std::vector<Point> pts = points_of(p);
    EXPECT_EQ(pts.back(), (Point{1, 5}));
}

TEST(PathData, OverflowingNumberIsAnError) {
    const PathDataResult r = parse_path_data("M0 0 L 1e999 0");
    EXPECT_TRUE(r.error_offset);
}

// Builds mostly legal path strings from the grammar with the odd corruption, as Skia fuzzes
// its SVG parser. Seeded, so a failure reproduces.
std::string random_path(std::mt19937& rng) {
    static constexpr char kCommands[] = "MmLlHhVvCcSsQqTtAaZz";
    std::uniform_int_distribution<int> cmd(0, 19);
    std::uniform_int_distribution<int> count(1, 12);
    std::uniform_int_distribution<int> small(0, 9);
    std::uniform_real_distribution<double> coord(-1000.0, 1000.0);
    auto number = [&]() {
        std::string s;
        switch (small(rng)) {
            case 0:
                s = "." + std::to_string(small(rng));
                break;
            case 1:
                s = "-." + std::to_string(small(rng));
                break;
            case 2:
                s = std::to_string(small(rng)) + "e" + std::to_string(small(rng) - 5);
                break;
            case 3:
                s = "0";
                break;
            default: {
                char buf[32];
                std::snprintf(buf, sizeof buf, "%.3f", coord(rng));
                s = buf;
            }
        }
        return s;
    };
    std::string d = "M" + number() + " " + number();
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
        const char c = kCommands[cmd(rng)];
        d += c;
        const char upper = static_cast<char>(c & ~0x20);
        const int args = upper == 'Z'                                   ? 0
                         : upper == 'H' || upper == 'V'                 ? 1
                         : upper == 'M' || upper == 'L' || upper == 'T' ? 2
                         : upper == 'S' || upper == 'Q'                 ? 4
                         : upper == 'C'                                 ? 6
                                                                        : 7;
        const int reps = args == 0 ? 1 : 1 + small(rng) / 5;
        for (int r = 0; r < reps; ++r) {
            for (int k = 0; k < args; ++k) {
                if (upper == 'A' && (k == 3 || k == 4)) {
                    d += small(rng) < 5 ? "0" : "1";
                } else {
                    d += number();
                }
                d += small(rng) < 3 ? "," : " ";
            }
        }
        // Now and then (3 in 200 commands) a corruption: a stray letter, a lone sign or a cut.
        const int corrupt = std::uniform_int_distribution<int>(0, 199)(rng);
        if (corrupt == 0) d += "x";
        if (corrupt == 1) d += "-";
        if (corrupt == 2) d.resize(d.size() / 2);
    }
    return d;
}

TEST(PathData, RandomGrammarNeverCrashesOrProducesNonFinite) {
    std::mt19937 rng(20261213);
    int parsed_clean = 0;
    for (int i = 0; i < 3000; ++i) {
        const std::string d = random_path(rng);
        const PathDataResult r = parse_path_data(d);
        if (!r.error_offset) ++parsed_clean;
        if (r.error_offset) {
            EXPECT_LE(*r.error_offset, d.size()) << d;
        }
        if (!r.path) continue;
        for (const Point& p : r.path->points()) {
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << d;
        }
        ASSERT_EQ(r.path->verbs().front(), Verb::kMove) << d;
    }
    // Most generated strings are legal; a generator that only makes errors tests nothing.
    EXPECT_GT(parsed_clean, 1000);
}

}  // namespace
}  // namespace vellum
