// The planner's CPU half: conservative footprints and batching (no GL context needed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "gl_plan.h"
#include "vellum/scene/canvas.h"
#include "vellum/vector/path_builder.h"

namespace vellum::gl {
namespace {

bool inside_convex(const Point* poly, int n, Point p) {
    // Points on the boundary count as inside; orientation-agnostic.
    float sign = 0.0f;
    for (int i = 0; i < n; ++i) {
        const float c = cross(poly[(i + 1) % n] - poly[i], p - poly[i]);
        if (std::fabs(c) < 1e-3f) continue;
        if (sign == 0.0f) sign = c;
        if ((c > 0.0f) != (sign > 0.0f)) return false;
    }
    return true;
}

// Whether the triangle meets the pixel square [i, i+1] × [j, j+1], by dense sampling.
bool meets_pixel(Point a, Point b, Point c, int i, int j) {
    const Point tri[3] = {a, b, c};
    for (int sy = 0; sy <= 16; ++sy) {
        for (int sx = 0; sx <= 16; ++sx) {
            const Point p{static_cast<float>(i) + static_cast<float>(sx) / 16.0f,
                          static_cast<float>(j) + static_cast<float>(sy) / 16.0f};
            if (inside_convex(tri, 3, p)) return true;
        }
    }
    return false;
}

TEST(TriangleFootprint, HoldsTheCentreOfEveryPixelTheTriangleMeets) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(0.0f, 12.0f);
    for (int trial = 0; trial < 60; ++trial) {
        const Point a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)}, c{coord(rng), coord(rng)};
        Point poly[8];
        const int n = triangle_footprint(a, b, c, poly);
        if (std::fabs(cross(b - a, c - a)) < 1e-3f) continue;
        ASSERT_GE(n, 3);
        ASSERT_LE(n, 7);
        for (int j = -1; j < 14; ++j) {
            for (int i = -1; i < 14; ++i) {
                if (!meets_pixel(a, b, c, i, j)) continue;
                const Point centre{static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f};
                EXPECT_TRUE(inside_convex(poly, n, centre))
                    << "trial " << trial << " pixel " << i << "," << j;
            }
        }
    }
}

TEST(DilatedTriangle, HoldsTheExactFootprint) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coord(0.0f, 20.0f);
    int used = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Point a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)}, c{coord(rng), coord(rng)};
        Point tri[8], poly[8];
        if (dilated_triangle(a, b, c, tri) != 3) continue;
        ++used;
        const int n = triangle_footprint(a, b, c, poly);
        for (int i = 0; i < n; ++i) {
            // Slack for the float intersection of nearly parallel lines.
            const Point centroid = (tri[0] + tri[1] + tri[2]) / 3.0f;
            const Point p = poly[i] + (poly[i] - centroid) * -1e-4f;
            EXPECT_TRUE(inside_convex(tri, 3, p)) << "trial " << trial << " vertex " << i;
        }
    }
    EXPECT_GT(used, 50);
}

TEST(TriangleFootprint, IsTighterThanTheBoundingBoxForSlivers) {
    // A thin diagonal sliver: the bbox would be 101×101 pixels.
    Point poly[8];
    const int n = triangle_footprint({0, 0}, {100, 100}, {100, 101}, poly);
    ASSERT_GE(n, 3);
    float area = 0.0f;
    for (int i = 1; i + 1 < n; ++i)
        area += 0.5f * std::fabs(cross(poly[i] - poly[0], poly[i + 1] - poly[0]));
    EXPECT_LT(area, 400.0f);
}

TEST(TriangleFootprint, DegenerateTriangleHasNone) {
    Point poly[8];
    EXPECT_EQ(triangle_footprint({0, 0}, {5, 5}, {10, 10}, poly), 0);
}

Path rect_path(float x, float y, float w, float h) {
    return *PathBuilder().add_rect(Rect::from_xywh(x, y, w, h)).finish();
}

RenderOptions options_for(Antialias aa) {
    RenderOptions o;
    o.width_px = 256;
    o.height_px = 256;
    o.antialias = aa;
    return o;
}

int batch_count(const Plan& plan) {
    int n = 0;
    for (const Step& s : plan.steps) n += s.kind == Step::Kind::kBatch ? 1 : 0;
    return n;
}

