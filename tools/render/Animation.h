#pragma once
// Animations of rendered frames: animated GIF (giflib) and MP4 (through the ffmpeg binary, when installed).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tools/render/Image.h"

namespace unbolt::render {

/// Receives the frames of one animation, in order, and writes its file whole or not at all (a temporary
/// file renamed by finish(); destroyed unfinished, it leaves nothing).
class AnimationWriter {
public:
    virtual ~AnimationWriter() = default;
    /// Appends `frame` (width x height of the writer), shown for `periods` frame periods (1 / fps each).
    virtual void add(const Image& frame, int periods = 1) = 0;
    /// Completes the file. Throws InputError naming it when it cannot be written.
    virtual void finish() = 0;
};

/// Throws InputError("--animate FILE", ...) unless FILE ends in .gif or .mp4 and, for .mp4, ffmpeg is on
/// the PATH (a clear "install ffmpeg" error, exit 2 in the CLI). Cheap: call it before planning or rendering.
void checkAnimationFile(const std::filesystem::path& file);

/// A writer for FILE (.gif or .mp4, as checkAnimationFile accepts) of width x height frames at `fps`. A GIF
/// has one global 256-colour palette, made by median cut (giflib's GifQuantizeBuffer) over `paletteSamples`
/// (e.g. the first, middle and last frame): every frame maps each colour to its nearest palette entry, so a
/// pixel that does not change between frames keeps its exact palette index (no flicker).
std::unique_ptr<AnimationWriter> openAnimation(const std::filesystem::path& file, int width, int height, double fps,
                                               const std::vector<const Image*>& paletteSamples);

/// A decoded GIF: every frame composited onto the canvas as a viewer shows it, and its delay (1/100 s).
struct GifFrames {
    std::vector<Image> frames;
    std::vector<int> delays;
};
/// Reads an animated (or still) GIF with giflib. Throws InputError naming the file when it is not one.
GifFrames readGif(const std::filesystem::path& file);

/// The executable `name` found on the PATH, if any.
std::optional<std::filesystem::path> findOnPath(const std::string& name);

}  // namespace unbolt::render
