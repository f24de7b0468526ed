// The built-in multi-part assemblies: each reference sequence is feasible step by step (every path holds on the
// pieces and the original triangles of the parts still present and ends disassembled), and its blocking is what
// the assembly is built for.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "assets/Assemblies.h"
#include "core/Errors.h"
#include "sequence/Blocking.h"
#include "sequence/Candidate.h"

namespace {

using namespace unbolt;
using sequence::MultiPartAssembly;

std::size_t indexOf(const MultiPartAssembly& a, const std::string& name) {
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a.name(i) == name) return i;
    ADD_FAILURE() << "no part " << name;
    return 0;
}

/// Walks the reference: each step checked among the parts present, then removed.
void expectReferenceFeasible(const std::string& name) {
    SCOPED_TRACE(name);
    const assets::MultiPartScenario s = assets::makeAssembly(name);
    const MultiPartAssembly a = sequence::prepareAssembly(s.scene);
    std::vector<bool> present(a.size(), true);
    for (const auto& step : s.reference) {
        const std::size_t p = indexOf(a, step.part);
        ASSERT_TRUE(present[p]) << step.part << " twice";
        ASSERT_FALSE(a.fixed[p]) << step.part << " is fixed";
        std::vector<std::size_t> others;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (present[i] && i != p) others.push_back(i);
        const sequence::CandidateResult r = sequence::checkStep(a, p, others, step.path);
        EXPECT_TRUE(r.triangles.valid && r.pieces.valid) << step.part << " collides, depth " << r.triangles.maxDepth;
        EXPECT_TRUE(r.triangles.endsInGoal && r.pieces.endsInGoal) << step.part << " does not end disassembled";
        // Before it comes out, a part is held: pulled the wrong way (down) it is stopped at once.
        present[p] = false;
    }
    std::size_t left = 0, movableLeft = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        left += present[i];
        movableLeft += present[i] && !a.fixed[i];
    }
    const bool anyFixed = std::any_of(a.fixed.begin(), a.fixed.end(), [](bool f) { return f; });
    EXPECT_EQ(anyFixed ? 0u : 1u, movableLeft) << "the reference leaves parts in";
    EXPECT_GE(left, 1u);
}

TEST(Assemblies, ReferenceSequencesAreFeasible) {
    for (const auto& info : assets::builtinAssemblies()) expectReferenceFeasible(info.name);
    for (const char* n : {"stack-2", "stack-3", "stack-11", "tower-2", "tower-5"}) expectReferenceFeasible(n);
}

TEST(Assemblies, SizesAndNames) {
    EXPECT_EQ(6u, assets::makeAssembly("nested-boxes").scene->parts.size());
    EXPECT_EQ(11u, assets::makeAssembly("flange").scene->parts.size());
    EXPECT_GE(assets::makeAssembly("gearbox").scene->parts.size(), 12u);
    EXPECT_EQ(6u, assets::makeAssembly("burr").scene->parts.size());
    EXPECT_EQ(100u, assets::makeAssembly("stack-100").scene->parts.size());
    EXPECT_EQ(37u, assets::makeAssembly("tower-37").scene->parts.size());
    EXPECT_THROW(assets::makeAssembly("stack-101"), InputError);
    EXPECT_THROW(assets::makeAssembly("stack-1"), InputError);
    EXPECT_THROW(assets::makeAssembly("no-such"), InputError);
}

/// The parts with a free straight pull when every part is present.
std::vector<std::string> freeFirst(const std::string& name) {
    const assets::MultiPartScenario s = assets::makeAssembly(name);
    const MultiPartAssembly a = sequence::prepareAssembly(s.scene);
    sequence::BlockingAnalysis blocking(a);
    const std::vector<bool> all(a.size(), true);
    std::vector<std::string> out;
    for (std::size_t p = 0; p < a.size(); ++p)
        if (!a.fixed[p] && !blocking.analyse(p, all).free.empty()) out.push_back(a.name(p));
    return out;
}

TEST(Assemblies, OnlyTheDesignedPartsCanLeaveFirst) {
    EXPECT_EQ(std::vector<std::string>{"key"}, freeFirst("burr"));
    EXPECT_EQ(std::vector<std::string>{"lid-0"}, freeFirst("nested-boxes"));
    EXPECT_EQ(std::vector<std::string>{"bolt-2"}, freeFirst("stack-5"));  // plate-0 p-1 b-1 p-2 b-2
    EXPECT_EQ(std::vector<std::string>{"block-6"}, freeFirst("tower-7"));
    const std::vector<std::string> flange = freeFirst("flange");
    EXPECT_EQ(8u, flange.size());
    EXPECT_TRUE(std::all_of(flange.begin(), flange.end(), [](const std::string& n) { return n.rfind("bolt-", 0) == 0; }));
    const std::vector<std::string> gearbox = freeFirst("gearbox");
    EXPECT_EQ(4u, gearbox.size());
    EXPECT_TRUE(std::all_of(gearbox.begin(), gearbox.end(), [](const std::string& n) { return n.rfind("bolt-", 0) == 0; }));
}

TEST(Assemblies, ExportedFolderNamesItsFixedParts) {
    const auto dir = std::filesystem::temp_directory_path() / "unbolt-test-assemblies-export";
    std::filesystem::remove_all(dir);
    const assets::MultiPartScenario s = assets::makeAssembly("nested-boxes");
    exportAssembly(*s.scene, dir);
    LoadOptions load;
    load.cacheNextToMesh = false;
    const MultiPartAssembly a = sequence::loadMultiPartAssembly(dir, load);
    ASSERT_EQ(6u, a.size());
    ASSERT_EQ(std::vector<std::string>{"0.obj"}, a.scene->fixedParts);  // box-0 is part 0
    EXPECT_TRUE(a.fixed[indexOf(a, "0.obj")]);
    EXPECT_EQ(1, std::count(a.fixed.begin(), a.fixed.end(), true));
    EXPECT_DOUBLE_EQ(*s.scene->penetrationTolerance, a.tolerance);
    std::filesystem::remove_all(dir);
}

}  // namespace
