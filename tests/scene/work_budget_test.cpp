// The document-wide work budget (scene/work_budget.h, issue #6): estimates grow as the
// pipeline's costs do (with the device scale, the dash period, the copies `use` makes), the
// default passes the legitimate scenes (fixtures, perf scenes, the resvg corpus) with a wide
// margin, and the hostile fixtures (fixtures/fuzz/work-*.svg) are refused fast.

#include "vellum/scene/work_budget.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "vellum/scene/text_run.h"
#include "vellum/svg/svg.h"
#include "vellum/text/font_database.h"
#include "vellum/text/shape.h"
#include "vellum/vector/flatten.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

namespace fs = std::filesystem;

const SolidPaint kBlack{Color{0, 0, 0, 1}};

std::shared_ptr<const Path> circle(float r) {
    return std::make_shared<const Path>(
        PathBuilder().add_ellipse({0.0f, 0.0f}, {r, r}).finish().value());
}

std::shared_ptr<const Path> line(float length) {
    return std::make_shared<const Path>(
        PathBuilder().move_to({0.0f, 50.0f}).line_to({length, 50.0f}).finish().value());
}

Shape filled(std::shared_ptr<const Path> path) {
    return Shape{std::move(path), FillStyle{kBlack}, {}};
}

Shape stroked(std::shared_ptr<const Path> path, std::vector<float> dashes = {}) {
    StrokeFill stroke;
    stroke.paint = kBlack;
    stroke.style.width = 2.0f;
    stroke.style.dashes = std::move(dashes);
    return Shape{std::move(path), {}, stroke};
}

// A 100 × 100 scene of `shape` under `transform`, repeated `copies` times.
Scene scene_of(const Shape& shape, const Transform& transform = {}, int copies = 1) {
    Scene scene;
    scene.width = 100.0f;
    scene.height = 100.0f;
    Group g;
    g.transform = transform;
    for (int i = 0; i < copies; ++i) g.children.push_back(Node{shape});
    scene.root.children.push_back(Node{std::move(g)});
    return scene;
}

RenderOptions options_100() {
    RenderOptions o;
    o.width_px = 100;
    o.height_px = 100;
    return o;
}

double work(const Scene& scene, const RenderOptions& options = options_100()) {
    return estimate_work(scene, options).estimate.total();
}

double count(const Scene& scene, WorkKind kind) {
    return estimate_work(scene, options_100()).estimate.count(kind);
}

TEST(WorkBudget, CurveSegmentsGrowAsTheSquareRootOfTheScale) {
    // A circle's flattened segments grow as sqrt(radius / tolerance) (flatten.h's count):
    // 100× the scale, ~10× the segments; the 6–14 band leaves room for the per-node unit and
    // the estimate's rounding up of each of the 4 cubics.
    const Shape shape = filled(circle(10.0f));
    const double small = count(scene_of(shape, Transform::translate(50, 50)), WorkKind::kSegments);
    const double large =
        count(scene_of(shape, Transform::translate(50, 50) * Transform::scale(100, 100)),
              WorkKind::kSegments);
    EXPECT_GT(large, 6.0 * small);
    EXPECT_LT(large, 14.0 * small);
}

TEST(WorkBudget, CurveEstimatesTrackTheFlattenersCounts) {
    // flatten.h's estimates are what flatten() starts from; on random curves they stay within
    // 25 % of the final counts (the exact check and the secant walk move them a few percent;
    // small counts round by a whole segment).
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> coord(0.0f, 500.0f);
    for (int i = 0; i < 200; ++i) {
        const Point c[4] = {{coord(rng), coord(rng)},
                            {coord(rng), coord(rng)},
                            {coord(rng), coord(rng)},
                            {coord(rng), coord(rng)}};
        const Point q[3] = {c[0], c[1], c[3]};
        const double ce = cubic_segment_estimate(c, 0.1f);
        const double cn = cubic_segment_count(c, 0.1f);
        const double qe = quad_segment_estimate(q, 0.1f);
        const double qn = quad_segment_count(q, 0.1f);
        EXPECT_LE(std::abs(ce - cn), 0.25 * cn + 1.0) << i;
        EXPECT_LE(std::abs(qe - qn), 0.25 * qn + 1.0) << i;
    }
}

