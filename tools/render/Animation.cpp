#include "tools/render/Animation.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/Errors.h"

extern char** environ;

namespace unbolt::render {

namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string where(const fs::path& file) { return "--animate " + file.string(); }

// ---- GIF (giflib) ----

class GifWriter final : public AnimationWriter {
public:
    GifWriter(const fs::path& file, int width, int height, double fps, const std::vector<const Image*>& samples)
        : file_(file), tmp_(file.string() + ".tmp"), width_(width), height_(height),
          periodCs_(std::max(2, static_cast<int>(100.0 / fps + 0.5))) {
        makePalette(samples);
        int err = 0;
        // Opened here, not by EGifOpenFileName, which creates files readable by their owner only.
        const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd < 0)
            throw InputError(where(file_), std::string("cannot create the file: ") + std::strerror(errno),
                             "check that the folder exists and is writable");
        gif_ = EGifOpenFileHandle(fd, &err);
        if (!gif_) {
            ::close(fd);
            std::remove(tmp_.c_str());
            throw InputError(where(file_), std::string("cannot start the GIF: ") + GifErrorString(err));
        }
        try {
            EGifSetGifVersion(gif_, true);
            ColorMapObject* map = GifMakeMapObject(256, palette_.data());
            const int ok = map ? EGifPutScreenDesc(gif_, width_, height_, 8, 0, map) : GIF_ERROR;
            GifFreeMapObject(map);  // EGifPutScreenDesc keeps its own copy
            check(ok);
            // Loop forever (the NETSCAPE2.0 application extension, repetitions 0).
            static const GifByteType app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
            static const GifByteType loop[] = {1, 0, 0};
            check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE));
            check(EGifPutExtensionBlock(gif_, sizeof app, app));
            check(EGifPutExtensionBlock(gif_, sizeof loop, loop));
            check(EGifPutExtensionTrailer(gif_));
        } catch (...) {
            discard();
            throw;
        }
    }

    ~GifWriter() override { discard(); }

    void add(const Image& frame, int periods) override {
        if (frame.width != width_ || frame.height != height_) throw std::logic_error("GIF frame of another size");
        std::vector<GifByteType> index(static_cast<std::size_t>(width_) * height_);
        for (std::size_t i = 0; i < index.size(); ++i) index[i] = nearest(&frame.rgba[i * 4]);
        // Only the rectangle that changed since the previous frame is stored (the rest stays on the canvas).
        int x0 = 0, y0 = 0, x1 = width_ - 1, y1 = height_ - 1;
        if (!previous_.empty()) {
            x0 = width_, y0 = height_, x1 = -1, y1 = -1;
            for (int y = 0; y < height_; ++y)
                for (int x = 0; x < width_; ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
                    if (index[i] == previous_[i]) continue;
                    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
                }
            if (x1 < 0) x0 = y0 = x1 = y1 = 0;  // nothing changed: one unchanged pixel
        }
        GraphicsControlBlock gcb{};
        gcb.DisposalMode = DISPOSE_DO_NOT;
        gcb.UserInputFlag = false;
        gcb.DelayTime = periodCs_ * std::max(1, periods);
        gcb.TransparentColor = NO_TRANSPARENT_COLOR;
        GifByteType ext[4];
        EGifGCBToExtension(&gcb, ext);
        check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, sizeof ext, ext));
        const int w = x1 - x0 + 1;
        check(EGifPutImageDesc(gif_, x0, y0, w, y1 - y0 + 1, false, nullptr));
        for (int y = y0; y <= y1; ++y) check(EGifPutLine(gif_, &index[static_cast<std::size_t>(y) * width_ + x0], w));
        previous_ = std::move(index);
    }

    void finish() override {
        int err = 0;
        const int ok = EGifCloseFile(gif_, &err);
        gif_ = nullptr;
        if (ok != GIF_OK) {
            std::remove(tmp_.c_str());
            throw InputError(where(file_), std::string("cannot write the GIF: ") + GifErrorString(err), "check free disk space");
        }
        if (std::rename(tmp_.c_str(), file_.c_str()) != 0) {
            std::remove(tmp_.c_str());
            throw InputError(where(file_), "cannot move the finished GIF into place");
        }
    }

