// Geometry benchmarks (docs/architecture.md §2): segments per curve of our flattening against
// Wang's uniform bound and the greedy minimum, flattening throughput and stroking throughput, on
// the same seeded random cubics every run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "vellum/vector/flatten.h"
#include "vellum/vector/path_builder.h"
#include "vellum/vector/stroke.h"

namespace vellum {
namespace {

constexpr float kTolerance = 0.1f;  // the default device tolerance (Cairo's)

struct Cubic {
    Point p[4];
};

// 1000 random cubics in a 200 px square, fixed seed.
const std::vector<Cubic>& random_cubics() {
    static const std::vector<Cubic> cubics = [] {
        std::mt19937 rng(20191);
        std::uniform_real_distribution<float> d(0.0f, 200.0f);
        std::vector<Cubic> out(1000);
        for (Cubic& c : out) {
            for (Point& p : c.p) p = {d(rng), d(rng)};
        }
        return out;
    }();
    return cubics;
}

struct Vec {
    double x, y;
};

Vec eval(const Cubic& c, double t) {
    const double mt = 1.0 - t;
    const double w[4] = {mt * mt * mt, 3 * mt * mt * t, 3 * mt * t * t, t * t * t};
    Vec v{0, 0};
    for (int i = 0; i < 4; ++i) {
        v.x += w[i] * double{c.p[i].x};
        v.y += w[i] * double{c.p[i].y};
    }
    return v;
}

double segment_distance(Vec p, Vec a, Vec b) {
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t =
        len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// The fewest segments meeting the tolerance, greedily: from each start take the longest chord
// (binary search on its end parameter) whose sampled distance to the curve stays within tol.
int greedy_min_segments(const Cubic& c, double tol) {
    const auto chord_error = [&](double t0, double t1) {
        const Vec a = eval(c, t0), b = eval(c, t1);
        double worst = 0.0;
        for (int i = 1; i < 48; ++i) {
            worst = std::max(worst, segment_distance(eval(c, t0 + (t1 - t0) * i / 48), a, b));
        }
        return worst;
    };
    int count = 0;
    for (double t0 = 0.0; t0 < 1.0 && count < 100000;) {
        ++count;
        if (chord_error(t0, 1.0) <= tol) break;
        double lo = t0, hi = 1.0;
        for (int i = 0; i < 30; ++i) {
            const double mid = 0.5 * (lo + hi);
            (chord_error(t0, mid) <= tol ? lo : hi) = mid;
        }
        t0 = lo;
    }
    return count;
}

void BM_SegmentsPerCurve(benchmark::State& state) {
    const auto& cubics = random_cubics();
    double ours = 0, wang = 0, greedy = 0;
    for (auto _ : state) {
        ours = wang = greedy = 0;
        for (const Cubic& c : cubics) {
            ours += cubic_segment_count(c.p, kTolerance);
            wang += wang_segment_count(c.p, kTolerance);
            greedy += greedy_min_segments(c, double{kTolerance});
        }
    }
    const auto n = static_cast<double>(cubics.size());
    state.counters["ours"] = ours / n;
    state.counters["wang"] = wang / n;
    state.counters["greedy_min"] = greedy / n;
    state.counters["ours_vs_min"] = ours / greedy;
}
BENCHMARK(BM_SegmentsPerCurve)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_FlattenCubics(benchmark::State& state) {
    const auto& cubics = random_cubics();
    std::vector<Point> out;
    out.reserve(1 << 16);
    for (auto _ : state) {
        out.clear();
        for (const Cubic& c : cubics) flatten_cubic(c.p, kTolerance, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cubics.size()));
    state.counters["curves_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * static_cast<double>(cubics.size()),
        benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FlattenCubics)->Unit(benchmark::kMicrosecond);

// The cubics joined into one path (each starts where the last ended), flattened whole.
Path cubic_path() {
    PathBuilder b;
    const auto& cubics = random_cubics();
    b.move_to(cubics[0].p[0]);
    for (const Cubic& c : cubics) b.cubic_to(c.p[1], c.p[2], c.p[3]);
    return *b.finish();
}

void BM_FlattenPath(benchmark::State& state) {
    const Path path = cubic_path();
    FlatPath flat;
    for (auto _ : state) {
        flatten(path, Transform::identity(), {}, flat);
        benchmark::DoNotOptimize(flat.points.data());
    }
    state.counters["curves_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * static_cast<double>(path.verbs().size() - 1),
        benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FlattenPath)->Unit(benchmark::kMicrosecond);

void BM_StrokePath(benchmark::State& state) {
    const Path path = cubic_path();
    StrokeStyle style;
    style.width = 4.0f;
    style.join = static_cast<LineJoin>(state.range(0));
    for (auto _ : state) {
        auto stroked = stroke_to_path(path, style, kTolerance);
        benchmark::DoNotOptimize(stroked);
    }
    state.counters["curves_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * static_cast<double>(path.verbs().size() - 1),
        benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StrokePath)
    ->Arg(static_cast<int>(LineJoin::kMiter))
    ->Arg(static_cast<int>(LineJoin::kRound))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vellum

BENCHMARK_MAIN();