TEST(WorkBudget, CurvesAreCappedAsFlattenCapsThem) {
    // Under scale(1e12) each of the circle's 4 cubics hits flatten()'s per-curve cap.
    const Shape shape = filled(circle(50.0f));
    const double n =
        count(scene_of(shape, Transform::translate(50, 50) * Transform::scale(1e12, 1e12)),
              WorkKind::kSegments);
    EXPECT_LE(n, 4.0 * kMaxCurveSegments + 4.0);
    EXPECT_GE(n, 4.0 * kMaxCurveSegments);
}

TEST(WorkBudget, DashSegmentsFollowThePeriod) {
    // A 100-unit line dashed "1 1" has 50 dashes; halving the period doubles them.
    const double coarse =
        count(scene_of(stroked(line(100.0f), {1.0f, 1.0f})), WorkKind::kDashSegments);
    const double fine =
        count(scene_of(stroked(line(100.0f), {0.5f, 0.5f})), WorkKind::kDashSegments);
    EXPECT_NEAR(coarse, 50.0, 1.0);
    EXPECT_NEAR(fine, 2.0 * coarse, 1.0);
    // The dash count is set in user units (the dasher runs there), so a scale does not move it.
    EXPECT_NEAR(count(scene_of(stroked(line(100.0f), {1.0f, 1.0f}), Transform::scale(0.5, 0.5)),
                      WorkKind::kDashSegments),
                coarse, 1.0);
}

TEST(WorkBudget, PatternsPastTheDashCapStrokeSolid) {
    // 100 / 1e-5 × 2 = 2e7 dashes, past kMaxDashes: dash_path leaves the path solid.
    EXPECT_EQ(count(scene_of(stroked(line(100.0f), {1e-5f, 1e-5f})), WorkKind::kDashSegments), 0.0);
}

TEST(WorkBudget, UseCopiesMultiplyTheEstimate) {
    const Shape shape = stroked(circle(30.0f), {2.0f, 1.0f});
    const Transform at = Transform::translate(50, 50);
    const double one = work(scene_of(shape, at, 1));
    EXPECT_NEAR(work(scene_of(shape, at, 64)), 64.0 * one, 1e-6 * one);
}

TEST(WorkBudget, ShapesOutsideTheTargetCostOneUnit) {
    // The renderers skip what lies wholly outside the target before flattening it.
    const Shape shape = filled(circle(10.0f));
    EXPECT_EQ(work(scene_of(shape, Transform::translate(5000, 5000) * Transform::scale(100, 100))),
              1.0);
    EXPECT_GT(work(scene_of(shape, Transform::translate(50, 50) * Transform::scale(100, 100))),
              100.0);
}

TEST(WorkBudget, LayersCostTheirTargetsPixels) {
    Scene scene = scene_of(filled(circle(10.0f)), Transform::translate(50, 50));
    std::get<Group>(scene.root.children[0].item).opacity = 0.5f;
    EXPECT_EQ(estimate_work(scene, options_100()).estimate.count(WorkKind::kLayerPixels), 1e4);
}