TEST(BuildPlan, DisjointPathsShareOneBatch) {
    Canvas canvas(256, 256);
    for (int i = 0; i < 4; ++i) {
        canvas.fill(rect_path(static_cast<float>(i) * 60.0f, 10, 40, 40), SolidPaint{});
    }
    Plan plan;
    build_plan(canvas.finish(), options_for(Antialias::kAnalytic), plan);
    EXPECT_EQ(batch_count(plan), 1);
    EXPECT_TRUE(plan.uses_mask);
}

// An L shape: concave, so the stencil modes must stencil it.
Path l_path(float x, float y, float size) {
    return *PathBuilder()
                .move_to({x, y})
                .line_to({x + size, y})
                .line_to({x + size, y + size / 2})
                .line_to({x + size / 2, y + size / 2})
                .line_to({x + size / 2, y + size})
                .line_to({x, y + size})
                .close()
                .finish();
}

TEST(BuildPlan, OverlappingPathsGoToLaterBatches) {
    Canvas canvas(256, 256);
    canvas.fill(l_path(10, 10, 100), SolidPaint{});
    canvas.fill(l_path(50, 50, 100), SolidPaint{});
    canvas.fill(l_path(200, 200, 20), SolidPaint{});  // joins batch 1
    Plan plan;
    build_plan(canvas.finish(), options_for(Antialias::kMsaa), plan);
    EXPECT_EQ(batch_count(plan), 2);
}

TEST(BuildPlan, ConvexPathsSkipTheStencilInStencilModes) {
    for (Antialias aa : {Antialias::kMsaa, Antialias::kNone}) {
        Canvas canvas(256, 256);
        canvas.fill(rect_path(10, 10, 100, 100), SolidPaint{});
        canvas.fill(*PathBuilder().add_ellipse({120, 120}, {60, 40}).finish(), SolidPaint{},
                    FillRule::kEvenOdd);
        Plan plan;
        build_plan(canvas.finish(), options_for(aa), plan);
        // Overlapping, yet one batch: neither writes the stencil.
        ASSERT_EQ(batch_count(plan), 1);
        const Batch& b = plan.steps[0].batch;
        EXPECT_EQ(b.stencil[0].count + b.stencil[1].count, 0u);
        EXPECT_EQ(b.cover_stencil.count, 0u);
        EXPECT_GT(b.cover.count, 0u);

        // A pentagram turns one way at every vertex but goes round twice: it must stencil.
        Canvas star(256, 256);
        PathBuilder pb;
        for (int k = 0; k < 5; ++k) {
            const double a = -1.5707963 + 2.0 * 3.14159265 * 2.0 * k / 5.0;
            const Point p{static_cast<float>(128 + 100 * std::cos(a)),
                          static_cast<float>(128 + 100 * std::sin(a))};
            k == 0 ? pb.move_to(p) : pb.line_to(p);
        }
        star.fill(*pb.close().finish(), SolidPaint{}, FillRule::kEvenOdd);
        Plan star_plan;
        build_plan(star.finish(), options_for(aa), star_plan);
        ASSERT_EQ(batch_count(star_plan), 1);
        EXPECT_GT(star_plan.steps[0].batch.stencil[1].count, 0u);
    }
}

TEST(BuildPlan, CpuMasksLiveInTheAtlasAndNeedNoBatches) {
    Canvas canvas(256, 256);
    for (int i = 0; i < 10; ++i) {
        const auto f = static_cast<float>(i) * 10.0f;
        canvas.fill(*PathBuilder().add_ellipse({60 + f, 60 + f}, {40, 30}).finish(), SolidPaint{});
    }
    Plan plan;
    PlanConfig config;
    config.cpu_mask = true;
    build_plan(canvas.finish(), options_for(Antialias::kAnalytic), plan, config);
    EXPECT_EQ(batch_count(plan), 1);  // overlapping, yet one cover draw
    ASSERT_EQ(plan.pages.size(), 1u);
    EXPECT_EQ(plan.steps[0].batch.atlas_page, 0);
    // Banded covers: several quads per ellipse, none outside its rectangle.
    EXPECT_GT(plan.steps[0].batch.cover.count, 60u);
}

