// SVG path data (SVG 1.1 §8.3, SVG 2 §9.3) as an adapter over the strict PathBuilder: the
// grammar, relative commands, implicit repeats, S/T reflection and the error rule live here,
// the geometry (arcs included) in vector/. The split follows lyon's svg adapter over its core
// builder.

#include "vellum/svg/path_data.h"

#include <cmath>
#include <numbers>

#include "number_parser.h"
#include "vellum/vector/path_builder.h"

namespace vellum {
namespace {

bool is_command(char c) {
    switch (c) {
        case 'M':
        case 'm':
        case 'Z':
        case 'z':
        case 'L':
        case 'l':
        case 'H':
        case 'h':
        case 'V':
        case 'v':
        case 'C':
        case 'c':
        case 'S':
        case 's':
        case 'Q':
        case 'q':
        case 'T':
        case 't':
        case 'A':
        case 'a':
            return true;
        default:
            return false;
    }
}

// Numbers each command takes per repetition.
int arg_count(char upper) {
    switch (upper) {
        case 'M':
        case 'L':
        case 'T':
            return 2;
        case 'H':
        case 'V':
            return 1;
        case 'C':
            return 6;
        case 'S':
        case 'Q':
            return 4;
        case 'A':
            return 7;
        default:
            return 0;
    }
}

class PathDataParser {
  public:
    explicit PathDataParser(std::string_view d) : s_(d) {}

    PathDataResult run() {
        PathDataResult result;
        s_.skip_ws();
        char cmd = 0;
        bool first = true;
        while (!s_.at_end()) {
            const std::size_t command_start = s_.pos();
            const char c = s_.peek();
            if (is_command(c)) {
                cmd = c;
                s_.advance();
            } else if (cmd == 0 || cmd == 'Z' || cmd == 'z' || !starts_number(c)) {
                // A number with no command to repeat (at the start or after Z), or garbage.
                fail(result, command_start, "expected a path command");
                break;
            }
            // else: an implicit repeat of the previous command.
            if (first && cmd != 'M' && cmd != 'm') {
                fail(result, command_start, "path data must start with a moveto");
                break;
            }
            first = false;
            if (!run_command(cmd, command_start, result)) break;
            // After a moveto, implicit repeats are linetos (SVG 1.1 §8.3.2).
            if (cmd == 'M') cmd = 'L';
            if (cmd == 'm') cmd = 'l';
            s_.skip_ws();
        }
        result.path = builder_.finish();
        return result;
    }

  private:
    static bool starts_number(char c) {
        return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
    }

    void fail(PathDataResult& result, std::size_t offset, std::string message) {
        result.error_offset = offset;
        result.error = std::move(message);
    }

    // Reads the arguments of one repetition of `cmd` and emits its segment. False on error,
    // with nothing emitted for this repetition (the error rule keeps what came before).
    bool run_command(char cmd, std::size_t start, PathDataResult& result) {
        const char upper = static_cast<char>(cmd & ~0x20);
        const bool rel = cmd != upper;
        if (upper == 'Z') {
            builder_.close();
            // After closepath the current point is the subpath's start (SVG 1.1 §8.3.3).
            current_ = subpath_start_;
            last_ = 'Z';
            return true;
        }
        double v[7] = {};
        const int n = arg_count(upper);
        s_.skip_ws();
        for (int i = 0; i < n; ++i) {
            if (i > 0) s_.skip_comma_ws();
            bool ok = false;
            if (upper == 'A' && (i == 3 || i == 4)) {
                // Flags are a single '0' or '1', so "a1 1 0 00 1 1" reads without separators.
                const char f = s_.at_end() ? '\0' : s_.peek();
                if (f == '0' || f == '1') {
                    v[i] = f == '1' ? 1.0 : 0.0;
                    s_.advance();
                    ok = true;
                }
            } else {
                const std::optional<double> num = s_.number();
                if (num && std::isfinite(*num) && std::abs(*num) < kMaxCoordinate) {
                    v[i] = *num;
                    ok = true;
                }
            }
            if (!ok) {
                fail(result, s_.pos(),
                     i == 0 && s_.pos() == start + 1
                         ? std::string("missing coordinates after '") + cmd + "'"
                         : std::string("bad number in '") + cmd + "' command");
                return false;
            }
        }
        s_.skip_comma_ws();
        emit(upper, rel, v);
        return true;
    }

