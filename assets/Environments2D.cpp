#include "assets/Environments2D.h"

#include <png.h>

#include <cmath>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <sstream>

#include "core/Errors.h"

namespace unbolt::assets {

namespace ob = ompl::base;

// ---------------------------------------------------------------------------------------------
// Polygonal environments
// ---------------------------------------------------------------------------------------------

namespace {

bool strictlyInside(const Polygon2& poly, const Vec2& p) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 e = poly[(i + 1) % n] - poly[i];
        const Vec2 normal(e.y(), -e.x());
        if (normal.dot(p - poly[i]) >= -1e-12 * normal.norm()) return false;
    }
    return true;
}

Polygon2 box(double x0, double y0, double x1, double y1) { return rectangle(Vec2(x0, y0), Vec2(x1, y1)); }

std::string str(const Vec2& p) {
    std::ostringstream os;
    os << "(" << p.x() << ", " << p.y() << ")";
    return os.str();
}

}  // namespace

bool Environment2D::isFree(const Vec2& p) const {
    if ((p.array() < bounds[0].array()).any() || (p.array() > bounds[1].array()).any()) return false;
    for (const auto& o : obstacles)
        if (strictlyInside(o, p)) return false;
    return true;
}

double Environment2D::checkStep() const {
    double w = (bounds[1] - bounds[0]).maxCoeff();
    for (const auto& o : obstacles) w = std::min(w, width(o));
    return 0.25 * w;
}

bool Environment2D::segmentFree(const Vec2& a, const Vec2& b) const {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / checkStep())));
    for (int k = 0; k <= n; ++k)
        if (!isFree(a + (b - a) * (static_cast<double>(k) / n))) return false;
    return true;
}

Environment2D makeTunnel(double width) {
    if (!(width > 0.0) || width > 80.0)
        throw InputError("tunnel width", "must be in (0, 80]", "pass a positive width that fits the bounds");
    Environment2D env;
    std::ostringstream os;
    os << "tunnel-" << width;
    env.title = os.str();
    const double h = 0.5 * width;
    env.obstacles = {box(-30, h, 30, h + 5), box(-30, -h - 5, 30, -h)};
    env.start = Vec2::Zero();
    env.goal = Vec2(40, 0);
    env.referencePath = {env.start, env.goal};
    return env;
}

std::vector<Environment2D> paperTunnels() { return {makeTunnel(5), makeTunnel(10), makeTunnel(15)}; }

Environment2D makeRobustnessEnvironment(const std::string& name) {
    Environment2D env;
    env.title = name;
    env.start = Vec2::Zero();
    if (name == "slit") {
        // A 20 x 20 room (walls 2 thick) around the start; a 1 unit slit in the right wall.
        env.obstacles = {box(-12, -12, -10, 12), box(-10, 10, 12, 12), box(-10, -12, 12, -10),
                         box(10, -10, 12, -0.5), box(10, 0.5, 12, 10)};
        env.goal = Vec2(30, 0);
        env.referencePath = {env.start, env.goal};
    } else if (name == "corner-pocket") {
        // A block filling the lower-left corner of the world up to (20, 20); a 2 wide pocket from its top
        // edge down to just below the start.
        env.obstacles = {box(-50, -50, -1, 20), box(1, -50, 20, 20), box(-1, -50, 1, -1)};
        env.goal = Vec2(30, 30);
        env.referencePath = {env.start, Vec2(0, 22), env.goal};
    } else if (name == "l-corridor") {
        // A block [-20, 30] x [-20, 20] with a 2 wide L carved in: 20 along +x, then up to its top edge.
        env.obstacles = {box(-20, -20, -1, 20), box(-1, -20, 30, -1), box(-1, 1, 19, 20), box(21, -1, 30, 20)};
        env.goal = Vec2(20, 30);
        env.referencePath = {env.start, Vec2(20, 0), env.goal};
    } else {
        throw InputError("2-D environment " + name, "unknown environment",
                         "known: tunnel-5, tunnel-10, tunnel-15, slit, corner-pocket, l-corridor");
    }
    return env;
}

std::vector<Environment2D> robustnessEnvironments() {
    return {makeRobustnessEnvironment("slit"), makeRobustnessEnvironment("corner-pocket"),
            makeRobustnessEnvironment("l-corridor")};
}

// ---------------------------------------------------------------------------------------------
// Occupancy maps
// ---------------------------------------------------------------------------------------------