TEST(BuildPlan, TrianglesSkipTheMaskAndShareABatch) {
    Canvas canvas(256, 256);
    for (int i = 0; i < 20; ++i) {
        const auto f = static_cast<float>(i);
        canvas.fill(*PathBuilder()
                         .move_to({f, f})
                         .line_to({f + 40, f})
                         .line_to({f, f + 40})
                         .close()
                         .finish(),
                    SolidPaint{});
    }
    Plan plan;
    build_plan(canvas.finish(), options_for(Antialias::kAnalytic), plan);
    EXPECT_EQ(batch_count(plan), 1);
    EXPECT_FALSE(plan.uses_mask);
}

TEST(BuildPlan, LayersBracketTheirChildren) {
    Canvas canvas(256, 256);
    canvas.save_layer(0.5f);
    canvas.fill(rect_path(10, 10, 10, 10), SolidPaint{});
    canvas.save_layer(0.5f);
    canvas.fill(rect_path(10, 10, 10, 10), SolidPaint{});
    canvas.restore();
    canvas.restore();
    Plan plan;
    build_plan(canvas.finish(), options_for(Antialias::kNone), plan);
    EXPECT_EQ(plan.max_layer_depth, 2);
    ASSERT_EQ(plan.steps.size(), 6u);
    EXPECT_EQ(plan.steps[0].kind, Step::Kind::kPushLayer);
    EXPECT_EQ(plan.steps[5].kind, Step::Kind::kPopLayer);
}

// The pixel rectangles of the quads (six vertices each) of `r`.
std::vector<Rect> quad_rects(const Plan& plan, Range r) {
    std::vector<Rect> out;
    for (std::uint32_t q = r.first; q + 6 <= r.first + r.count; q += 6) {
        Rect box;
        for (std::uint32_t k = q; k < q + 6; ++k) {
            box = box.joined(Point{plan.vertices[k].x, plan.vertices[k].y});
        }
        out.push_back(box);
    }
    return out;
}

bool in_any(const std::vector<Rect>& rects, float x, float y) {
    return std::any_of(rects.begin(), rects.end(), [&](const Rect& b) {
        return x >= b.left && x < b.right && y >= b.top && y < b.bottom;
    });
}

// Issue #13: a cover shades the pixels the path covers, not its bounding box: every pixel of a
// ring is under a cover quad, the middle of its hole under none.
TEST(BuildPlan, CpuMaskCoversSkipTheInsideOfARing) {
    Canvas canvas(256, 256);
    canvas.fill(*PathBuilder()
                     .add_ellipse({128, 128}, {100, 100})
                     .add_ellipse({128, 128}, {80, 80})
                     .finish(),
                SolidPaint{}, FillRule::kEvenOdd);
    Plan plan;
    PlanConfig config;
    config.cpu_mask = true;
    build_plan(canvas.finish(), options_for(Antialias::kAnalytic), plan, config);
    ASSERT_EQ(batch_count(plan), 1);
    const std::vector<Rect> quads = quad_rects(plan, plan.steps[0].batch.cover);
    ASSERT_FALSE(quads.empty());
    for (int y = 0; y < 256; ++y) {
        for (int x = 0; x < 256; ++x) {
            const float cx = static_cast<float>(x) + 0.5f, cy = static_cast<float>(y) + 0.5f;
            const float d = std::hypot(cx - 128.0f, cy - 128.0f);
            if (d > 81.0f && d < 99.0f) {
                EXPECT_TRUE(in_any(quads, cx, cy)) << x << ", " << y << " is in the ring";
            }
            if (d < 40.0f) {
                EXPECT_FALSE(in_any(quads, cx, cy)) << x << ", " << y << " is in the hole";
            }
        }
    }
}

