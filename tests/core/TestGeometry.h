#pragma once
// Small exact meshes for core tests (independent of assets/, so core is tested on its own).
#include <filesystem>
#include <memory>
#include <string>

#include "core/MeshShapes.h"
#include "core/Problem.h"
#include "core/Scene.h"

namespace unbolt::test {

/// A pure translation of the moving part.
inline Pose at(double x, double y, double z) {
    Pose p;
    p.translation = {x, y, z};
    return p;
}
using unbolt::boxMesh;  // closed box mesh, CCW outward (core/Mesh.h)
/// A part made of one box piece.
Part boxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
using unbolt::pipeMesh;   // core/MeshShapes.h
using unbolt::prismMesh;
/// Whether the problem's motion validator accepts the straight motion from a to b.
bool motionValid(const ExtractionProblem& p, const Pose& a, const Pose& b);
/// Scene of two parts.
std::shared_ptr<Scene> twoPartScene(Part moving, Part fixed, const std::string& name = "test");
/// A fresh empty folder under the system temp dir.
std::filesystem::path freshDir(const std::string& name);
/// Writes text to a file.
void writeText(const std::filesystem::path& file, const std::string& text);

}  // namespace unbolt::test