TEST(WorkBudget, PatternTilesCountPerUseAndTheirContentOnce) {
    auto content = std::make_shared<Group>();
    content->children.push_back(Node{stroked(circle(4.0f), {0.5f, 0.5f})});
    ScenePattern pattern;
    pattern.content = content;
    pattern.tile = Rect::from_xywh(0, 0, 10, 10);
    const Shape rect{std::make_shared<const Path>(
                         PathBuilder().add_rect(Rect::from_xywh(0, 0, 100, 100)).finish().value()),
                     FillStyle{pattern},
                     {}};
    const WorkEstimate one = estimate_work(scene_of(rect), options_100()).estimate;
    const WorkEstimate many = estimate_work(scene_of(rect, {}, 10), options_100()).estimate;
    // A 10 × 10 px tile per use; its dashed content drawn per use too (Cairo draws each).
    EXPECT_EQ(one.count(WorkKind::kTilePixels), 100.0);
    EXPECT_EQ(many.count(WorkKind::kTilePixels), 1000.0);
    EXPECT_GT(one.count(WorkKind::kDashSegments), 20.0);  // 2π·4 / 1 ≈ 25 dashes
    EXPECT_NEAR(many.count(WorkKind::kDashSegments), 10.0 * one.count(WorkKind::kDashSegments),
                1e-9);
}

// Small filled text is estimated from its verb count, larger text by walking its outline:
// the two agree in magnitude at the threshold, so text neither jumps past the budget nor
// slips under it at 32 px.
TEST(WorkBudget, SmallTextEstimateMatchesTheWalkedOutline) {
    auto font = text::Font::from_file("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
    if (!font) GTEST_SKIP() << "needs DejaVu Sans";
    text::ShapeOptions shaping;
    shaping.size_px = 10.0f;
    TextRun run = make_text_run(
        text::shape(*font, "Sphinx of black quartz, judge my vow: 0123456789", shaping), {2, 60});
    run.fill = FillStyle{kBlack};
    Scene scene;
    scene.width = 1000.0f;
    scene.height = 1000.0f;
    scene.root.children.push_back(Node{run});
    RenderOptions o;
    o.width_px = 1000;
    o.height_px = 1000;
    const auto at_em = [&](double em_px) {
        o.view = Transform::scale(em_px / 10.0, em_px / 10.0);
        const WorkEstimate e = estimate_work(scene, o).estimate;
        return e.count(WorkKind::kSegments) + e.count(WorkKind::kEdgeCells);
    };
    const double small = at_em(31.9), walked = at_em(32.1);
    EXPECT_GT(small, walked / 3.0);
    EXPECT_LT(small, walked * 3.0);
    // And it grows with the run's size as the walk does: more ems, more edge cells.
    EXPECT_GT(at_em(20.0), at_em(10.0));
}

TEST(WorkBudget, CheckNamesTheKindAndTheLimit) {
    const Shape shape = stroked(circle(40.0f), {0.001f});
    Scene scene = scene_of(shape, Transform::translate(50, 50) * Transform::scale(2e9, 2e9), 64);
    RenderOptions options = options_100();
    const Status s = check_work_budget(scene, options);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().code, ErrorCode::kLimit);
    const std::string& m = s.error().message;
    EXPECT_NE(m.find("units of work"), std::string::npos) << m;
    EXPECT_NE(m.find("limit of 2e+07"), std::string::npos) << m;
    EXPECT_NE(m.find("a stroked path (dashed: "), std::string::npos) << m;
    // 0 (and negative, NaN) mean no limit.
    options.max_work = 0.0;
    EXPECT_TRUE(check_work_budget(scene, options));
    // A small scene passes the default.
    EXPECT_TRUE(check_work_budget(scene_of(shape, Transform::translate(50, 50)), options_100()));
}

