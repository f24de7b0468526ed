#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/AssemblyFolder.h"
#include "core/Errors.h"
#include "core/MeshIO.h"
#include "core/Problem.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;
namespace fs = std::filesystem;
using test::boxMesh;
using test::freshDir;
using test::writeText;

namespace {
std::string objText(const Mesh& m) {
    std::ostringstream out;
    for (const auto& v : m.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : m.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    return out.str();
}
std::string stlText(const Mesh& m) {
    std::ostringstream out;
    out << "solid s\n";
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d n =
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
        out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
        for (int k : t) out << "vertex " << m.vertices[k].x() << " " << m.vertices[k].y() << " " << m.vertices[k].z() << "\n";
        out << "endloop\nendfacet\n";
    }
    out << "endsolid s\n";
    return out.str();
}
std::string plyText(const Mesh& m) {
    std::ostringstream out;
    out << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.triangles.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& v : m.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return out.str();
}
std::string base64(const std::string& in) {
    static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                           static_cast<unsigned char>(in[i + 2]);
        for (int k = 3; k >= 0; --k) out += tbl[(v >> (6 * k)) & 63];
    }
    if (i < in.size()) {
        unsigned v = static_cast<unsigned char>(in[i]) << 16;
        if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
        out += tbl[(v >> 18) & 63];
        out += tbl[(v >> 12) & 63];
        out += i + 1 < in.size() ? tbl[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}
std::string gltfText(const Mesh& m) {
    std::string buffer;
    Aabb box = m.bounds();
    for (const auto& v : m.vertices)
        for (int k = 0; k < 3; ++k) {
            const float f = static_cast<float>(v[k]);
            buffer.append(reinterpret_cast<const char*>(&f), 4);
        }
    const std::size_t indexOffset = buffer.size();
    for (const auto& t : m.triangles)
        for (int k : t) {
            const std::uint32_t u = static_cast<std::uint32_t>(k);
            buffer.append(reinterpret_cast<const char*>(&u), 4);
        }
    std::ostringstream out;
    out << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
        << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
        << R"("buffers":[{"byteLength":)" << buffer.size()
        << R"(,"uri":"data:application/octet-stream;base64,)" << base64(buffer) << R"("}],)"
        << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << indexOffset << R"(},)"
        << R"({"buffer":0,"byteOffset":)" << indexOffset << R"(,"byteLength":)" << buffer.size() - indexOffset
        << R"(}],"accessors":[{"bufferView":0,"componentType":5126,"count":)" << m.vertices.size()
        << R"(,"type":"VEC3","min":[)" << box.min.x() << "," << box.min.y() << "," << box.min.z() << R"(],"max":[)"
        << box.max.x() << "," << box.max.y() << "," << box.max.z() << R"(]},)"
        << R"({"bufferView":1,"componentType":5125,"count":)" << 3 * m.triangles.size() << R"(,"type":"SCALAR"}]})";
    return out.str();
}

// Moving cube 2x2x2 on top of a 6x6x1 plate.
void writeBasicAssembly(const fs::path& dir, const std::string& ext = "obj") {
    const Mesh cube = boxMesh({-1, -1, 1.01}, {1, 1, 3});
    const Mesh plate = boxMesh({-3, -3, 0}, {3, 3, 1});
    auto text = [&](const Mesh& m) {
        if (ext == "stl") return stlText(m);
        if (ext == "ply") return plyText(m);
        if (ext == "gltf") return gltfText(m);
        return objText(m);
    };
    writeText(dir / ("0." + ext), text(cube));
    writeText(dir / ("1." + ext), text(plate));
}

std::string loadError(const fs::path& dir) {
    try {
        loadAssembly(dir);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

class FormatTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FormatTest, LoadsTheSameAssemblyFromEveryFormat) {
    const fs::path dir = freshDir("fmt-" + GetParam());
    writeBasicAssembly(dir, GetParam());
    auto scene = loadAssembly(dir);
    ASSERT_EQ(scene->parts.size(), 2u);
    EXPECT_EQ(scene->parts[0].pieces.size(), 1u);  // a convex component is used as is
    EXPECT_FALSE(scene->parts[0].decomposed);
    EXPECT_NEAR(scene->moving().bounds().min.z(), 1.01, 1e-6);
    EXPECT_NEAR(scene->scale(), 6.0, 1e-6);
    EXPECT_EQ(scene->units, "units");  // no scenario.json: no unit is claimed (not "mm")
    // The cube rests 0.01 above the plate: hulls apart, no box nesting.
    EXPECT_EQ(makeProblem(scene).startStatus, StartStatus::AlreadySeparated);
}
INSTANTIATE_TEST_SUITE_P(AssimpFormats, FormatTest, ::testing::Values("obj", "stl", "ply", "gltf"));

TEST(AssemblyFolder, ScenarioJsonIsApplied) {
    const fs::path dir = freshDir("json-ok");
    writeBasicAssembly(dir);
    writeText(dir / "scenario.json", R"({"name": "cube", "units": "m", "rotation": true, "penetration_tolerance": 0.002})");
    auto scene = loadAssembly(dir);
    EXPECT_EQ(scene->name, "cube");
    EXPECT_EQ(scene->units, "m");
    EXPECT_TRUE(scene->rotationAllowed);
    ASSERT_TRUE(scene->penetrationTolerance.has_value());
    EXPECT_DOUBLE_EQ(*scene->penetrationTolerance, 0.002);
}

TEST(AssemblyFolder, MovingKeyChoosesTheMovingPart) {
    const fs::path dir = freshDir("json-moving");
    writeBasicAssembly(dir);
    writeText(dir / "scenario.json", R"({"moving": "1.obj"})");
    auto scene = loadAssembly(dir);
    EXPECT_EQ(scene->moving().name, "1.obj");
}

TEST(AssemblyFolderErrors, EachBadInputGetsOneClearError) {
    // Missing folder.
    EXPECT_NE(loadError("/nonexistent/unbolt/asm").find("does not exist"), std::string::npos);
    // Empty folder.
    const fs::path empty = freshDir("err-empty");
    EXPECT_NE(loadError(empty).find("no part meshes"), std::string::npos);
    // Only the moving part.
    const fs::path lone = freshDir("err-lone");
    writeText(lone / "0.obj", objText(boxMesh({0, 0, 0}, {1, 1, 1})));
    EXPECT_NE(loadError(lone).find("no fixed part"), std::string::npos);
    // A gap in the numbering.
    const fs::path gap = freshDir("err-gap");
    writeText(gap / "0.obj", objText(boxMesh({0, 0, 0}, {1, 1, 1})));
    writeText(gap / "2.obj", objText(boxMesh({2, 0, 0}, {3, 1, 1})));
    EXPECT_NE(loadError(gap).find("part 1 is missing"), std::string::npos);
    // Unreadable and empty meshes.
    const fs::path junk = freshDir("err-junk");
    writeBasicAssembly(junk);
    writeText(junk / "1.obj", "this is not a mesh\x01\x02\n");
    const std::string junkError = loadError(junk);
    EXPECT_NE(junkError.find("1.obj"), std::string::npos) << junkError;
    writeText(junk / "1.obj", "");
    EXPECT_NE(loadError(junk).find("empty"), std::string::npos);
    // NaN vertex.
    const fs::path nan = freshDir("err-nan");
    writeBasicAssembly(nan);
    std::string text = objText(boxMesh({-3, -3, 0}, {3, 3, 1}));
    text.replace(text.find("v ") + 2, 2, "nan ");
    writeText(nan / "1.obj", text);
    const std::string nanError = loadError(nan);
    EXPECT_TRUE(nanError.find("NaN") != std::string::npos || nanError.find("cannot read") != std::string::npos)
        << nanError;
    // An open mesh is not an error: it loads as its surface (tests/core/test_trust.cpp).
    const fs::path open = freshDir("err-open");
    writeBasicAssembly(open);
    Mesh holed = boxMesh({-3, -3, 0}, {3, 3, 1});
    holed.triangles.pop_back();
    writeText(open / "1.obj", objText(holed));
    EXPECT_EQ(loadError(open), "");
    // A part number too long for an int is named, not an internal error.
    const fs::path big = freshDir("err-bignumber");
    writeBasicAssembly(big);
    writeText(big / "99999999999999999999.obj", objText(boxMesh({-3, -3, 0}, {3, 3, 1})));
    EXPECT_NE(loadError(big).find("too large"), std::string::npos);
    // Two files for one part.
    const fs::path twice = freshDir("err-twice");
    writeBasicAssembly(twice);
    writeText(twice / "1.stl", stlText(boxMesh({-3, -3, 0}, {3, 3, 1})));
    EXPECT_NE(loadError(twice).find("two files for part 1"), std::string::npos);
}

TEST(AssemblyFolderErrors, ScenarioJsonUnknownKeysWrongTypesAndBadTolerance) {
    const fs::path dir = freshDir("err-json");
    writeBasicAssembly(dir);
    writeText(dir / "scenario.json", R"({"unit": "mm"})");
    const std::string unknown = loadError(dir);
    EXPECT_NE(unknown.find("unknown key \"unit\""), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("scenario.json"), std::string::npos);
    writeText(dir / "scenario.json", R"({"rotation": "yes"})");
    EXPECT_NE(loadError(dir).find("must be true or false"), std::string::npos);
    writeText(dir / "scenario.json", R"({"penetration_tolerance": "small"})");
    EXPECT_NE(loadError(dir).find("must be a number"), std::string::npos);
    writeText(dir / "scenario.json", R"({"penetration_tolerance": 0})");
    EXPECT_NE(loadError(dir).find("must be > 0"), std::string::npos);
    writeText(dir / "scenario.json", R"({"penetration_tolerance": -0.1})");
    EXPECT_NE(loadError(dir).find("must be > 0"), std::string::npos);
    writeText(dir / "scenario.json", R"({"moving": "7.obj"})");
    EXPECT_NE(loadError(dir).find("7.obj"), std::string::npos);
    writeText(dir / "scenario.json", R"({"name": )");
    EXPECT_NE(loadError(dir).find("not valid JSON"), std::string::npos);
    // A number beyond double's range (found by fuzz_scenario_json): an InputError, not an uncaught exception.
    writeText(dir / "scenario.json", R"({"penetration_tolerance": 2.5e3001})");
    const std::string overflow = loadError(dir);
    EXPECT_NE(overflow.find("not valid JSON"), std::string::npos) << overflow;
    EXPECT_NE(overflow.find("scenario.json"), std::string::npos) << overflow;
}

TEST(AssemblyFolder, ExportThenLoadGivesTheSamePieces) {
    const fs::path src = freshDir("export-src");
    writeBasicAssembly(src);
    auto scene = loadAssembly(src);
    // Give the fixed part two touching convex pieces: export must keep them apart.
    Part& plate = scene->parts[1];
    plate.pieces.push_back(ConvexPiece::fromMesh(boxMesh({3, -3, 0}, {5, 3, 1})));
    plate.mesh.append(boxMesh({3, -3, 0}, {5, 3, 1}));
    const fs::path out = freshDir("export-out");
    exportAssembly(*scene, out);
    auto back = loadAssembly(out);
    ASSERT_EQ(back->parts.size(), 2u);
    EXPECT_EQ(back->parts[1].pieces.size(), 2u);
    EXPECT_FALSE(back->parts[1].decomposed);
    EXPECT_TRUE(back->parts[1].bounds().max.isApprox(scene->parts[1].bounds().max));
    EXPECT_EQ(back->name, scene->name);
}
