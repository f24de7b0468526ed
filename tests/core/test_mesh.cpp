#include <gtest/gtest.h>

#include <cmath>

#include "core/Errors.h"
#include "core/Mesh.h"
#include "core/MeshShapes.h"
#include "tests/core/TestGeometry.h"

using namespace unbolt;
using unbolt::test::boxMesh;
using unbolt::test::pipeMesh;

TEST(Mesh, BoxIsClosedConvexWithPositiveVolume) {
    const Mesh box = boxMesh({0, 0, 0}, {1, 2, 3});
    EXPECT_EQ(countOpenEdges(box), 0u);
    EXPECT_TRUE(isConvex(box, 1e-9));
    EXPECT_NEAR(box.signedVolume(), 6.0, 1e-12);
}

TEST(Mesh, PipeIsClosedButNotConvex) {
    const Mesh pipe = pipeMesh(3, 5, 10, 24);
    EXPECT_EQ(countOpenEdges(pipe), 0u);
    EXPECT_FALSE(isConvex(pipe, 1e-6));
    EXPECT_GT(pipe.signedVolume(), 0.0);
}

TEST(Mesh, ConnectedComponentsSplitDisjointBoxes) {
    Mesh two = boxMesh({0, 0, 0}, {1, 1, 1});
    two.append(boxMesh({3, 0, 0}, {4, 1, 1}));
    const auto parts = connectedComponents(two);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].triangles.size(), 12u);
    EXPECT_NEAR(parts[1].bounds().min.x(), 3.0, 1e-12);
}

TEST(Mesh, WeldJoinsDuplicatedVerticesOfASoup) {
    // A triangle soup (every face has its own vertices, as in STL) is open until welded.
    const Mesh box = boxMesh({0, 0, 0}, {1, 1, 1});
    Mesh soup;
    for (const auto& t : box.triangles) {
        const int base = static_cast<int>(soup.vertices.size());
        for (int k : t) soup.vertices.push_back(box.vertices[k]);
        soup.triangles.push_back({base, base + 1, base + 2});
    }
    EXPECT_GT(countOpenEdges(soup), 0u);
    const Mesh welded = weldVertices(soup, 1e-9);
    EXPECT_EQ(welded.vertices.size(), 8u);
    EXPECT_EQ(countOpenEdges(welded), 0u);
}

TEST(Mesh, PrepareChecksIndicesBeforeWeldingAndWeldsASoup) {
    Mesh soup;
    const Mesh box = boxMesh({0, 0, 0}, {2, 1, 1});
    for (const auto& t : box.triangles) {
        const int base = static_cast<int>(soup.vertices.size());
        for (int k : t) soup.vertices.push_back(box.vertices[k]);
        soup.triangles.push_back({base, base + 1, base + 2});
    }
    const Mesh ready = prepareMeshObject(soup, "soup.stl");
    EXPECT_EQ(ready.vertices.size(), 8u);
    EXPECT_EQ(countOpenEdges(ready), 0u);
    // An index past the vertices must be named, not read out of bounds by the weld.
    Mesh bad = soup;
    bad.triangles[5][1] = 1000;
    try {
        prepareMeshObject(bad, "bad.stl");
        FAIL() << "an out-of-range index was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.stl: triangle 5 refers to a missing vertex"), std::string::npos)
            << e.what();
    }
}

TEST(Mesh, ValidationRejectsEmptyNonFiniteAndOpenMeshes) {
    Mesh empty;
    EXPECT_THROW(validateClosedMesh(empty, "empty.obj"), InputError);

    Mesh nan = boxMesh({0, 0, 0}, {1, 1, 1});
    nan.vertices[3].y() = std::nan("");
    try {
        validateClosedMesh(nan, "nan.obj");
        FAIL() << "NaN vertex accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nan.obj"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos);
    }

    Mesh open = boxMesh({0, 0, 0}, {1, 1, 1});
    open.triangles.pop_back();
    try {
        validateClosedMesh(open, "open.obj");
        FAIL() << "open mesh accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not watertight"), std::string::npos);
    }
    EXPECT_NO_THROW(validateClosedMesh(boxMesh({0, 0, 0}, {1, 1, 1}), "box.obj"));
}

TEST(Mesh, HashChangesWithGeometry) {
    Mesh a = boxMesh({0, 0, 0}, {1, 1, 1});
    Mesh b = a;
    EXPECT_EQ(a.hash(), b.hash());
    b.vertices[0].x() += 1e-9;
    EXPECT_NE(a.hash(), b.hash());
}

TEST(ConvexPiece, ThicknessIsTheSmallestWidth) {
    const ConvexPiece slab = ConvexPiece::fromMesh(boxMesh({0, 0, 0}, {10, 10, 0.5}));
    EXPECT_NEAR(slab.thickness(), 0.5, 1e-12);
    std::vector<Eigen::Vector3d> pts = slab.points;
    pts.emplace_back(5, 5, 0.25);  // interior point: dropped by the hull
    const ConvexPiece hull = ConvexPiece::fromPoints(pts);
    EXPECT_EQ(hull.points.size(), 8u);
    EXPECT_NEAR(hull.thickness(), 0.5, 1e-9);
    EXPECT_NEAR(hull.toMesh().signedVolume(), 50.0, 1e-9);
}

TEST(Mesh, AConvexPartFarFromTheOriginReadFromFloat32StaysConvex) {
    // A 48-gon pin (slivers along its length) at CAD global coordinates, stored as float32 as binary STL does:
    // the rounding (~1e-4 at 2,000, ~1e-3 at 20,000) tilts the slivers' planes by more than 1e-5 of the extent.
    const Mesh pin = unbolt::prismMesh(2.5, 0.0, 40.0, 48);
    ASSERT_TRUE(isConvex(pin, 1e-5 * 40.0));
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    for (double offset : {2000.0, 20000.0}) {
        Mesh far = pin;
        for (auto& v : far.vertices) v = (turn * v + Eigen::Vector3d(offset, -0.7 * offset, 0.3 * offset)).cast<float>().cast<double>();
        EXPECT_TRUE(isConvex(far, 1e-5 * 40.0)) << "offset " << offset;
        EXPECT_GT(coordinateRounding(far), 0.0);
        // Still a real test: a 0.2-deep dent in one facet is found at the same place.
        Mesh dented = far;
        const Eigen::Vector3d centre = dented.bounds().center();
        Eigen::Vector3d& v = dented.vertices[0];
        v += 0.2 * (centre - v).normalized();
        EXPECT_FALSE(isConvex(dented, 1e-5 * 40.0)) << "offset " << offset;
    }
}