// Two filled circles of the same device size, each costing `one` alone: past a limit of 1.5 ×
// `one` the second is the first item over, and the walk names the innermost positioned node on
// its path (the circle, else its group), never the first circle's.
TEST(WorkBudget, FirstOverSourceIsTheInnermostPositionedNode) {
    const Shape shape = filled(circle(40.0f));
    const Transform centre = Transform::translate(50, 50);
    const double one = work(scene_of(shape, centre));
    const double limit = 1.5 * one;
    // The first circle at 2:3, then a group at `group` holding the second at `second`.
    const auto scene_with = [&](SourcePos group, SourcePos second) {
        Scene scene;
        scene.width = 100.0f;
        scene.height = 100.0f;
        Group g;
        g.transform = centre;
        g.children.push_back(Node{shape, SourcePos{2, 3}});
        Group inner;
        inner.children.push_back(Node{shape, second});
        g.children.push_back(Node{std::move(inner), group});
        scene.root.children.push_back(Node{std::move(g)});
        return scene;
    };
    const auto first_over = [&](const Scene& scene) {
        return estimate_work(scene, options_100(), limit).first_over_source;
    };
    SourcePos at = first_over(scene_with({5, 3}, {6, 5}));
    EXPECT_EQ(at.line, 6);
    EXPECT_EQ(at.column, 5);
    at = first_over(scene_with({5, 3}, {}));
    EXPECT_EQ(at.line, 5);
    EXPECT_EQ(at.column, 3);
    at = first_over(scene_with({}, {}));
    EXPECT_EQ(at.line, 0);
    EXPECT_EQ(at.column, 0);

    // A positioned sibling walked before does not leak into an unpositioned node after it.
    Scene siblings;
    siblings.width = 100.0f;
    siblings.height = 100.0f;
    Group placed;
    placed.transform = centre;
    placed.children.push_back(Node{shape});
    siblings.root.children.push_back(Node{std::move(placed), SourcePos{4, 1}});
    Group bare;
    bare.transform = centre;
    bare.children.push_back(Node{shape});
    siblings.root.children.push_back(Node{std::move(bare)});
    at = first_over(siblings);
    EXPECT_EQ(at.line, 0);
    EXPECT_EQ(at.column, 0);

    // Within the limit nothing is named.
    const WorkReport within = estimate_work(scene_with({5, 3}, {6, 5}), options_100(), 3.0 * one);
    EXPECT_TRUE(within.first_over.empty());
    EXPECT_EQ(within.first_over_source.line, 0);
}

TEST(WorkBudget, CheckNamesThePositionWhenKnown) {
    const Shape shape = filled(circle(40.0f));
    const Transform centre = Transform::translate(50, 50);
    RenderOptions options = options_100();
    options.max_work = 1.5 * work(scene_of(shape, centre));
    Scene scene = scene_of(shape, centre, 2);
    Group& g = std::get<Group>(scene.root.children[0].item);
    g.children[1].source = SourcePos{7, 9};
    const Status placed = check_work_budget(scene, options);
    ASSERT_FALSE(placed);
    const std::string& m = placed.error().message;
    const std::string tail = ", at line 7, column 9";
    ASSERT_GE(m.size(), tail.size()) << m;
    EXPECT_EQ(m.substr(m.size() - tail.size()), tail) << m;
    // check_work_report says the same without the position, for callers that place it.
    const Status bare =
        check_work_report(estimate_work(scene, options, options.max_work), options.max_work);
    ASSERT_FALSE(bare);
    EXPECT_EQ(bare.error().code, ErrorCode::kLimit);
    EXPECT_EQ(bare.error().message + tail, m);
    // Unknown: no position in the message.
    g.children[1].source = SourcePos{};
    const Status unplaced = check_work_budget(scene, options);
    ASSERT_FALSE(unplaced);
    EXPECT_EQ(unplaced.error().message.find(", at line"), std::string::npos);
    EXPECT_TRUE(check_work_report(estimate_work(scene, options), 0.0));
}

// --- documents ---------------------------------------------------------------------------

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

text::FontDatabase make_fonts() {
    text::FontDatabaseOptions options;
    options.skip_system_fonts = true;
    text::FontDatabase fonts(options);
    (void)fonts.add_font_dir(VELLUM_FIXTURES_DIR "/fonts");
    (void)fonts.add_font_dir("/usr/share/fonts/truetype/dejavu");
    fonts.set_default_family("DejaVu Sans");
    return fonts;
}