OccupancyMap::OccupancyMap(int width, int height, std::vector<unsigned char> grey, double resolution,
                           const Vec2& origin, std::string name)
    : width_(width), height_(height), resolution_(resolution), origin_(origin), name_(std::move(name)) {
    if (width <= 0 || height <= 0 || grey.size() != static_cast<std::size_t>(width) * height)
        throw InputError(name_, "image size does not match its pixel data", "check the image");
    if (!(resolution > 0.0)) throw InputError(name_, "resolution must be positive", "pass units per pixel > 0");
    occupied_.resize(grey.size());
    for (std::size_t i = 0; i < grey.size(); ++i) occupied_[i] = grey[i] < 128;
}

bool OccupancyMap::isFree(const Vec2& p) const {
    const Vec2 q = (p - origin_) / resolution_;
    if (!(q.x() >= 0.0 && q.y() >= 0.0 && q.x() < width_ && q.y() < height_)) return false;
    const int col = static_cast<int>(q.x());
    const int row = height_ - 1 - static_cast<int>(q.y());
    return !occupiedPixel(col, row);
}

namespace {

/// Maps larger than this are refused before any allocation (a corrupt header can declare 10^12 pixels).
constexpr std::size_t kMaxMapPixels = std::size_t{1} << 28;

void checkPixelCount(const std::string& path, long w, long h) {
    if (w <= 0 || h <= 0 || static_cast<std::size_t>(w) * static_cast<std::size_t>(h) > kMaxMapPixels)
        throw InputError(path, "map of " + std::to_string(w) + " x " + std::to_string(h) +
                                   " pixels is empty or larger than " + std::to_string(kMaxMapPixels) + " pixels",
                         "crop or downsample the map");
}

std::vector<unsigned char> readPgm(const std::string& path, const std::string& data, int& w, int& h) {
    std::size_t pos = 0;
    auto token = [&]() {
        for (;;) {
            while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
            if (pos < data.size() && data[pos] == '#') {
                while (pos < data.size() && data[pos] != '\n') ++pos;
                continue;
            }
            break;
        }
        std::size_t start = pos;
        while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos])) && data[pos] != '#') ++pos;
        return data.substr(start, pos - start);
    };
    const std::string magic = token();
    auto number = [&](const char* what) {
        const std::string t = token();
        char* end = nullptr;
        const long v = std::strtol(t.c_str(), &end, 10);
        if (t.empty() || *end != '\0' || v <= 0 || v > 1000000)
            throw InputError(path, std::string("bad PGM header: ") + what + " '" + t + "'", "write a valid P2/P5 file");
        return static_cast<int>(v);
    };
    w = number("width");
    h = number("height");
    const int maxval = number("maxval");
    if (maxval > 65535) throw InputError(path, "PGM maxval above 65535", "write a valid P2/P5 file");
    const std::size_t n = static_cast<std::size_t>(w) * h;
    checkPixelCount(path, w, h);
    const std::size_t bytes = maxval < 256 ? 1 : 2;
    // The smallest file these dimensions need (P5: n * bytes; P2: a digit and a separator per pixel).
    if (magic == "P5" ? data.size() < pos + 1 + n * bytes : data.size() < pos + 2 * n - 1)
        throw InputError(path, "PGM pixel data is truncated (" + std::to_string(w) + " x " + std::to_string(h) +
                                   " pixels declared)", "re-export the map");
    std::vector<unsigned char> grey(n);
    auto scale = [&](long v) { return static_cast<unsigned char>(std::min<long>(255, v * 255 / maxval)); };
    if (magic == "P5") {
        ++pos;  // the single whitespace after maxval
        for (std::size_t i = 0; i < n; ++i) {
            long v = static_cast<unsigned char>(data[pos + i * bytes]);
            if (bytes == 2) v = v * 256 + static_cast<unsigned char>(data[pos + i * bytes + 1]);
            grey[i] = scale(v);
        }
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            const std::string t = token();
            char* end = nullptr;
            const long v = std::strtol(t.c_str(), &end, 10);
            if (t.empty() || *end != '\0' || v < 0 || v > maxval)
                throw InputError(path, "PGM pixel " + std::to_string(i) + " is missing or out of range", "re-export the map");
            grey[i] = scale(v);
        }
    }
    return grey;
}

