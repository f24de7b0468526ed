#pragma once
// An 8-bit RGBA image, row 0 at the top, and its PNG file form (libpng).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace unbolt::render {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< width * height * 4, row-major, row 0 at the top

    const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

/// Writes an RGB PNG (alpha dropped). Throws InputError naming the file when it cannot be written.
void writePng(const std::filesystem::path& file, const Image& image);
/// Reads any 8- or 16-bit PNG as RGBA. Throws InputError naming the file when it is not a readable PNG.
Image readPng(const std::filesystem::path& file);

}  // namespace unbolt::render