// The estimate of rendering `file` at `width_px` wide (the document size when 0), as the CLI
// sizes it; nullopt when it does not parse.
std::optional<double> document_work(const fs::path& file, text::FontDatabase& fonts,
                                    double width_px = 0.0, double height_px = 0.0) {
    SvgOptions svg;
    svg.filename = file.filename().string();
    svg.fonts = &fonts;
    svg.base_dir = file.parent_path().string();
    auto doc = parse_svg(read_file(file), svg);
    if (!doc) return std::nullopt;
    const Scene& scene = doc->scene;
    if (!(scene.width > 0.0f) || !(scene.height > 0.0f)) return std::nullopt;
    const double w = width_px > 0.0 ? width_px : std::ceil(static_cast<double>(scene.width));
    const double h = height_px > 0.0 ? height_px
                     : width_px > 0.0
                         ? std::max(1.0, std::round(w * static_cast<double>(scene.height) /
                                                    static_cast<double>(scene.width)))
                         : std::ceil(static_cast<double>(scene.height));
    RenderOptions o;
    o.width_px = static_cast<int>(w);
    o.height_px = static_cast<int>(h);
    o.view = Transform::scale(w / static_cast<double>(scene.width),
                              h / static_cast<double>(scene.height));
    return estimate_work(scene, o).estimate.total();
}

// Legitimate documents must stay this far under the default: a margin for larger real-world
// drawings than the corpus holds.
constexpr double kLegitMargin = 20.0;
// At 8192 px (the default --max-pixels square, where the output itself costs seconds) a
// smaller margin is enough.
constexpr double kLegitMarginLarge = 10.0;

// An SVG-built scene: the second circle (line 4, column 5; the same device size as the first)
// is the first item past 1.5 × the first's cost, and its start tag is named, not its group's.
TEST(WorkBudget, FirstOverSourceNamesTheSvgElement) {
    const std::string head =
        "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='100'>\n"
        "  <circle cx='50' cy='50' r='40'/>\n";
    const std::string second =
        "  <g transform='translate(50 50)'>\n"
        "    <circle r='20' transform='scale(2)'/>\n"
        "  </g>\n";
    auto one = parse_svg(head + "</svg>\n");
    auto both = parse_svg(head + second + "</svg>\n");
    ASSERT_TRUE(one && both);
    const double limit = 1.5 * estimate_work(one->scene, options_100()).estimate.total();
    const WorkReport r = estimate_work(both->scene, options_100(), limit);
    ASSERT_FALSE(r.first_over.empty());
    EXPECT_EQ(r.first_over_source.line, 4);
    EXPECT_EQ(r.first_over_source.column, 5);
}

TEST(WorkBudget, DefaultPassesTheFixturesWithAMargin) {
    text::FontDatabase fonts = make_fonts();
    int seen = 0;
    for (const auto& entry : fs::directory_iterator(VELLUM_FIXTURES_DIR "/svg")) {
        const std::optional<double> w = document_work(entry.path(), fonts);
        if (!w) continue;
        ++seen;
        EXPECT_LT(*w * kLegitMargin, kDefaultMaxWork) << entry.path();
    }
    EXPECT_GE(seen, 3);
    // The README's 40000 px poster: the banner fixture at that width.
    const std::optional<double> poster =
        document_work(VELLUM_FIXTURES_DIR "/svg/banner.svg", fonts, 40000.0);
    ASSERT_TRUE(poster);
    EXPECT_LT(*poster * kLegitMarginLarge, kDefaultMaxWork);
}

