#include "core/OmplAppProblem.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/CollisionChecker.h"
#include "core/Errors.h"
#include "core/OmplAppMesh.h"
#include "core/Problem.h"

namespace unbolt {

namespace fs = std::filesystem;

Pose poseFromOmplApp(const OmplAppState& state, const OmplAppFrame& frame, const Eigen::Vector3d& center) {
    Pose p;
    p.rotation = (state.rotation * frame.startRotation.conjugate()).normalized();
    p.translation = state.position - center - p.rotation * (frame.startPosition - center);
    return p;
}

OmplAppState omplAppFromPose(const Pose& pose, const OmplAppFrame& frame, const Eigen::Vector3d& center) {
    OmplAppState s;
    s.rotation = (pose.rotation * frame.startRotation).normalized();
    s.position = pose.translation + center + pose.rotation * (frame.startPosition - center);
    return s;
}

namespace {

/// The flags OMPL.app's RigidBodyGeometry reads robot and world meshes with.
constexpr unsigned int kOmplAppFlags = aiProcess_GenNormals | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                       aiProcess_SortByPType | aiProcess_OptimizeGraph;

void addVertices(const aiScene* scene, const aiNode* node, aiMatrix4x4 transform, aiVector3D& sum, std::size_t& n) {
    transform *= node->mTransformation;
    for (unsigned int i = 0; i < node->mNumMeshes; ++i) {
        const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
        for (unsigned int v = 0; v < mesh->mNumVertices; ++v) {
            sum += transform * mesh->mVertices[v];
            ++n;
        }
    }
    for (unsigned int c = 0; c < node->mNumChildren; ++c) addVertices(scene, node->mChildren[c], transform, sum, n);
}

/// The mean vertex, summed and divided in single precision in the order OMPL.app visits the vertices.
Eigen::Vector3d centreOf(const aiScene* scene, const Assimp::Importer& importer, const std::string& where) {
    if (!scene || !scene->mRootNode || !scene->HasMeshes())
        throw InputError(where, std::string("cannot read the robot mesh: ") + importer.GetErrorString(),
                         "check that the file is a mesh assimp reads (Collada, OBJ, STL, ...)");
    aiVector3D sum(0, 0, 0);
    std::size_t n = 0;
    addVertices(scene, scene->mRootNode, aiMatrix4x4(), sum, n);
    if (n == 0) throw InputError(where, "the robot mesh has no vertices", "export the robot as a triangle mesh");
    sum /= static_cast<float>(n);
    return {sum.x, sum.y, sum.z};
}

Eigen::Vector3d robotCenterOfText(const std::string& text, const std::string& where) {
    Assimp::Importer importer;
    return centreOf(importer.ReadFileFromMemory(text.data(), text.size(), kOmplAppFlags, "dae"), importer, where);
}

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::vector<Mesh> piecesOf(const Part& part) {
    std::vector<Mesh> out;
    for (const auto& piece : part.pieces) out.push_back(piece.toMesh());
    return out;
}

/// Moves a part's meshes by x -> Q (x - c) + T.
void placePart(Part& part, const Eigen::Vector3d& c, const Eigen::Quaterniond& q, const Eigen::Vector3d& t) {
    const auto move = [&](Mesh& m) {
        for (auto& v : m.vertices) v = q * (v - c) + t;
    };
    move(part.mesh);
    for (auto& o : part.objects) move(o);
}

/// A volume coordinate v for a translation bound b and start coordinate s, such that the loader's v - s is b again
/// (b + s rounds; its neighbours within a few ulps are tried), else b + s.
double volumeCoordinate(double b, double s) {
    const double v0 = b + s;
    if (v0 - s == b) return v0;
    double up = v0, down = v0;
    for (int i = 0; i < 8; ++i) {
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
        if (up - s == b) return up;
        if (down - s == b) return down;
    }
    return v0;
}

double sceneTolerance(const Scene& scene, const LoadOptions& options) {
    return options.penetrationTolerance.value_or(
        scene.penetrationTolerance.value_or(scene.derivedTolerance.value_or(1e-3 * scene.scale())));
}

}  // namespace

Eigen::Vector3d omplAppRobotCenter(const fs::path& file) {
    Assimp::Importer importer;
    return centreOf(importer.ReadFile(file.string(), kOmplAppFlags), importer, file.string());
}

std::shared_ptr<Scene> loadOmplAppProblem(const fs::path& file, const LoadOptions& options,
                                          const std::vector<std::string>& registered) {
    const std::string where = file.string();
    auto source = std::make_shared<OmplAppSource>();
    source->file = where;
    source->config = readOmplAppConfig(where);
    const OmplAppConfig& cfg = source->config;
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    std::vector<fs::path> meshes;
    for (const auto& [key, name] : {std::pair{"robot", cfg.robot}, std::pair{"world", cfg.world}}) {
        const fs::path mesh = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
        std::error_code ec;
        if (!fs::is_regular_file(mesh, ec))
            throw InputError(where + ": [problem] " + key, "mesh " + mesh.string() + " does not exist",
                             "mesh paths are relative to the .cfg's folder; fix the path or copy the mesh there");
        meshes.push_back(mesh);
    }
    for (const auto& p : cfg.planners) {
        const std::string ours = mapOmplAppPlanner(p.name, registered);
        (ours.empty() ? source->unmappedPlanners : source->planners).push_back(ours.empty() ? p.name : ours);
    }

    auto scene = std::make_shared<Scene>();
    scene->name = cfg.name.empty() ? file.stem().string() : cfg.name;
    scene->units = cfg.units.value_or("units");
    scene->rotationAllowed = cfg.rotation.value_or(true);  // OMPL.app's rigid bodies move in SE(3)
    scene->penetrationTolerance = cfg.penetrationTolerance;
    OmplAppFrame& frame = source->frame;
    frame.robotCenter = omplAppRobotCenter(meshes[0]);
    frame.startPosition = cfg.start.position;
    frame.startRotation = cfg.start.rotation();
    const bool placed = frame.startPosition == frame.robotCenter && frame.startRotation.coeffs() ==
                                                                        Eigen::Quaterniond::Identity().coeffs();
    loadParts(*scene, meshes, options, cacheFolderFor(folder, options.cacheNextToMesh), [&](std::size_t i, Part& part) {
        restoreWrittenCoordinates(part, meshes[i]);  // the file's decimals, not assimp's single precision
        if (i == 0 && !placed) placePart(part, frame.robotCenter, frame.startRotation, frame.startPosition);
    });
    const Eigen::Vector3d c = scene->rotationCenter();
    const Pose goal = poseFromOmplApp({cfg.goal.position, cfg.goal.rotation()}, frame, c);
    if (!cfg.disassembledGoal) {
        if (!scene->rotationAllowed && goal.rotation.angularDistance(Eigen::Quaterniond::Identity()) > 1e-9)
            throw InputError(where + ": [problem] goal.theta",
                             "the goal turns the robot relative to the start, and [unbolt] rotation = 0 plans "
                             "translations only",
                             "remove rotation = 0 (OMPL.app plans in SE(3)), or give the goal the start's rotation");
        GoalPose g;
        g.pose = goal;
        if (cfg.threshold) g.tolerance = *cfg.threshold;
        scene->goal = g;
    }
    if (cfg.volumeMin) {
        Aabb box;
        box.min = *cfg.volumeMin - frame.startPosition;
        box.max = *cfg.volumeMax - frame.startPosition;
        scene->translationBounds = box;
    }
    const double tol = sceneTolerance(*scene, options);
    const CollisionChecker checker(scene, tol);
    const double startDepth = checker.penetrationDepth(Pose{});
    if (startDepth > tol) {
        std::ostringstream what;
        what << "the robot penetrates the world by " << startDepth << " at the start state (tolerance " << tol << ")";
        throw InputError(where + ": [problem] start.x/y/z, start.axis, start.theta", what.str(),
                         "move the start to where the robot is free, or raise the tolerance "
                         "(--penetration-tolerance, [unbolt] penetration_tolerance)");
    }
    if (scene->goal && scene->translationBounds) {
        const Aabb box = *scene->translationBounds;
        const Eigen::Vector3d t = scene->goal->pose.translation;
        if ((t.array() < box.min.array()).any() || (t.array() > box.max.array()).any())
            throw InputError(where + ": [problem] goal.x/y/z",
                             "the goal is outside the volume where unbolt bounds the robot's rotation centre (the "
                             "volume shifted by the start's offset to it)",
                             "give volume.min.x/y/z and volume.max.x/y/z that hold the goal");
    }
    if (scene->goal) {
        const double goalDepth = checker.penetrationDepth(scene->goal->pose);
        if (goalDepth > tol) {
            std::ostringstream what;
            what << "the robot penetrates the world by " << goalDepth << " at the goal state (tolerance " << tol << ")";
            throw InputError(where + ": [problem] goal.x/y/z, goal.axis, goal.theta", what.str(),
                             "move the goal to where the robot is free");
        }
    }
    scene->omplApp = source;
    return scene;
}

OmplAppFrame omplAppFrameOf(const Scene& scene) {
    if (scene.omplApp) return scene.omplApp->frame;
    OmplAppFrame frame;
    frame.robotCenter = robotCenterOfText(colladaText(piecesOf(scene.moving())), scene.name + " (robot)");
    frame.startPosition = frame.robotCenter;
    return frame;
}

std::string colladaText(const std::vector<Mesh>& objects) {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
           "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
           "  <asset><contributor><authoring_tool>unbolt</authoring_tool></contributor>"
           "<up_axis>Y_UP</up_axis></asset>\n"
           "  <library_geometries>\n";
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const Mesh& m = objects[i];
        const std::string id = "piece_" + std::to_string(i);
        out << "    <geometry id=\"" << id << "\" name=\"" << id << "\"><mesh>\n"
            << "      <source id=\"" << id << "-pos\"><float_array id=\"" << id << "-pos-array\" count=\""
            << 3 * m.vertices.size() << "\">";
        for (const auto& v : m.vertices) out << num(v.x()) << " " << num(v.y()) << " " << num(v.z()) << " ";
        out << "</float_array>\n        <technique_common><accessor source=\"#" << id << "-pos-array\" count=\""
            << m.vertices.size() << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" "
            << "type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
            << "      <vertices id=\"" << id << "-vtx\"><input semantic=\"POSITION\" source=\"#" << id
            << "-pos\"/></vertices>\n"
            << "      <triangles count=\"" << m.triangles.size() << "\"><input semantic=\"VERTEX\" source=\"#" << id
            << "-vtx\" offset=\"0\"/><p>";
        for (const auto& t : m.triangles) out << t[0] << " " << t[1] << " " << t[2] << " ";
        out << "</p></triangles>\n    </mesh></geometry>\n";
    }
    out << "  </library_geometries>\n  <library_visual_scenes><visual_scene id=\"scene\">\n";
    for (std::size_t i = 0; i < objects.size(); ++i)
        out << "    <node id=\"node_" << i << "\" name=\"piece_" << i << "\"><instance_geometry url=\"#piece_" << i
            << "\"/></node>\n";
    out << "  </visual_scene></library_visual_scenes>\n"
           "  <scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
    return out.str();
}