private:
    void discard() {
        if (!gif_) return;
        int err = 0;
        EGifCloseFile(gif_, &err);
        gif_ = nullptr;
        std::remove(tmp_.c_str());
    }

    void check(int ok) {
        if (ok == GIF_OK) return;
        const int err = gif_ ? gif_->Error : 0;
        throw InputError(where(file_), std::string("cannot write the GIF: ") + GifErrorString(err), "check free disk space");
    }

    void makePalette(const std::vector<const Image*>& samples) {
        std::vector<GifByteType> r, g, b;
        for (const Image* s : samples)
            for (std::size_t i = 0; i + 3 < s->rgba.size(); i += 4) {
                r.push_back(s->rgba[i]);
                g.push_back(s->rgba[i + 1]);
                b.push_back(s->rgba[i + 2]);
            }
        palette_.fill(GifColorType{0, 0, 0});
        if (r.empty()) return;
        std::vector<GifByteType> out(r.size());
        int size = 256;
        if (GifQuantizeBuffer(static_cast<unsigned>(r.size()), 1, &size, r.data(), g.data(), b.data(), out.data(),
                              palette_.data()) != GIF_OK)
            throw std::runtime_error("giflib could not build a palette");
        used_ = std::max(1, size);
        // giflib's median cut works on 5 bits per channel and returns box means without the low 3 bits (the
        // background 247 becomes 240): each entry becomes the exact mean of the 8-bit pixels it was given.
        std::vector<std::array<double, 4>> sum(256, {0, 0, 0, 0});
        for (std::size_t i = 0; i < out.size(); ++i) {
            auto& s = sum[out[i]];
            s[0] += r[i], s[1] += g[i], s[2] += b[i], s[3] += 1;
        }
        for (int k = 0; k < used_; ++k)
            if (sum[k][3] > 0) {
                const auto mean = [&](int c) { return static_cast<GifByteType>(sum[k][c] / sum[k][3] + 0.5); };
                palette_[k] = GifColorType{mean(0), mean(1), mean(2)};
            }
    }

    /// The palette entry nearest (squared RGB distance, lowest index on ties) to an RGBA pixel, memoised.
    GifByteType nearest(const std::uint8_t* p) {
        const std::uint32_t key = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
        if (known_.empty()) known_.assign(1u << 24, false), memo_.assign(1u << 24, 0);
        if (known_[key]) return memo_[key];
        int best = 0, bestD = 1 << 30;
        for (int k = 0; k < used_; ++k) {
            const int dr = p[0] - palette_[k].Red, dg = p[1] - palette_[k].Green, db = p[2] - palette_[k].Blue;
            const int d = dr * dr + dg * dg + db * db;
            if (d < bestD) bestD = d, best = k;
        }
        known_[key] = true;
        return memo_[key] = static_cast<GifByteType>(best);
    }

    fs::path file_;
    std::string tmp_;
    int width_, height_, periodCs_;
    GifFileType* gif_ = nullptr;
    std::array<GifColorType, 256> palette_{};
    int used_ = 1;
    std::vector<bool> known_;
    std::vector<GifByteType> memo_;
    std::vector<GifByteType> previous_;
};

// ---- MP4 (the ffmpeg binary, raw RGB frames on its stdin) ----

