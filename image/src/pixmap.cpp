#include "vellum/image/pixmap.h"

#include <algorithm>
#include <cassert>

namespace vellum {

Pixmap::Pixmap(int width, int height)
    : width_(width),
      height_(height),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    assert(width >= 0 && height >= 0);
}

std::span<Rgba8> Pixmap::row(int y) {
    assert(y >= 0 && y < height_);
    return std::span<Rgba8>(pixels_).subspan(
        static_cast<std::size_t>(y) * static_cast<std::size_t>(width_),
        static_cast<std::size_t>(width_));
}

std::span<const Rgba8> Pixmap::row(int y) const {
    assert(y >= 0 && y < height_);
    return std::span<const Rgba8>(pixels_).subspan(
        static_cast<std::size_t>(y) * static_cast<std::size_t>(width_),
        static_cast<std::size_t>(width_));
}

Rgba8& Pixmap::at(int x, int y) {
    assert(x >= 0 && x < width_);
    return row(y)[static_cast<std::size_t>(x)];
}

const Rgba8& Pixmap::at(int x, int y) const {
    assert(x >= 0 && x < width_);
    return row(y)[static_cast<std::size_t>(x)];
}

void Pixmap::fill(Rgba8 c) { std::fill(pixels_.begin(), pixels_.end(), c); }

}  // namespace vellum