fs::path exportOmplApp(const Scene& scene, const std::optional<Pose>& goal, const fs::path& folder, double timeLimit,
                       long runCount) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw InputError(folder.string(), "cannot create folder: " + ec.message());
    std::string stem = scene.name.empty() ? std::string("problem") : scene.name;
    for (char& ch : stem)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
    const std::string robotText = colladaText(piecesOf(scene.moving()));
    std::vector<Mesh> fixed;
    for (std::size_t i = 1; i < scene.parts.size(); ++i)
        for (auto& m : piecesOf(scene.parts[i])) fixed.push_back(std::move(m));
    writeFileAtomic(folder / (stem + "_robot.dae"), robotText);
    writeFileAtomic(folder / (stem + "_env.dae"), colladaText(fixed));

    OmplAppFrame frame;
    frame.robotCenter = robotCenterOfText(robotText, (folder / (stem + "_robot.dae")).string());
    frame.startPosition = frame.robotCenter;
    const Eigen::Vector3d c = scene.rotationCenter();
    const Pose goalPose = goal ? *goal : scene.goal ? scene.goal->pose : Pose{};
    const OmplAppState g = omplAppFromPose(goalPose, frame, c);
    const Eigen::AngleAxisd aa(g.rotation);
    const Aabb bounds = translationBox(scene);

    std::ostringstream cfg;
    cfg << "# OMPL.app problem written by unbolt export --omplapp\n[problem]\nname = " << stem
        << "\nrobot = " << stem << "_robot.dae\nworld = " << stem << "_env.dae\n";
    const char* xyz[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) cfg << "start." << xyz[i] << " = " << num(frame.startPosition[i]) << "\n";
    cfg << "start.axis.x = 1\nstart.axis.y = 0\nstart.axis.z = 0\nstart.theta = 0\n";
    for (int i = 0; i < 3; ++i) cfg << "goal." << xyz[i] << " = " << num(g.position[i]) << "\n";
    for (int i = 0; i < 3; ++i) cfg << "goal.axis." << xyz[i] << " = " << num(aa.axis()[i]) << "\n";
    cfg << "goal.theta = " << num(aa.angle()) << "\n";
    if (scene.goal) cfg << "threshold = " << num(scene.goal->tolerance) << "\n";
    for (int i = 0; i < 3; ++i)
        cfg << "volume.min." << xyz[i] << " = " << num(volumeCoordinate(bounds.min[i], frame.startPosition[i])) << "\n";
    for (int i = 0; i < 3; ++i)
        cfg << "volume.max." << xyz[i] << " = " << num(volumeCoordinate(bounds.max[i], frame.startPosition[i])) << "\n";
    cfg << "\n[benchmark]\ntime_limit = " << num(timeLimit) << "\nrun_count = " << runCount
        << "\n\n[planner]\nrrtconnect =\nkpiece =\n\n"
        << "# unbolt's own settings (OMPL.app does not read them)\n[unbolt]\n"
        << "goal = " << (scene.goal ? "pose" : "disassembled") << "\nrotation = " << (scene.rotationAllowed ? 1 : 0)
        << "\n";
    if (scene.penetrationTolerance) cfg << "penetration_tolerance = " << num(*scene.penetrationTolerance) << "\n";
    cfg << "units = " << scene.units << "\n";
    const fs::path file = folder / (stem + ".cfg");
    writeFileAtomic(file, cfg.str());
    return file;
}