TEST(WorkBudget, HostileFixturesAreRefusedFast) {
    // fixtures/fuzz/work-*.svg multiply work through `use`; each must be far past the default
    // and refused in well under a second (parse included; the walk stops at 64 × the limit).
    text::FontDatabase fonts = make_fonts();
    int seen = 0;
    for (const auto& entry : fs::directory_iterator(VELLUM_FIXTURES_DIR "/fuzz")) {
        if (entry.path().filename().string().rfind("work-", 0) != 0) continue;
        ++seen;
        SvgOptions svg;
        svg.fonts = &fonts;
        const auto t0 = std::chrono::steady_clock::now();
        auto doc = parse_svg(read_file(entry.path()), svg);
        ASSERT_TRUE(doc) << entry.path();
        RenderOptions o = options_100();
        const Status s = check_work_budget(doc->scene, o);
        const auto elapsed = std::chrono::steady_clock::now() - t0;
        EXPECT_FALSE(s) << entry.path();
        // 1 s: the brief's bound for refusing a hostile document, with ASan's slow-down inside.
        EXPECT_LT(elapsed, std::chrono::seconds(1)) << entry.path();
        const WorkReport r = estimate_work(doc->scene, o);
        std::printf("%s: %.3g work units\n", entry.path().filename().c_str(), r.estimate.total());
        EXPECT_GT(r.estimate.total(), 2.0 * kDefaultMaxWork) << entry.path();
    }
    EXPECT_EQ(seen, 3);
}

TEST(WorkBudget, DefaultPassesThePerfScenes) {
    const fs::path script = fs::path(VELLUM_SHARED_DIR) / "perf" / "gen_scenes.py";
    if (!fs::exists(script)) GTEST_SKIP() << "no " << script;
    const fs::path out = fs::path(VELLUM_TEST_OUT_DIR) / "work_budget_perf";
    const std::string cmd = "python3 '" + script.string() + "' '" + out.string() + "' >/dev/null";
    if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "gen_scenes.py did not run";
    text::FontDatabase fonts = make_fonts();
    int seen = 0;
    for (const auto& entry : fs::directory_iterator(out)) {
        // At the document size and at 8192 px (the default --max-pixels square).
        for (double width : {0.0, 8192.0}) {
            const std::optional<double> w = document_work(entry.path(), fonts, width);
            ASSERT_TRUE(w) << entry.path();
            std::printf("%s at %.0f px: %.3g work units\n", entry.path().filename().c_str(), width,
                        *w);
            EXPECT_LT(*w * (width > 0.0 ? kLegitMarginLarge : kLegitMargin), kDefaultMaxWork)
                << entry.path();
        }
        ++seen;
    }
    EXPECT_EQ(seen, 5);
}

TEST(WorkBudget, DefaultPassesTheResvgCorpus) {
    const fs::path root = fs::path(VELLUM_SHARED_DIR) / "conformance" / "resvg";
    const fs::path manifest = root / "manifest.tsv";
    if (!fs::exists(manifest)) GTEST_SKIP() << "no " << manifest;
    text::FontDatabase fonts = make_fonts();
    std::istringstream lines(read_file(manifest));
    std::string row;
    std::getline(lines, row);  // the header
    double worst = 0.0;
    std::string worst_id;
    int seen = 0;
    while (std::getline(lines, row)) {
        std::vector<std::string> cols;
        std::istringstream cells(row);
        for (std::string c; std::getline(cells, c, '\t');) cols.push_back(c);
        // id, category, svg_path, png_path, width, height, in_scope, ...
        if (cols.size() < 7 || cols[6] != "yes") continue;
        const std::optional<double> w =
            document_work(root / cols[2], fonts, std::stod(cols[4]), std::stod(cols[5]));
        if (!w) continue;
        ++seen;
        if (*w > worst) {
            worst = *w;
            worst_id = cols[0];
        }
    }
    std::printf("resvg corpus: %d documents, the costliest %s at %.3g work units\n", seen,
                worst_id.c_str(), worst);
    EXPECT_GT(seen, 400);
    EXPECT_LT(worst * kLegitMargin, kDefaultMaxWork) << worst_id;
}

}  // namespace
}  // namespace vellum
