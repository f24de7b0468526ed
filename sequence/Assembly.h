#pragma once
// A multi-part assembly for whole disassembly: every part loaded and given its convex pieces once; the scenes
// of the extraction problems are built from those parts (copied, never reloaded or re-decomposed).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/AssemblyFolder.h"
#include "core/Scene.h"

namespace unbolt::sequence {

struct MultiPartAssembly {
    std::shared_ptr<const Scene> scene;  ///< every part in assembled pose (no part is "the moving one" here)
    std::vector<bool> fixed;             ///< per part: stays in place (scenario.json "fixed")
    double tolerance = 0.0;              ///< the penetration tolerance of every step (absolute, scene units)
    double scale = 1.0;                  ///< L of the whole assembly
    bool rotation = false;               ///< steps planned in SE(3)
    std::string label;                   ///< folder or built-in name
    /// Per part, computed once: its box (mesh and pieces), its rotation centre and the largest distance of its
    /// points from it (as the part's own extraction scene gives them), its thinnest solid piece (infinity: none).
    std::vector<Aabb> boxes;
    std::vector<Eigen::Vector3d> centers;
    std::vector<double> radii, thinnest;

    std::size_t size() const { return scene->parts.size(); }
    const std::string& name(std::size_t part) const { return scene->parts.at(part).name; }
};

/// Wraps a loaded scene: maps its fixedParts names to parts, picks the tolerance (the given one, else the
/// scene's, else its derived one, else 1e-3 L). Throws InputError for fewer than two parts, a "fixed" name that
/// is no part, or every part fixed. (Parts that already overlap are planSequence's error.)
MultiPartAssembly prepareAssembly(std::shared_ptr<const Scene> scene, std::optional<double> tolerance = {},
                                  bool rotation = false, std::string label = {});

/// Loads an Assemble-Them-All multi-part folder (0.<ext> ... N-1.<ext>, optional scenario.json with "fixed")
/// and prepares it. A folder with a single part is an InputError saying that there is nothing to take apart.
MultiPartAssembly loadMultiPartAssembly(const std::filesystem::path& folder, const LoadOptions& options = {},
                                        bool rotation = false);

/// The scene of one extraction: `moving` first, then `others` (the parts still present), copied from `all`
/// with their pieces as built; name "<all.name>/<moving part>".
std::shared_ptr<Scene> subScene(const Scene& all, std::size_t moving, const std::vector<std::size_t>& others);

}  // namespace unbolt::sequence