std::vector<unsigned char> readPng(const std::string& path, const std::string& data, int& w, int& h) {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&image, data.data(), data.size()))
        throw InputError(path, std::string("cannot read PNG: ") + image.message, "check that the file is a valid PNG");
    image.format = PNG_FORMAT_GRAY;
    if (image.width > 1000000 || image.height > 1000000) {
        png_image_free(&image);
        throw InputError(path, "PNG is wider or taller than 10^6 pixels", "crop or downsample the map");
    }
    w = static_cast<int>(image.width);
    h = static_cast<int>(image.height);
    try {
        checkPixelCount(path, w, h);
    } catch (...) {
        png_image_free(&image);
        throw;
    }
    std::vector<unsigned char> grey(PNG_IMAGE_SIZE(image));
    png_color white{255, 255, 255};
    if (!png_image_finish_read(&image, &white, grey.data(), 0, nullptr)) {
        const std::string msg = image.message;
        png_image_free(&image);
        throw InputError(path, "cannot decode PNG: " + msg, "check that the file is a valid PNG");
    }
    return grey;
}

}  // namespace

OccupancyMap OccupancyMap::load(const std::string& path, double resolution, const Vec2& origin) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the map image", "check the path and the file's permissions");
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return decode(data, path, resolution, origin);
}

OccupancyMap OccupancyMap::decode(const std::string& data, const std::string& where, double resolution,
                                  const Vec2& origin) {
    int w = 0, h = 0;
    std::vector<unsigned char> grey;
    if (data.size() >= 2 && data[0] == 'P' && (data[1] == '2' || data[1] == '5')) {
        grey = readPgm(where, data, w, h);
    } else if (data.size() >= 8 && static_cast<unsigned char>(data[0]) == 0x89 && data.compare(1, 3, "PNG") == 0) {
        grey = readPng(where, data, w, h);
    } else {
        throw InputError(where, "not a PGM (P2/P5) or PNG image", "convert the map to PGM or PNG");
    }
    return OccupancyMap(w, h, std::move(grey), resolution, origin, where);
}

// ---------------------------------------------------------------------------------------------
// OMPL problem
// ---------------------------------------------------------------------------------------------

Problem2D makeProblem2D(std::shared_ptr<const World2D> world, const Vec2& start, const Vec2& goal,
                        double goalThreshold) {
    if (!world->isFree(start)) {
        std::string what = "lies on an obstacle or outside " + world->name();
        if (const auto* map = dynamic_cast<const OccupancyMap*>(world.get())) {
            const Vec2 q = (start - map->lower()) / map->resolution();
            if (q.x() >= 0 && q.y() >= 0 && q.x() < map->width() && q.y() < map->height())
                what = "lies on a dark (obstacle) pixel at column " + std::to_string(static_cast<int>(q.x())) +
                       ", row " + std::to_string(map->height() - 1 - static_cast<int>(q.y())) + " of " + map->name();
            else
                what = "lies outside the map " + map->name();
        }
        throw InputError("start " + str(start), what, "choose a start on a free (light) pixel inside the map");
    }
    if (!world->isFree(goal))
        throw InputError("goal " + str(goal), "lies on an obstacle or outside " + world->name(),
                         "choose a goal on a free (light) cell inside the bounds");
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    for (int i = 0; i < 2; ++i) {
        bounds.setLow(i, world->lower()[i]);
        bounds.setHigh(i, world->upper()[i]);
    }
    space->setBounds(bounds);
    Problem2D p;
    p.world = world;
    p.si = std::make_shared<ob::SpaceInformation>(space);
    const World2D* w = world.get();
    p.si->setStateValidityChecker([w](const ob::State* s) {
        const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
        return w->isFree(Vec2(v->values[0], v->values[1]));
    });
    p.si->setStateValidityCheckingResolution(world->checkStep() / space->getMaximumExtent());
    p.si->setup();
    ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
    s[0] = start.x();
    s[1] = start.y();
    g[0] = goal.x();
    g[1] = goal.y();
    p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    const double threshold = goalThreshold > 0.0 ? goalThreshold : 0.01 * space->getMaximumExtent();
    p.pdef->setStartAndGoalStates(s, g, threshold);
    return p;
}

Problem2D makeProblem2D(const Environment2D& environment, double goalThreshold) {
    return makeProblem2D(std::make_shared<Environment2D>(environment), environment.start, environment.goal,
                         goalThreshold);
}

}  // namespace unbolt::assets
