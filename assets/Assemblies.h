#pragma once
// The built-in multi-part assemblies (mm), for whole disassembly: every part a union of exact boxes, in
// assembled pose, with the parts that stay in place named in Scene::fixedParts and a reference sequence known by
// construction (each step a straight pull that holds with the parts still present).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Scene.h"

namespace unbolt::assets {

struct ReferenceStep {
    std::string part;        ///< the part's name
    std::vector<Pose> path;  ///< its extraction, relative to assembled (rotation about its rotation centre)
};

struct MultiPartScenario {
    std::shared_ptr<Scene> scene;  ///< scene->fixedParts: the parts that stay; penetration tolerance set
    std::vector<ReferenceStep> reference;  ///< a feasible order, every movable part once
    double clearance = 0.0;  ///< the sliding fits' radial gap (mm)
};

struct AssemblyInfo {
    std::string name, summary;
    std::function<MultiPartScenario()> make;
};

/// nested-boxes, flange, gearbox, burr, stack-10, tower-10.
const std::vector<AssemblyInfo>& builtinAssemblies();

/// A built-in by name; "stack-N" and "tower-N" for N in [2, 100]. InputError for an unknown name or N.
MultiPartScenario makeAssembly(const std::string& name);

/// Three open boxes nested in each other, each with its lid: outer lid, inner lids and inner boxes must come
/// out in one order (the outermost box stays).
MultiPartScenario nestedBoxes(int levels = 3, double clearance = 0.2);
/// A flange on a base plate: a gasket between them, eight square bolts through both into the base (the base
/// stays). Bolts in any order, then the flange, then the gasket.
MultiPartScenario boltedFlange(double clearance = 0.2);
/// A gearbox: housing (stays) with four bolt posts, lid, four bolts, two shafts with collars, two meshing
/// gears, four bearings (14 parts).
MultiPartScenario gearbox(double clearance = 0.2);
/// A six-piece burr whose key piece alone slides out first.
MultiPartScenario burr(double clearance = 0.2);
/// N parts: a base (stays), then plates and bolts alternately; each bolt passes its plate into the one below
/// and its head sits in a pocket of the plate above: top-down order, one part at a time.
MultiPartScenario boltedStack(int parts, double clearance = 0.2);
/// N tabbed blocks, the base staying: each block's tab sits in a pocket of the block above.
MultiPartScenario interlockingTower(int parts, double clearance = 0.2);

}  // namespace unbolt::assets