std::string formatOmplAppPath(const std::vector<Pose>& path, const Scene& scene) {
    const OmplAppFrame frame = omplAppFrameOf(scene);
    const Eigen::Vector3d c = scene.rotationCenter();
    std::ostringstream out;
    for (const auto& p : path) {
        const OmplAppState s = omplAppFromPose(p, frame, c);
        out << num(s.position.x()) << " " << num(s.position.y()) << " " << num(s.position.z()) << " "
            << num(s.rotation.x()) << " " << num(s.rotation.y()) << " " << num(s.rotation.z()) << " "
            << num(s.rotation.w()) << "\n";
    }
    return out.str();
}

std::vector<Pose> parseOmplAppPath(const std::string& text, const std::string& where, const Scene& scene,
                                   bool rotation) {
    const OmplAppFrame frame = omplAppFrameOf(scene);
    const Eigen::Vector3d c = scene.rotationCenter();
    std::vector<Pose> path;
    std::istringstream in(text);
    std::string line;
    long lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const std::string at = where + ":" + std::to_string(lineNo);
        std::istringstream cells(line);
        std::vector<double> v;
        std::string cell;
        while (cells >> cell) {
            char* end = nullptr;
            const double x = std::strtod(cell.c_str(), &end);
            if (end != cell.c_str() + cell.size() || !std::isfinite(x))
                throw InputError(at, "\"" + cell + "\" is not a finite number",
                                 "write one OMPL.app SE(3) state per line: x y z qx qy qz qw");
            v.push_back(x);
        }
        if (v.empty()) continue;
        if (v.size() != 7)
            throw InputError(at, "holds " + std::to_string(v.size()) + " numbers, an SE(3) state has 7",
                             "write one OMPL.app SE(3) state per line: x y z qx qy qz qw");
        const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
        if (std::abs(q.norm() - 1.0) > 1e-3)
            throw InputError(at, "quaternion has norm " + std::to_string(q.norm()) + ", not 1",
                             "write unit quaternions (qx qy qz qw)");
        const Pose p = poseFromOmplApp({{v[0], v[1], v[2]}, q.normalized()}, frame, c);
        if (!rotation && p.rotation.angularDistance(Eigen::Quaterniond::Identity()) > 1e-6)
            throw InputError(at, "the state turns the part, and the problem is translation-only (R^3)",
                             "replay it with --rotation (SE(3))");
        path.push_back(rotation ? p : Pose{p.translation, Eigen::Quaterniond::Identity()});
    }
    if (path.empty()) throw InputError(where, "holds no states", "pass a .path written by OMPL.app or unbolt plan");
    return path;
}

}  // namespace unbolt
