#pragma once

// Test helpers: JPEGs made with libjpeg's encoder, for the decoders' scaled-decoding tests
// (tests/image/jpeg_test.cpp, tests/svg/image_decode_test.cpp).

// jpeglib.h needs size_t and FILE declared first.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <jpeglib.h>

namespace vellum::test {

// Encodes an RGB image (3 bytes a pixel) with libjpeg at quality 95, 4:4:4.
inline std::vector<std::uint8_t> encode_rgb(const std::vector<std::uint8_t>& rgb, int width,
                                            int height, bool progressive = false) {
    jpeg_compress_struct cinfo;
    jpeg_error_mgr err;
    cinfo.err = jpeg_std_error(&err);
    jpeg_create_compress(&cinfo);
    unsigned char* buffer = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&cinfo, &buffer, &size);
    cinfo.image_width = static_cast<JDIMENSION>(width);
    cinfo.image_height = static_cast<JDIMENSION>(height);
    cinfo.input_components = 3;
    cinfo.in_color_space = JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, 95, TRUE);
    for (int c = 0; c < 3; ++c) {
        cinfo.comp_info[c].h_samp_factor = 1;
        cinfo.comp_info[c].v_samp_factor = 1;
    }
    if (progressive) jpeg_simple_progression(&cinfo);
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
        JSAMPROW row =
            const_cast<JSAMPLE*>(rgb.data()) +
            static_cast<std::size_t>(cinfo.next_scanline) * 3 * static_cast<std::size_t>(width);
        jpeg_write_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    std::vector<std::uint8_t> out(buffer, buffer + size);
    std::free(buffer);
    return out;
}

// A smooth picture: two gradients and a soft disc, so a scaled decode can be compared with a
// box-filtered full one.
inline std::vector<std::uint8_t> smooth_picture(int width, int height) {
    const auto w = static_cast<std::size_t>(width);
    std::vector<std::uint8_t> rgb(w * static_cast<std::size_t>(height) * 3);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const double dx = x - width / 2.0;
            const double dy = y - height / 2.0;
            const double disc = std::max(0.0, 1.0 - (dx * dx + dy * dy) / (width * width / 6.0));
            std::uint8_t* p =
                &rgb[(static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)) * 3];
            p[0] = static_cast<std::uint8_t>(255 * x / (width - 1));
            p[1] = static_cast<std::uint8_t>(255 * y / (height - 1));
            p[2] = static_cast<std::uint8_t>(255 * disc);
        }
    }
    return rgb;
}

}  // namespace vellum::test