// Issue #13: a layer is composited over what its content drew, not over the whole target.
TEST(BuildPlan, ALayerCompositesOnlyItsContent) {
    Canvas canvas(256, 256);
    canvas.save_layer(0.5f);
    canvas.fill(rect_path(10, 10, 10, 10), SolidPaint{});
    canvas.fill(rect_path(40, 30, 10, 10), SolidPaint{});
    canvas.restore();
    const Scene scene = canvas.finish();
    for (Antialias aa : {Antialias::kAnalytic, Antialias::kMsaa}) {
        Plan plan;
        build_plan(scene, options_for(aa), plan);
        const auto pop = std::find_if(plan.steps.begin(), plan.steps.end(), [](const Step& s) {
            return s.kind == Step::Kind::kPopLayer;
        });
        ASSERT_NE(pop, plan.steps.end());
        const std::vector<Rect> quads = quad_rects(plan, pop->composite);
        ASSERT_EQ(quads.size(), 1u);
        const Rect& q = quads[0];
        // Both rectangles, and at most their pixel fringe more.
        EXPECT_LE(q.left, 10.0f);
        EXPECT_LE(q.top, 10.0f);
        EXPECT_GE(q.right, 50.0f);
        EXPECT_GE(q.bottom, 40.0f);
        EXPECT_GE(q.left, 8.0f);
        EXPECT_GE(q.top, 8.0f);
        EXPECT_LE(q.right, 52.0f);
        EXPECT_LE(q.bottom, 42.0f);
    }
}

FlatPath flat_polygon(std::initializer_list<Point> pts) {
    FlatPath f;
    for (Point p : pts) {
        f.points.push_back(p);
        f.bounds = f.bounds.joined(p);
    }
    f.contours.push_back(Contour{0, static_cast<std::uint32_t>(f.points.size()), true});
    return f;
}

TEST(AccumulateCoverage, PixelAlignedSquareIsExactlyOneInsideAndZeroOutside) {
    const FlatPath f = flat_polygon({{2, 2}, {6, 2}, {6, 5}, {2, 5}});
    std::vector<float> w(64);
    std::vector<double> scratch;
    accumulate_coverage(f, 0, 0, 8, 8, scratch, w.data(), 8);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const bool inside = x >= 2 && x < 6 && y >= 2 && y < 5;
            EXPECT_EQ(std::fabs(w[static_cast<std::size_t>(y * 8 + x)]), inside ? 1.0f : 0.0f)
                << x << "," << y;
        }
    }
}

TEST(AccumulateCoverage, SumsToTheSignedAreaAndHalvesAHalfPixelEdge) {
    // A triangle with a half-pixel left edge: total ∫ winding = its area.
    const FlatPath f = flat_polygon({{1.5f, 1}, {9, 1}, {9, 7}});
    std::vector<float> w(120);
    std::vector<double> scratch;
    accumulate_coverage(f, 0, 0, 12, 10, scratch, w.data(), 12);
    double sum = 0;
    for (float v : w) sum += static_cast<double>(v);
    EXPECT_NEAR(std::fabs(sum), 0.5 * 7.5 * 6.0, 1e-4);
    // Pixel (8, 1): over x ∈ [8, 9] the hypotenuse y = 1 + 0.8·(x − 1.5) lies at y ≥ 6.2,
    // below the pixel, so the pixel is wholly inside; (10, 1) is wholly outside.
    EXPECT_NEAR(std::fabs(w[1 * 12 + 8]), 1.0f, 1e-5f);
    EXPECT_NEAR(w[1 * 12 + 10], 0.0f, 1e-6f);
}

TEST(AccumulateCoverage, OffTargetPartsStillCount) {
    // Half the square lies left of the rectangle: the visible half must still be inside.
    const FlatPath f = flat_polygon({{-4, 1}, {3, 1}, {3, 3}, {-4, 3}});
    std::vector<float> w(24);
    std::vector<double> scratch;
    accumulate_coverage(f, 0, 0, 6, 4, scratch, w.data(), 6);
    EXPECT_NEAR(std::fabs(w[1 * 6 + 0]), 1.0f, 1e-6f);
    EXPECT_NEAR(std::fabs(w[1 * 6 + 2]), 1.0f, 1e-6f);
    EXPECT_NEAR(w[1 * 6 + 3], 0.0f, 1e-6f);
}

// Winding number of point p around the closed polygon (crossing count with signs).
int winding_at(const FlatPath& f, Point p) {
    int w = 0;
    const auto& pts = f.points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Point a = pts[i], b = pts[(i + 1) % pts.size()];
        if ((a.y <= p.y) != (b.y <= p.y)) {
            const float x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x < p.x) w += b.y > a.y ? 1 : -1;
        }
    }
    return w;
}