class Mp4Writer final : public AnimationWriter {
public:
    Mp4Writer(const fs::path& file, int width, int height, double fps)
        : file_(file), tmp_(file.string() + ".tmp"), width_(width), height_(height) {
        const auto ffmpeg = findOnPath("ffmpeg");
        if (!ffmpeg) checkAnimationFile(file);  // throws the "install ffmpeg" error
        char size[32], rate[32];
        std::snprintf(size, sizeof size, "%dx%d", width, height);
        std::snprintf(rate, sizeof rate, "%.6g", fps);
        // H.264 players want yuv420p, which wants even sizes: pad by one pixel where needed.
        const std::vector<std::string> args = {ffmpeg->string(), "-hide_banner", "-loglevel", "error", "-y",
                                               "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-framerate", rate,
                                               "-i", "pipe:0", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                               "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", tmp_};
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        int fds[2];
        if (::pipe(fds) != 0) throw std::runtime_error("pipe() failed for ffmpeg");
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
        posix_spawn_file_actions_addclose(&actions, fds[1]);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(fds[0]);
        if (rc != 0) {
            ::close(fds[1]);
            throw InputError(where(file_), std::string("cannot start ffmpeg: ") + std::strerror(rc),
                             "install it (Debian: apt-get install ffmpeg) or write a .gif");
        }
        pipe_ = ::fdopen(fds[1], "wb");
        if (!pipe_) {
            ::close(fds[1]);
            closeAndWait();
            throw std::runtime_error("fdopen() failed for ffmpeg's stdin");
        }
        // A dying ffmpeg must fail the write (EPIPE), not kill unbolt with SIGPIPE.
        previousSigpipe_ = std::signal(SIGPIPE, SIG_IGN);
        row_.resize(static_cast<std::size_t>(width_) * height_ * 3);
    }

    ~Mp4Writer() override {
        if (pid_ > 0) {
            closeAndWait();
            std::remove(tmp_.c_str());
        }
        std::signal(SIGPIPE, previousSigpipe_);
    }

    void add(const Image& frame, int periods) override {
        if (frame.width != width_ || frame.height != height_) throw std::logic_error("MP4 frame of another size");
        for (std::size_t i = 0; i < row_.size() / 3; ++i)
            for (int c = 0; c < 3; ++c) row_[i * 3 + c] = frame.rgba[i * 4 + c];
        for (int k = 0; k < std::max(1, periods); ++k)
            if (std::fwrite(row_.data(), 1, row_.size(), pipe_) != row_.size()) {
                const int status = closeAndWait();
                std::remove(tmp_.c_str());
                throw InputError(where(file_), "ffmpeg stopped reading the frames (exit status " +
                                                   std::to_string(status) + ")", "see its message above");
            }
    }

    void finish() override {
        const int status = closeAndWait();
        if (status != 0) {
            std::remove(tmp_.c_str());
            throw InputError(where(file_), "ffmpeg failed (exit status " + std::to_string(status) + ")",
                             "see its message above");
        }
        if (std::rename(tmp_.c_str(), file_.c_str()) != 0) {
            std::remove(tmp_.c_str());
            throw InputError(where(file_), "cannot move the finished MP4 into place");
        }
    }

private:
    /// Closes ffmpeg's stdin and waits for it: its exit status (-1 if it died of a signal or the close failed).
    int closeAndWait() {
        const bool flushed = !pipe_ || std::fclose(pipe_) == 0;
        pipe_ = nullptr;
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        return WIFEXITED(status) && flushed ? WEXITSTATUS(status) : -1;
    }

    fs::path file_;
    std::string tmp_;
    int width_, height_;
    pid_t pid_ = -1;
    FILE* pipe_ = nullptr;
    void (*previousSigpipe_)(int) = SIG_DFL;
    std::vector<std::uint8_t> row_;
};

}  // namespace

std::optional<fs::path> findOnPath(const std::string& name) {
    const char* env = std::getenv("PATH");
    const std::string path = env ? env : "/usr/bin:/bin";
    std::size_t begin = 0;
    while (begin <= path.size()) {
        std::size_t end = path.find(':', begin);
        if (end == std::string::npos) end = path.size();
        const fs::path candidate = fs::path(end > begin ? path.substr(begin, end - begin) : ".") / name;
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        begin = end + 1;
    }
    return std::nullopt;
}

