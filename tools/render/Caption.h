#pragma once
// A caption written into an image: lines of text on a light band along the bottom edge (FreeType, with
// Debian's DejaVu Sans from fonts-dejavu-core read at run time).
#include <filesystem>
#include <string>
#include <vector>

#include "tools/render/Image.h"

namespace unbolt::render {

/// The font captions are set in: the first of DejaVu Sans's usual places that exists; empty when none does.
std::filesystem::path captionFont();

/// Draws `lines` (UTF-8) bottom-aligned over the image's full width, dark text on a light translucent band,
/// the text height a 40th of the image's height (at least 8 pixels); a line too long is cut at the right
/// edge. Returns false (and leaves the image as it was) when there is no font or FreeType fails.
bool drawCaption(Image& image, const std::vector<std::string>& lines);

}  // namespace unbolt::render