TEST(AccumulateCoverage, MatchesSupersampledWindingOnAChordStar) {
    // The obviously-correct twin: the mean winding over 24 × 24 samples per pixel. Each edge
    // through a pixel can shift the sampled mean by up to about 1/24 per crossing row: 0.2
    // covers the few edges per pixel of this 40-point star.
    FlatPath f;
    for (int i = 0; i < 40; ++i) {
        const double a = 2.0 * 3.14159265358979 * i * 0.4137;
        f.points.push_back(
            {static_cast<float>(32 + 28 * std::cos(a)), static_cast<float>(32 + 28 * std::sin(a))});
        f.bounds = f.bounds.joined(f.points.back());
    }
    f.contours.push_back(Contour{0, 40, true});
    std::vector<float> w(64 * 64);
    std::vector<double> scratch;
    accumulate_coverage(f, 0, 0, 64, 64, scratch, w.data(), 64);
    constexpr int kSamples = 24;
    double worst = 0.0;
    for (int y = 0; y < 64; y += 3) {
        for (int x = 0; x < 64; x += 3) {
            double sum = 0.0;
            for (int sy = 0; sy < kSamples; ++sy) {
                for (int sx = 0; sx < kSamples; ++sx) {
                    sum += winding_at(
                        f, {static_cast<float>(x) + (static_cast<float>(sx) + 0.5f) / kSamples,
                            static_cast<float>(y) + (static_cast<float>(sy) + 0.5f) / kSamples});
                }
            }
            const double mean = sum / (kSamples * kSamples);
            worst = std::max(
                worst, std::fabs(std::fabs(mean) - std::fabs(static_cast<double>(
                                                       w[static_cast<std::size_t>(y * 64 + x)]))));
        }
    }
    EXPECT_LT(worst, 0.2);
}

TEST(BuildPlan, LongChordStarGoesThroughTheCpuMask) {
    Canvas canvas(256, 256);
    PathBuilder b;
    for (int i = 0; i < 130; ++i) {
        const double a = 2.0 * 3.14159265358979 * i * 0.4137;
        const Point p{static_cast<float>(128 + 120 * std::cos(a)),
                      static_cast<float>(128 + 120 * std::sin(a))};
        if (i == 0) {
            b.move_to(p);
        } else {
            b.line_to(p);
        }
    }
    canvas.fill(*b.close().finish(), SolidPaint{}, FillRule::kEvenOdd);
    Plan plan;
    build_plan(canvas.finish(), options_for(Antialias::kAnalytic), plan);
    EXPECT_EQ(plan.pages.size(), 1u);
}

TEST(AccumulateCoverageU8, IsTheFloatWindingWithTheRuleAppliedAndRounded) {
    // The obviously-correct twin: accumulate_coverage's float windings with the shader's old
    // rules applied, then rounded to bytes. ±1 allows the two sums to straddle a rounding
    // boundary (they add the same deltas, but the float output rounds the double sum first).
    FlatPath f;
    for (int i = 0; i < 40; ++i) {
        const double a = 2.0 * 3.14159265358979 * i * 0.4137;
        f.points.push_back({static_cast<float>(30.3 + 28 * std::cos(a)),
                            static_cast<float>(31.7 + 27 * std::sin(a))});
        f.bounds = f.bounds.joined(f.points.back());
    }
    f.contours.push_back(Contour{0, 40, true});
    for (const FillRule rule : {FillRule::kNonZero, FillRule::kEvenOdd}) {
        std::vector<float> w(64 * 64);
        std::vector<double> scratch;
        accumulate_coverage(f, 0, 0, 64, 64, scratch, w.data(), 64);
        CoverageScratch s;
        std::vector<std::uint8_t> bytes(64 * 64, 0xAB);  // poison: every byte must be written
        std::vector<std::pair<int, int>> spans;
        accumulate_coverage_u8(f, rule, 0, 0, 64, 64, s, bytes.data(), 64, &spans);
        ASSERT_EQ(spans.size(), 64u);
        int nonzero = 0;
        for (int y = 0; y < 64; ++y) {
            for (int x = 0; x < 64; ++x) {
                const auto i = static_cast<std::size_t>(y * 64 + x);
                double c = std::fabs(static_cast<double>(w[i]));
                if (rule == FillRule::kEvenOdd) c = 1.0 - std::fabs(1.0 - std::fmod(c, 2.0));
                const double expected = std::round(std::clamp(c, 0.0, 1.0) * 255.0);
                EXPECT_NEAR(static_cast<double>(bytes[i]), expected, 1.0) << x << "," << y;
                const auto [first, last] = spans[static_cast<std::size_t>(y)];
                if (bytes[i] != 0) {
                    ++nonzero;
                    EXPECT_GE(x, first);
                    EXPECT_LT(x, last);
                }
            }
        }
        EXPECT_GT(nonzero, 1000);
        // The scratch contract: deltas are left all zero for the next path.
        for (double d : s.deltas) ASSERT_EQ(d, 0.0);
        for (double d : scratch) ASSERT_EQ(d, 0.0);
    }
}