void checkAnimationFile(const fs::path& file) {
    const std::string ext = lowerExtension(file);
    if (ext != ".gif" && ext != ".mp4")
        throw InputError(where(file), "unknown animation format \"" + ext + "\"", "name a .gif or .mp4 file");
    if (ext == ".mp4" && !findOnPath("ffmpeg"))
        throw InputError(where(file), "writing MP4 needs ffmpeg, which is not on the PATH",
                         "install it (Debian: apt-get install ffmpeg) or write a .gif");
}

std::unique_ptr<AnimationWriter> openAnimation(const fs::path& file, int width, int height, double fps,
                                               const std::vector<const Image*>& paletteSamples) {
    checkAnimationFile(file);
    if (lowerExtension(file) == ".mp4") return std::make_unique<Mp4Writer>(file, width, height, fps);
    return std::make_unique<GifWriter>(file, width, height, fps, paletteSamples);
}

GifFrames readGif(const fs::path& file) {
    int err = 0;
    GifFileType* gif = DGifOpenFileName(file.c_str(), &err);
    if (!gif) throw InputError(file.string(), std::string("is not a readable GIF: ") + GifErrorString(err));
    const auto fail = [&](const std::string& what) {
        int e = 0;
        DGifCloseFile(gif, &e);
        throw InputError(file.string(), what);
    };
    if (DGifSlurp(gif) != GIF_OK) fail(std::string("cannot decode the GIF: ") + GifErrorString(gif->Error));
    const int w = gif->SWidth, h = gif->SHeight;
    Image canvas;
    canvas.width = w;
    canvas.height = h;
    canvas.rgba.assign(static_cast<std::size_t>(w) * h * 4, 255);
    const auto setPixel = [&](Image& img, int x, int y, const GifColorType& c) {
        std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
        p[0] = c.Red, p[1] = c.Green, p[2] = c.Blue, p[3] = 255;
    };
    if (gif->SColorMap && gif->SBackGroundColor < gif->SColorMap->ColorCount)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) setPixel(canvas, x, y, gif->SColorMap->Colors[gif->SBackGroundColor]);
    const Image background = canvas;
    GifFrames out;
    for (int i = 0; i < gif->ImageCount; ++i) {
        const SavedImage& im = gif->SavedImages[i];
        const GifImageDesc& d = im.ImageDesc;
        const ColorMapObject* map = d.ColorMap ? d.ColorMap : gif->SColorMap;
        if (!map) fail("frame " + std::to_string(i) + " has no colour table");
        GraphicsControlBlock gcb{DISPOSAL_UNSPECIFIED, false, 0, NO_TRANSPARENT_COLOR};
        DGifSavedExtensionToGCB(gif, i, &gcb);
        const Image before = canvas;
        for (int y = 0; y < d.Height; ++y)
            for (int x = 0; x < d.Width; ++x) {
                const int cx = d.Left + x, cy = d.Top + y;
                const int k = im.RasterBits[static_cast<std::size_t>(y) * d.Width + x];
                if (cx >= w || cy >= h || k == gcb.TransparentColor || k >= map->ColorCount) continue;
                setPixel(canvas, cx, cy, map->Colors[k]);
            }
        out.frames.push_back(canvas);
        out.delays.push_back(gcb.DelayTime);
        if (gcb.DisposalMode == DISPOSE_PREVIOUS) canvas = before;
        if (gcb.DisposalMode == DISPOSE_BACKGROUND)
            for (int y = d.Top; y < std::min(h, d.Top + d.Height); ++y)
                for (int x = d.Left; x < std::min(w, d.Left + d.Width); ++x)
                    std::memcpy(&canvas.rgba[(static_cast<std::size_t>(y) * w + x) * 4],
                                &background.rgba[(static_cast<std::size_t>(y) * w + x) * 4], 4);
    }
    DGifCloseFile(gif, &err);
    return out;
}

}  // namespace unbolt::render
