#include "tools/render/Image.h"

#include <png.h>

#include <cstdio>
#include <memory>

#include "core/Errors.h"

namespace unbolt::render {

void writePng(const std::filesystem::path& file, const Image& image) {
    const std::string where = file.string();
    const std::string tmp = where + ".tmp";
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw InputError(where, "cannot create the file", "check that the folder exists and is writable");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(f);
        std::remove(tmp.c_str());
        throw InputError(where, "cannot write the PNG", "check free disk space");
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    std::vector<png_byte> row(static_cast<std::size_t>(image.width) * 3);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) row[static_cast<std::size_t>(x) * 3 + c] = image.pixel(x, y)[c];
        png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    const bool ok = std::fclose(f) == 0;
    if (!ok || std::rename(tmp.c_str(), where.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw InputError(where, "cannot move the finished PNG into place");
    }
}

Image readPng(const std::filesystem::path& file) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, file.string().c_str()))
        throw InputError(file.string(), std::string("is not a readable PNG: ") + img.message);
    img.format = PNG_FORMAT_RGBA;
    Image out;
    out.width = static_cast<int>(img.width);
    out.height = static_cast<int>(img.height);
    out.rgba.resize(PNG_IMAGE_SIZE(img));
    if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) {
        png_image_free(&img);
        throw InputError(file.string(), std::string("cannot decode the PNG: ") + img.message);
    }
    return out;
}

}  // namespace unbolt::render
