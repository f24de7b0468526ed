#pragma once
// OMPL.app's problems as unbolt scenes: a .cfg file with a robot and a world mesh, read into the same Scene as a
// built-in or an assembly folder; the same written back (.cfg + Collada), and OMPL.app's path format.
//
// OMPL.app's robot frame (omplapp RigidBodyGeometry / FCLMethodWrapper): the robot mesh is shifted by its centre
// c_o, the MEAN OF ITS VERTICES as assimp imports the file (GenNormals | Triangulate | JoinIdenticalVertices |
// SortByPType | OptimizeGraph, node transforms applied, summed in single precision), and a state (T, Q) puts a
// robot vertex x at Q (x - c_o) + T. The world mesh is used as it is. Rotations in a .cfg are an angle `theta`
// (radians) about `axis` (normalised), SO3StateSpace's setAxisAngle; a state's quaternion is (x, y, z, w).
//
// unbolt's scene of a .cfg: the world is the fixed part, the robot the moving one, placed at the start state
// (T_s, Q_s), which becomes unbolt's assembled pose (Pose{}). A pose (t, R) about unbolt's rotation centre c
// (Scene::rotationCenter of the placed robot) and OMPL.app's state are then
//     Q = R Q_s,   T = t + c + R (T_s - c)        and back   R = Q Q_s^-1,   t = T - c - R (T_s - c),
// so a pose means the same part placement in both tools.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/AssemblyFolder.h"
#include "core/OmplAppConfig.h"
#include "core/Scene.h"

namespace unbolt {

/// OMPL.app's view of a scene's moving part: its robot centre c_o (in the robot mesh's own coordinates) and the
/// state that puts the robot at unbolt's assembled pose.
struct OmplAppFrame {
    Eigen::Vector3d robotCenter = Eigen::Vector3d::Zero();
    Eigen::Vector3d startPosition = Eigen::Vector3d::Zero();
    Eigen::Quaterniond startRotation = Eigen::Quaterniond::Identity();
};

/// An OMPL.app state of the robot: position T and rotation Q.
struct OmplAppState {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

/// What a .cfg gave beyond the scene (Scene::omplApp).
struct OmplAppSource {
    std::string file;      ///< the .cfg
    OmplAppConfig config;  ///< as parsed
    OmplAppFrame frame;
    std::vector<std::string> planners;          ///< [planner] names mapped to registered planners, in order
    std::vector<std::string> unmappedPlanners;  ///< [planner] names unbolt has no planner for
};

/// The conversions of the header comment; `center` is the scene's rotation centre.
Pose poseFromOmplApp(const OmplAppState& state, const OmplAppFrame& frame, const Eigen::Vector3d& center);
OmplAppState omplAppFromPose(const Pose& pose, const OmplAppFrame& frame, const Eigen::Vector3d& center);

/// OMPL.app's robot centre c_o of a mesh file (see the header comment). InputError when assimp cannot read it.
Eigen::Vector3d omplAppRobotCenter(const std::filesystem::path& file);

/// Loads a .cfg problem (mesh paths relative to the file's folder). `registered`: the planner names [planner]
/// is mapped to. Throws InputError naming the file and the key: every error of parseOmplAppConfig, a mesh
/// that is missing or unreadable, a start in collision (the robot penetrating the world beyond the tolerance at
/// the start state), a goal in collision, a goal that turns the robot in a translation-only problem.
std::shared_ptr<Scene> loadOmplAppProblem(const std::filesystem::path& file, const LoadOptions& options = {},
                                          const std::vector<std::string>& registered = {});

/// The OMPL.app frame of a scene: its own (a .cfg), else the frame exportOmplApp gives it (robot written at its
/// assembled pose, so the start state is (c_o, identity) with c_o of the written Collada).
OmplAppFrame omplAppFrameOf(const Scene& scene);

/// The Collada (.dae) text of mesh objects, one geometry and node per object (so a convex piece stays one
/// piece when read back), in the meshes' coordinates and units, Y up (assimp applies no transform).
std::string colladaText(const std::vector<Mesh>& objects);

/// Writes `scene` as OMPL.app's problem into `folder` (created): <name>.cfg, <name>_robot.dae (the moving part's
/// convex pieces) and <name>_env.dae (the fixed parts'). goal.* is `goal` (e.g. the end of a built-in's reference
/// path) or the scene's goal pose; the volume is the problem's translation bounds; [unbolt] keeps what OMPL.app
/// cannot say (the "disassembled" goal, R^3 or SE(3), the penetration tolerance, the units), so loading the file
/// back gives the same problem. `timeLimit`, `runCount`: [benchmark]. Returns the .cfg's path.
std::filesystem::path exportOmplApp(const Scene& scene, const std::optional<Pose>& goal,
                                    const std::filesystem::path& folder, double timeLimit = 10.0, long runCount = 10);

/// OMPL.app's path text (its GUI's and PathGeometric::printAsMatrix's SE(3) form): one state per line,
/// "x y z qx qy qz qw", in OMPL.app's robot frame of the scene (omplAppFrameOf).
std::string formatOmplAppPath(const std::vector<Pose>& path, const Scene& scene);

/// Parses OMPL.app's path text into unbolt poses. Throws InputError naming `where:LINE` for a line that does not
/// hold 7 finite numbers, a quaternion whose norm is not 1 (within 1e-3), a rotation in a translation-only
/// problem (`rotation` false), or no state at all.
std::vector<Pose> parseOmplAppPath(const std::string& text, const std::string& where, const Scene& scene,
                                   bool rotation);

}  // namespace unbolt
