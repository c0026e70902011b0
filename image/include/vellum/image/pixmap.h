#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace vellum {

/// One premultiplied RGBA8 pixel.
struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    friend constexpr bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// An image: premultiplied RGBA8, rows top to bottom, tightly packed (stride = 4·width).
/// Default: the 0×0 image.
class Pixmap {
  public:
    Pixmap() = default;
    /// A width×height image filled with transparent black. Sizes must be ≥ 0.
    Pixmap(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return width_ == 0 || height_ == 0; }
    std::size_t stride_bytes() const { return static_cast<std::size_t>(width_) * 4; }

    /// All pixels, row-major.
    std::span<Rgba8> pixels() { return pixels_; }
    std::span<const Rgba8> pixels() const { return pixels_; }
    std::span<Rgba8> row(int y);
    std::span<const Rgba8> row(int y) const;
    /// The pixel at (x, y); both must be in range.
    Rgba8& at(int x, int y);
    const Rgba8& at(int x, int y) const;
    /// Raw bytes (r, g, b, a per pixel).
    std::uint8_t* data() { return reinterpret_cast<std::uint8_t*>(pixels_.data()); }
    const std::uint8_t* data() const {
        return reinterpret_cast<const std::uint8_t*>(pixels_.data());
    }

    /// Sets every pixel to c.
    void fill(Rgba8 c);

  private:
    int width_ = 0;
    int height_ = 0;
    std::vector<Rgba8> pixels_;
};

}  // namespace vellum
