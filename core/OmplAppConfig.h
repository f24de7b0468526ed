#pragma once
// OMPL.app's problem file (.cfg): an INI text with [problem], [benchmark] and [planner] sections, as its GUI
// and ompl_benchmark read it, plus an optional [unbolt] section for what OMPL.app's format cannot say.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace unbolt {

/// A pose as OMPL.app writes it: the robot's position and a rotation of `theta` radians about `axis`
/// (SO3StateSpace::StateType::setAxisAngle, which normalises the axis).
struct OmplAppPose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    double theta = 0.0;
    Eigen::Quaterniond rotation() const;
};

/// One [planner] instance: `name =` makes one, `name.option = value` sets an option of the last instance of that
/// name (making one when there is none), as OMPL.app's ompl_benchmark reads them.
struct OmplAppPlanner {
    struct Option {
        std::string name, value;
        long line = 0;
    };
    std::string name;
    long line = 0;
    std::vector<Option> options;  ///< in file order; a repeated option: the last one counts (as in OMPL.app)
};

struct OmplAppConfig {
    std::string where;  ///< the file, for messages
    // [problem]
    std::string name;   ///< "name" (optional: the file's stem when absent)
    std::string robot;  ///< "robot": the moving mesh, relative to the file's folder
    std::string world;  ///< "world": the environment mesh, relative to the file's folder
    OmplAppPose start, goal;
    std::optional<double> threshold;  ///< "threshold": the goal tolerance (OMPL's distance)
    std::optional<Eigen::Vector3d> volumeMin, volumeMax;  ///< "volume.min.*", "volume.max.*"
    // [benchmark]
    std::optional<double> timeLimit;  ///< "time_limit", seconds
    std::optional<long> runCount;     ///< "run_count"
    // [planner]: the planner instances in order
    std::vector<OmplAppPlanner> planners;
    // [unbolt]
    bool disassembledGoal = false;               ///< "goal = disassembled": plan to "disassembled", not goal.*
    std::optional<bool> rotation;                ///< "rotation = 0|1": R^3 or SE(3) (default SE(3), as OMPL.app)
    std::optional<double> penetrationTolerance;  ///< "penetration_tolerance", scene units
    std::optional<std::string> units;            ///< "units", a label
    /// Keys OMPL.app knows that unbolt reads but does not use (mem_limit, objective, a planner instance's
    /// problem.* settings, ...), as "[section] key", for `info` to report.
    std::vector<std::string> ignored;
};

/// Parses the text of a .cfg file. Throws InputError naming `where`, the section and key, what is wrong and what
/// to do: an unknown section, a key outside any section, a line that is not `key = value`, a missing or repeated
/// key, a value that is not a finite number, a zero rotation axis with a non-zero angle, an incomplete or empty
/// volume, a start or goal position outside the volume, a run count or time limit that is not positive.
OmplAppConfig parseOmplAppConfig(const std::string& text, const std::string& where);

/// Reads and parses a file; InputError when it cannot be read.
OmplAppConfig readOmplAppConfig(const std::string& file);

/// OMPL.app's planner name -> unbolt's registered planner of the same algorithm ("rrt" -> "rrt", "rrtconnect"
/// -> "rrtconnect", "kpiece" -> "kpiece", "bitrrt" -> "bitrrt"; unbolt's own names map to themselves when in
/// `registered`); empty when unbolt has none.
std::string mapOmplAppPlanner(const std::string& name, const std::vector<std::string>& registered);

}  // namespace unbolt
