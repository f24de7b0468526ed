#include "tests/core/TestGeometry.h"

#include <cmath>
#include <unistd.h>

#include <fstream>

namespace unbolt::test {


Part boxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    Part p;
    p.name = name;
    p.source = "test";
    p.mesh = boxMesh(lo, hi);
    p.pieces.push_back(ConvexPiece::fromMesh(p.mesh));
    return p;
}

std::shared_ptr<Scene> twoPartScene(Part moving, Part fixed, const std::string& name) {
    auto s = std::make_shared<Scene>();
    s->name = name;
    s->parts.push_back(std::move(moving));
    s->parts.push_back(std::move(fixed));
    return s;
}

std::filesystem::path freshDir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("unbolt-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

}  // namespace unbolt::test
