#include "tests/core/TestGeometry.h"

#include <cmath>
#include <unistd.h>

#include <fstream>

#include <ompl/base/ScopedState.h>

namespace unbolt::test {


Part boxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    Part p;
    p.name = name;
    p.source = "test";
    p.mesh = boxMesh(lo, hi);
    p.pieces.push_back(ConvexPiece::fromMesh(p.mesh));
    return p;
}

bool motionValid(const ExtractionProblem& p, const Pose& a, const Pose& b) {
    ompl::base::ScopedState<> s1(p.si), s2(p.si);
    p.setState(s1.get(), a);
    p.setState(s2.get(), b);
    return p.si->checkMotion(s1.get(), s2.get());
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
