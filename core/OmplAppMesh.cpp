#include "core/OmplAppMesh.h"

#include <assimp/fast_atof.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace unbolt {

namespace fs = std::filesystem;

namespace {

using FloatKey = std::array<std::uint32_t, 3>;

std::uint32_t bitsOf(float f) {
    std::uint32_t b = 0;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

/// What assimp's parser throws here, for text that is not a number.
struct NotANumber {
    template <typename... Args>
    explicit NotANumber(Args&&...) {}
};

/// One written coordinate: the double its text means and the float assimp reads it as.
struct Written {
    double exact = 0.0;
    float read = 0.0f;
};

/// Parses the number at `c` both ways; std::nullopt when either parser refuses it. Advances `c` past it.
std::optional<Written> parseNumber(const char*& c) {
    char* end = nullptr;
    const double exact = std::strtod(c, &end);
    if (end == c) return std::nullopt;
    Written w;
    w.exact = exact;
    try {
        Assimp::fast_atoreal_move<float, NotANumber>(c, w.read);
    } catch (const NotANumber&) {
        return std::nullopt;
    }
    c = end;
    return w;
}

/// float reading -> the written double; a reading two different doubles share maps to nothing.
class WrittenPositions {
public:
    void add(const std::array<Written, 3>& p) {
        const FloatKey key{bitsOf(p[0].read), bitsOf(p[1].read), bitsOf(p[2].read)};
        const Eigen::Vector3d exact(p[0].exact, p[1].exact, p[2].exact);
        auto [it, inserted] = map_.emplace(key, exact);
        if (!inserted && it->second && *it->second != exact) it->second.reset();
    }
    /// The written value that `v` is the reading of, if one value alone reads as it.
    std::optional<Eigen::Vector3d> find(const Eigen::Vector3d& v) const {
        // Only a vertex that is a float (as assimp gives it) is one of the file's readings.
        const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
        for (int i = 0; i < 3; ++i)
            if (static_cast<double>(f[i]) != v[i]) return std::nullopt;
        auto it = map_.find({bitsOf(f[0]), bitsOf(f[1]), bitsOf(f[2])});
        return it == map_.end() ? std::nullopt : it->second;
    }

private:
    std::map<FloatKey, std::optional<Eigen::Vector3d>> map_;
};

/// Reads up to three numbers from `c` into `p`; false when fewer than three parse.
bool readTriple(const char*& c, const char* end, std::array<Written, 3>& p) {
    for (auto& w : p) {
        while (c < end && std::isspace(static_cast<unsigned char>(*c))) ++c;
        if (c >= end) return false;
        const auto n = parseNumber(c);
        if (!n) return false;
        w = *n;
    }
    return true;
}

/// The written positions of a file: one group per OBJ object (`o`/`g` block) or Collada <float_array>, and all
/// of them together.
struct FilePositions {
    std::vector<WrittenPositions> groups;
    WrittenPositions all;
    void add(const std::array<Written, 3>& p) {
        if (groups.empty()) groups.emplace_back();
        groups.back().add(p);
        all.add(p);
    }
};

void objPositions(const std::string& text, FilePositions& out) {
    std::istringstream in(text);
    std::string line;
    bool groupHasVertices = false;
    while (std::getline(in, line)) {
        const auto a = line.find_first_not_of(" \t");
        if (a == std::string::npos) continue;
        if ((line.compare(a, 2, "o ") == 0 || line.compare(a, 2, "g ") == 0) && groupHasVertices) {
            out.groups.emplace_back();
            groupHasVertices = false;
        }
        if (line.compare(a, 2, "v ") != 0) continue;
        const char* c = line.c_str() + a + 2;
        std::array<Written, 3> p;
        if (readTriple(c, line.c_str() + line.size(), p)) {
            out.add(p);
            groupHasVertices = true;
        }
    }
}

void colladaPositions(const std::string& text, FilePositions& out) {
    std::size_t at = 0;
    while ((at = text.find("<float_array", at)) != std::string::npos) {
        const std::size_t open = text.find('>', at);
        const std::size_t close = text.find("</float_array>", at);
        if (open == std::string::npos || close == std::string::npos || close < open) return;
        // Parse a bounded copy: strtod and assimp's parser stop at the first non-number character.
        const std::string body = text.substr(open + 1, close - open - 1);
        const char* c = body.c_str();
        const char* end = c + body.size();
        out.groups.emplace_back();
        std::array<Written, 3> p;
        while (readTriple(c, end, p)) out.add(p);
        at = close;
    }
}

/// Restores the vertices of `object` from `positions`: all of them, or (`partial`) those it finds; returns the
/// number restored, 0 when not all are found and not `partial`.
std::size_t restoreObject(Mesh& object, const WrittenPositions& positions, bool partial) {
    std::vector<std::optional<Eigen::Vector3d>> found;
    found.reserve(object.vertices.size());
    for (const auto& v : object.vertices) {
        found.push_back(positions.find(v));
        if (!found.back() && !partial) return 0;
    }
    std::size_t n = 0;
    for (std::size_t i = 0; i < found.size(); ++i)
        if (found[i]) object.vertices[i] = *found[i], ++n;
    return n;
}

}  // namespace

std::size_t restoreWrittenCoordinates(Part& part, const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (ext != ".obj" && ext != ".dae") return 0;
    std::ifstream in(file, std::ios::binary);
    if (!in) return 0;
    std::ostringstream s;
    s << in.rdbuf();
    FilePositions positions;
    (ext == ".obj" ? objPositions : colladaPositions)(s.str(), positions);
    // Each object from the group it was written in (the groups in file order, as assimp gives the objects), so that
    // two objects' values with the same single-precision reading stay apart; else vertex by vertex from all groups.
    std::size_t restored = 0, next = 0;
    for (auto& object : part.objects) {
        std::size_t n = 0;
        for (std::size_t g = next; g < positions.groups.size() && n == 0; ++g)
            if ((n = restoreObject(object, positions.groups[g], false)) > 0) next = g + 1;
        if (n == 0) n = restoreObject(object, positions.all, true);
        restored += n;
    }
    part.mesh = Mesh{};  // loadPartMesh's mesh: the objects one after the other
    for (const auto& object : part.objects) part.mesh.append(object);
    return restored;
}

}  // namespace unbolt
