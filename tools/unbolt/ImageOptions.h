#pragma once
// The image and animation options that `unbolt render` and `unbolt plan --render` share.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tools/render/SceneImages.h"
#include "tools/unbolt/Args.h"

namespace unbolt::cli {

/// --width, --height, --frames, --animate, --animate-frames, --fps (valued) and --cutaway, --path-line,
/// --no-caption (flags; the caller sets the caption's lines unless --no-caption).
extern const std::set<std::string> kImageOptions;
extern const std::set<std::string> kImageFlags;
/// Their --help lines.
extern const char* kImageHelp;

/// Parses them (InputError naming the option). --animate's format, and ffmpeg for .mp4, are checked here,
/// so call it before any long work.
render::ImageSettings imageSettings(const Args& args);

/// Removes the images an earlier run left in `dir` (start.png, end.png, frame_NNN.png) that this run did not write
/// (`written`), so none of them shows a path other than the folder's path.csv; says so on stderr for each.
void removeStaleImages(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& written);

}  // namespace unbolt::cli