TEST(AccumulateCoverageU8, APathOffTheRightSideFillsToTheEdge) {
    // The rectangle is clipped at x = 6 while the square runs to x = 10: the winding never
    // returns to zero inside the rectangle, so the tail columns must read as covered.
    const FlatPath f = flat_polygon({{2, 1}, {10, 1}, {10, 3}, {2, 3}});
    CoverageScratch s;
    std::vector<std::uint8_t> bytes(6 * 4, 0xAB);
    accumulate_coverage_u8(f, FillRule::kNonZero, 0, 0, 6, 4, s, bytes.data(), 6);
    EXPECT_EQ(bytes[1 * 6 + 1], 0);
    EXPECT_EQ(bytes[1 * 6 + 2], 255);
    EXPECT_EQ(bytes[1 * 6 + 5], 255);
    EXPECT_EQ(bytes[3 * 6 + 5], 0);
}

// Many ellipses through the CPU atlas: enough vertices for several sink chunks.
Scene many_ellipses(int count) {
    Canvas canvas(256, 256);
    for (int i = 0; i < count; ++i) {
        const auto f = static_cast<float>(i % 50) * 4.0f;
        canvas.fill(*PathBuilder().add_ellipse({30 + f, 40 + f}, {25, 35}).finish(), SolidPaint{});
    }
    return canvas.finish();
}

TEST(BuildPlan, ASinkGetsTheSameFrameInBoundedChunks) {
    const Scene scene = many_ellipses(1400);
    PlanConfig config;
    config.cpu_mask = true;
    Plan whole;
    build_plan(scene, options_for(Antialias::kAnalytic), whole, config);
    Plan chunked;
    std::size_t vertices = 0;
    int chunks = 0;
    build_plan(scene, options_for(Antialias::kAnalytic), chunked, config, [&](Plan& chunk) {
        ++chunks;
        vertices += chunk.vertices.size();
        // A chunk ends soon after the vertex bound (one path's covers may overshoot it).
        EXPECT_LT(chunk.vertices.size(), kSinkSegmentVertices + 4096);
        for (const AtlasPage& page : chunk.pages) EXPECT_LE(page.height, kSinkAtlasRows);
        EXPECT_NE(chunk.modes & (1u << static_cast<unsigned>(Mode::kAtlasCoverage)), 0u);
    });
    EXPECT_GT(chunks, 1);
    // The same covers: banding does not depend on where chunks end.
    EXPECT_EQ(vertices, whole.vertices.size());
    EXPECT_TRUE(chunked.steps.empty());
}

TEST(BuildPlan, ShapesOutsideTheTargetAreSkippedButNearStrokesAreNot) {
    Canvas canvas(256, 256);
    canvas.fill(rect_path(300, 10, 20, 20), SolidPaint{});  // wholly right of the target
    StrokeStyle style;
    style.width = 8;
    // The line lies 2 px above the target; its 8 px stroke reaches 2 px into it.
    canvas.stroke(*PathBuilder().move_to({10, -2}).line_to({100, -2}).finish(), SolidPaint{},
                  style);
    Plan plan;
    build_plan(canvas.finish(), options_for(Antialias::kMsaa), plan);
    // Only the stroke: a convex rectangle, so two fan triangles drawn straight and no
    // stencil (the skipped square would add two more).
    ASSERT_EQ(batch_count(plan), 1);
    const Batch& b = plan.steps[0].batch;
    EXPECT_EQ(b.cover.count + b.cover_stencil.count, 6u);
}

}  // namespace
}  // namespace vellum::gl