    Point abs_point(bool rel, double x, double y) const {
        const Point p{static_cast<float>(x), static_cast<float>(y)};
        return rel ? current_ + p : p;
    }

    void emit(char upper, bool rel, const double (&v)[7]) {
        switch (upper) {
            case 'M': {
                current_ = abs_point(rel, v[0], v[1]);
                subpath_start_ = current_;
                builder_.move_to(current_);
                break;
            }
            case 'L': {
                current_ = abs_point(rel, v[0], v[1]);
                builder_.line_to(current_);
                break;
            }
            case 'H': {
                current_.x =
                    static_cast<float>(rel ? static_cast<double>(current_.x) + v[0] : v[0]);
                builder_.line_to(current_);
                break;
            }
            case 'V': {
                current_.y =
                    static_cast<float>(rel ? static_cast<double>(current_.y) + v[0] : v[0]);
                builder_.line_to(current_);
                break;
            }
            case 'C': {
                const Point c1 = abs_point(rel, v[0], v[1]);
                const Point c2 = abs_point(rel, v[2], v[3]);
                const Point p = abs_point(rel, v[4], v[5]);
                builder_.cubic_to(c1, c2, p);
                control_ = c2;
                current_ = p;
                break;
            }
            case 'S': {
                // The first control reflects the previous cubic's second control, and is the
                // current point when the previous command was not C or S (SVG 1.1 §8.3.6).
                const Point c1 =
                    last_ == 'C' || last_ == 'S' ? current_ * 2.0f - control_ : current_;
                const Point c2 = abs_point(rel, v[0], v[1]);
                const Point p = abs_point(rel, v[2], v[3]);
                builder_.cubic_to(c1, c2, p);
                control_ = c2;
                current_ = p;
                break;
            }
            case 'Q': {
                const Point c = abs_point(rel, v[0], v[1]);
                const Point p = abs_point(rel, v[2], v[3]);
                builder_.quad_to(c, p);
                control_ = c;
                current_ = p;
                break;
            }
            case 'T': {
                // Likewise for quadratics, after Q or T only (SVG 1.1 §8.3.7).
                const Point c =
                    last_ == 'Q' || last_ == 'T' ? current_ * 2.0f - control_ : current_;
                const Point p = abs_point(rel, v[0], v[1]);
                builder_.quad_to(c, p);
                control_ = c;
                current_ = p;
                break;
            }
            case 'A': {
                const Point p = abs_point(rel, v[5], v[6]);
                const Point radii{static_cast<float>(v[0]), static_cast<float>(v[1])};
                const auto rotation_rad = static_cast<float>(v[2] * std::numbers::pi / 180.0);
                builder_.arc_to(radii, rotation_rad, v[3] != 0.0, v[4] != 0.0, p);
                current_ = p;
                break;
            }
            default:
                break;
        }
        last_ = upper;
    }

    // Coordinates beyond this are treated as errors: float keeps ~7 digits, and geometry
    // beyond 1e15 user units cannot render meaningfully (products of two overflow float).
    static constexpr double kMaxCoordinate = 1e15;

    detail::NumberScanner s_;
    PathBuilder builder_;
    Point current_{};
    Point subpath_start_{};
    Point control_{};  // The last C/S second control or Q/T control, for reflection.
    char last_ = 0;    // The last command emitted, upper case.
};

}  // namespace

PathDataResult parse_path_data(std::string_view d) { return PathDataParser(d).run(); }

}  // namespace vellum
