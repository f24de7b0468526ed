#include "tools/render/Caption.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstdint>
#include <memory>

namespace unbolt::render {

namespace fs = std::filesystem;

fs::path captionFont() {
    for (const char* f : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
                          "/usr/share/fonts/dejavu/DejaVuSans.ttf"}) {
        std::error_code ec;
        if (fs::is_regular_file(f, ec)) return f;
    }
    return {};
}

namespace {

/// The next code point of UTF-8 text at `i` (advancing it); a malformed byte reads as '?'.
char32_t nextCodePoint(const std::string& s, std::size_t& i) {
    const auto c = static_cast<unsigned char>(s[i++]);
    if (c < 0x80) return c;
    const int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) > s.size()) return U'?';
    char32_t cp = c & (0x3F >> extra);
    for (int k = 0; k < extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
    return cp;
}

/// Blends `value` (0..255 coverage) of colour `rgb` into the pixel at (x, y), when it lies in the image.
void blend(Image& image, int x, int y, const std::uint8_t* rgb, int value) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height || value <= 0) return;
    std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
    for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>((p[c] * (255 - value) + rgb[c] * value) / 255);
}

}  // namespace

bool drawCaption(Image& image, const std::vector<std::string>& lines) {
    if (lines.empty() || image.width <= 0 || image.height <= 0) return true;
    const fs::path font = captionFont();
    if (font.empty()) return false;
    FT_Library library = nullptr;
    if (FT_Init_FreeType(&library)) return false;
    const std::unique_ptr<FT_LibraryRec_, decltype(&FT_Done_FreeType)> libraryGuard(library, FT_Done_FreeType);
    FT_Face face = nullptr;
    if (FT_New_Face(library, font.c_str(), 0, &face)) return false;
    const std::unique_ptr<FT_FaceRec_, decltype(&FT_Done_Face)> faceGuard(face, FT_Done_Face);
    const int size = std::max(8, image.height / 40);
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size))) return false;
    const int lineHeight = static_cast<int>(face->size->metrics.height >> 6);
    const int ascender = static_cast<int>(face->size->metrics.ascender >> 6);
    const int pad = std::max(2, size / 3);
    const int band = static_cast<int>(lines.size()) * lineHeight + 2 * pad;
    // The band: the image lightened towards white.
    static const std::uint8_t white[3] = {255, 255, 255}, ink[3] = {25, 25, 30};
    for (int y = std::max(0, image.height - band); y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) blend(image, x, y, white, 190);
    int baseline = image.height - band + pad + ascender;
    for (const std::string& line : lines) {
        int penX = pad;
        for (std::size_t i = 0; i < line.size() && penX < image.width;) {
            if (FT_Load_Char(face, nextCodePoint(line, i), FT_LOAD_RENDER)) continue;
            const FT_GlyphSlot g = face->glyph;
            for (unsigned r = 0; r < g->bitmap.rows; ++r)
                for (unsigned c = 0; c < g->bitmap.width; ++c)
                    blend(image, penX + g->bitmap_left + static_cast<int>(c), baseline - g->bitmap_top + static_cast<int>(r),
                          ink, g->bitmap.buffer[r * g->bitmap.pitch + c]);
            penX += static_cast<int>(g->advance.x >> 6);
        }
        baseline += lineHeight;
    }
    return true;
}

}  // namespace unbolt::render
