#include "core/OmplAppConfig.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/Errors.h"

namespace unbolt {

Eigen::Quaterniond OmplAppPose::rotation() const {
    const double norm = axis.norm();
    if (!(norm > 0.0)) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis / norm));
}

namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return {};
    return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

const std::set<std::string> kSections = {"problem", "benchmark", "planner", "unbolt"};

/// [problem] keys unbolt reads.
std::set<std::string> problemKeys() {
    std::set<std::string> keys = {"name", "robot", "world", "threshold"};
    for (const char* which : {"start", "goal"})
        for (const char* k : {".x", ".y", ".z", ".theta", ".axis.x", ".axis.y", ".axis.z"})
            keys.insert(std::string(which) + k);
    for (const char* which : {"volume.min", "volume.max"})
        for (const char* k : {".x", ".y", ".z"}) keys.insert(std::string(which) + k);
    return keys;
}

/// Keys OMPL.app's ompl_benchmark knows that unbolt reads and leaves alone.
bool ignoredKey(const std::string& section, const std::string& key) {
    if (section == "problem")
        return key == "objective" || key == "longest_valid_segment_fraction" || key == "valid_segment_count_factor" ||
               key.rfind("objective.", 0) == 0 || key.rfind("projection.", 0) == 0;
    if (section == "benchmark")
        return key == "mem_limit" || key == "output" || key == "save_paths" || key == "simplify";
    return false;
}

struct Entry {
    std::string value;
    long line = 0;
};

class Reader {
public:
    Reader(const std::string& where, std::map<std::string, std::map<std::string, Entry>> keys)
        : where_(where), keys_(std::move(keys)) {}

    const Entry* find(const std::string& section, const std::string& key) const {
        auto s = keys_.find(section);
        if (s == keys_.end()) return nullptr;
        auto k = s->second.find(key);
        return k == s->second.end() ? nullptr : &k->second;
    }
    std::string at(const std::string& section, const std::string& key) const {
        const Entry* e = find(section, key);
        return where_ + (e ? ":" + std::to_string(e->line) : std::string()) + ": [" + section + "] " + key;
    }
    std::string text(const std::string& section, const std::string& key, const std::string& todo) const {
        const Entry* e = find(section, key);
        if (!e) throw InputError(at(section, key), "missing", todo);
        if (e->value.empty()) throw InputError(at(section, key), "is empty", todo);
        return e->value;
    }
    double number(const std::string& section, const std::string& key, const std::string& todo) const {
        const std::string v = text(section, key, todo);
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end != v.c_str() + v.size() || !std::isfinite(x))
            throw InputError(at(section, key), "\"" + v + "\" is not a finite number", todo);
        return x;
    }
    std::optional<double> optionalNumber(const std::string& section, const std::string& key,
                                         const std::string& todo) const {
        if (!find(section, key)) return std::nullopt;
        return number(section, key, todo);
    }
    OmplAppPose pose(const std::string& which) const {
        OmplAppPose p;
        const std::string todo = "write the " + which + " pose as " + which + ".x/y/z (position), " + which +
                                 ".axis.x/y/z and " + which + ".theta (radians), as OMPL.app's SE(3) problems do";
        for (int i = 0; i < 3; ++i) {
            p.position[i] = number("problem", which + "." + "xyz"[i], todo);
            p.axis[i] = number("problem", which + ".axis." + "xyz"[i], todo);
        }
        p.theta = number("problem", which + ".theta", todo);
        if (!(p.axis.norm() > 0.0) && p.theta != 0.0)
            throw InputError(at("problem", which + ".axis.x"), "the rotation axis has length 0 but " + which +
                                                                   ".theta is " + std::to_string(p.theta),
                             "give a non-zero axis, or theta = 0");
        return p;
    }

private:
    std::string where_;
    std::map<std::string, std::map<std::string, Entry>> keys_;
};

bool parseBool(const std::string& v, bool* out) {
    if (v == "1" || v == "true" || v == "yes") return *out = true, true;
    if (v == "0" || v == "false" || v == "no") return *out = false, true;
    return false;
}

/// A [planner] line: an instance (`rrt =`), an option of the last instance of its name (`rrt.range = 5`, making one
/// when there is none), or a problem setting of the last instance (`problem.longest_valid_segment_fraction`: read,
/// not used).
void readPlannerKey(const std::string& key, const std::string& value, long line, const std::string& at,
                    OmplAppConfig& cfg) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) {
        cfg.planners.push_back({key, line, {}});
        return;
    }
    const std::string planner = key.substr(0, dot), option = key.substr(dot + 1);
    if (planner == "problem") {
        cfg.ignored.push_back("[planner] " + key);
        return;
    }
    if (planner.empty() || option.empty() || option.find('.') != std::string::npos)
        throw InputError(at, "[planner] " + key + " is neither a planner (rrt =) nor a planner's option (rrt.range = 5)",
                         "write PLANNER = to add a planner and PLANNER.OPTION = VALUE to set one of its options");
    if (value.empty())
        throw InputError(at, "[planner] " + key + " has no value", "write " + key + " = VALUE");
    auto last = std::find_if(cfg.planners.rbegin(), cfg.planners.rend(),
                             [&](const OmplAppPlanner& p) { return p.name == planner; });
    if (last == cfg.planners.rend()) {
        cfg.planners.push_back({planner, line, {}});
        last = cfg.planners.rbegin();
    }
    last->options.push_back({option, value, line});
}

/// The key = value lines of the file by section (with their line numbers), the [planner] names and the keys read
/// and not used into `cfg`; InputError for a line that is none of those.
std::map<std::string, std::map<std::string, Entry>> readKeys(const std::string& text, const std::string& where,
                                                             OmplAppConfig& cfg) {
    std::map<std::string, std::map<std::string, Entry>> keys;
    const std::set<std::string> known = problemKeys();
    std::istringstream in(text);
    std::string raw, section;
    long lineNo = 0;
    while (std::getline(in, raw)) {
        ++lineNo;
        const std::string at = where + ":" + std::to_string(lineNo);
        std::string line = raw;
        const auto hash = line.find_first_of("#;");
        if (hash != std::string::npos) line.erase(hash);
        line = trim(line);
        if (line.empty()) continue;
        if (line.front() == '[') {
            if (line.back() != ']')
                throw InputError(at, "section header \"" + line + "\" has no closing ]", "write [problem]");
            section = trim(line.substr(1, line.size() - 2));
            if (!kSections.count(section))
                throw InputError(at, "unknown section [" + section + "]",
                                 "use [problem], [benchmark], [planner] (OMPL.app's) or [unbolt]");
            continue;
        }
        const auto eq = line.find('=');
        if (eq == std::string::npos)
            throw InputError(at, "\"" + line + "\" is not key = value", "write one key = value per line");
        const std::string key = trim(line.substr(0, eq));
        const std::string value = trim(line.substr(eq + 1));
        if (key.empty()) throw InputError(at, "a value without a key", "write key = value");
        if (section.empty())
            throw InputError(at, "key " + key + " comes before any section", "put it under [problem] or [benchmark]");
        if (section == "planner") {
            readPlannerKey(key, value, lineNo, at, cfg);
            continue;
        }
        const bool used = (section == "problem" && known.count(key)) ||
                          (section == "benchmark" && (key == "time_limit" || key == "run_count")) ||
                          (section == "unbolt" &&
                           (key == "goal" || key == "rotation" || key == "penetration_tolerance" || key == "units"));
        if (!used && ignoredKey(section, key)) {
            cfg.ignored.push_back("[" + section + "] " + key);
            continue;
        }
        if (!used && section == "problem" && key == "control")
            throw InputError(at + ": [problem] control",
                             "\"" + value + "\": OMPL.app's control-based problem (a robot with dynamics, planned "
                             "with controls); unbolt plans geometric rigid-body motions",
                             "plan it with OMPL.app's control planners, or remove the key for the geometric problem");
        if (!used) {
            std::string todo = "known keys of [" + section + "]: ";
            if (section == "problem")
                todo += "name, robot, world, start.x/y/z, start.axis.x/y/z, start.theta, goal.*, threshold, "
                        "volume.min.x/y/z, volume.max.x/y/z";
            else if (section == "benchmark")
                todo += "time_limit, run_count (mem_limit, output, save_paths, simplify are read and not used)";
            else
                todo += "goal (disassembled | pose), rotation (0 | 1), penetration_tolerance, units";
            throw InputError(at, "unknown key " + key + " in [" + section + "]", todo);
        }
        auto [it, inserted] = keys[section].emplace(key, Entry{value, lineNo});
        if (!inserted)
            throw InputError(at, "[" + section + "] " + key + " is given twice (first on line " +
                                     std::to_string(it->second.line) + ")",
                             "keep one of them");
    }
    return keys;
}

/// volume.min/max.*: all six or none; start and goal inside.
void readVolume(const Reader& r, OmplAppConfig& cfg) {
    int volumeKeys = 0;
    for (const char* m : {"volume.min.", "volume.max."})
        for (char c : std::string("xyz")) volumeKeys += r.find("problem", std::string(m) + c) ? 1 : 0;
    if (volumeKeys > 0) {
        const std::string todo = "give all six of volume.min.x/y/z and volume.max.x/y/z, or none (unbolt then bounds "
                                 "the part as for an assembly)";
        Eigen::Vector3d lo, hi;
        for (int i = 0; i < 3; ++i) {
            lo[i] = r.number("problem", std::string("volume.min.") + "xyz"[i], todo);
            hi[i] = r.number("problem", std::string("volume.max.") + "xyz"[i], todo);
            if (!(lo[i] < hi[i]))
                throw InputError(r.at("problem", std::string("volume.max.") + "xyz"[i]),
                                 "is not above volume.min." + std::string(1, "xyz"[i]),
                                 "make each volume.max larger than its volume.min");
        }
        for (const auto& [which, pose] : {std::pair{"start", cfg.start}, std::pair{"goal", cfg.goal}})
            for (int i = 0; i < 3; ++i)
                if (pose.position[i] < lo[i] || pose.position[i] > hi[i]) {
                    std::ostringstream what;
                    what.precision(10);
                    what << "= " << pose.position[i] << " is outside the volume [" << lo[i] << ", " << hi[i] << "]";
                    throw InputError(r.at("problem", std::string(which) + "." + "xyz"[i]), what.str(),
                                     "move the pose inside volume.min/max, or widen the volume");
                }
        cfg.volumeMin = lo;
        cfg.volumeMax = hi;
    }
}

/// [benchmark] time_limit and run_count.
void readBenchmark(const Reader& r, OmplAppConfig& cfg) {
    cfg.timeLimit = r.optionalNumber("benchmark", "time_limit", "give the time limit in seconds, > 0");
    if (cfg.timeLimit && !(*cfg.timeLimit > 0))
        throw InputError(r.at("benchmark", "time_limit"), "must be > 0", "give the time limit in seconds, > 0");
    if (r.find("benchmark", "run_count")) {
        const double runs = r.number("benchmark", "run_count", "give the number of runs, a whole number >= 1");
        if (!(runs >= 1) || runs != std::floor(runs) || runs > 1e9)
            throw InputError(r.at("benchmark", "run_count"), "must be a whole number >= 1",
                             "give the number of runs, e.g. run_count = 10");
        cfg.runCount = static_cast<long>(runs);
    }
}

/// [unbolt]: goal, rotation, penetration_tolerance, units.
void readUnboltSection(const Reader& r, OmplAppConfig& cfg) {
    if (const Entry* e = r.find("unbolt", "goal")) {
        if (e->value != "disassembled" && e->value != "pose")
            throw InputError(r.at("unbolt", "goal"), "\"" + e->value + "\" is neither disassembled nor pose",
                             "write goal = disassembled (Assemble-Them-All's goal) or goal = pose (goal.*)");
        cfg.disassembledGoal = e->value == "disassembled";
    }
    if (const Entry* e = r.find("unbolt", "rotation")) {
        bool b = false;
        if (!parseBool(e->value, &b))
            throw InputError(r.at("unbolt", "rotation"), "\"" + e->value + "\" is not 0 or 1",
                             "write rotation = 1 (SE(3)) or rotation = 0 (translation only)");
        cfg.rotation = b;
    }
    cfg.penetrationTolerance =
        r.optionalNumber("unbolt", "penetration_tolerance", "give a positive length in the meshes' units");
    if (cfg.penetrationTolerance && !(*cfg.penetrationTolerance > 0))
        throw InputError(r.at("unbolt", "penetration_tolerance"), "must be > 0",
                         "give a positive length in the meshes' units, or remove the key");
    if (const Entry* e = r.find("unbolt", "units")) cfg.units = e->value;
}

/// OMPL.app's 2-D problems (SE(2): start.x/y and start.theta, no start.z and no axis) are refused by name.
void refuse2d(const Reader& r, const std::string& where) {
    for (const char* which : {"start", "goal"}) {
        const std::string w = which;
        const bool planar = r.find("problem", w + ".theta") && !r.find("problem", w + ".z") &&
                            !r.find("problem", w + ".axis.x") && !r.find("problem", w + ".axis.y") &&
                            !r.find("problem", w + ".axis.z");
        if (!planar) continue;
        throw InputError(where + ": [problem] " + w + ".z",
                         "missing: " + w + ".x/y/theta without " + w + ".z and " + w +
                             ".axis.* is OMPL.app's 2-D problem (a rigid body in the plane, SE(2)); unbolt plans "
                             "rigid bodies in 3-D (R^3, SE(3)), and its 2-D planning is of point robots on its own "
                             "maps, not of a turning body in a plane",
                         "plan it with OMPL.app (its SE(2) rigid-body setup); adding " + w + ".z and " + w +
                             ".axis.x/y/z (and the same for the other pose) makes an SE(3) problem, in which the robot "
                             "may leave the plane");
    }
}

}  // namespace

OmplAppConfig parseOmplAppConfig(const std::string& text, const std::string& where) {
    OmplAppConfig cfg;
    cfg.where = where;
    const auto keys = readKeys(text, where, cfg);
    const Reader r(where, keys);
    const std::string meshTodo = "name the mesh file, relative to the .cfg's folder (any format assimp reads)";
    cfg.robot = r.text("problem", "robot", meshTodo);
    cfg.world = r.text("problem", "world", meshTodo);
    if (const Entry* e = r.find("problem", "name")) cfg.name = e->value;
    refuse2d(r, where);
    cfg.start = r.pose("start");
    cfg.goal = r.pose("goal");
    cfg.threshold = r.optionalNumber("problem", "threshold", "give the goal tolerance as a number >= 0");
    if (cfg.threshold && *cfg.threshold < 0)
        throw InputError(r.at("problem", "threshold"), "is negative", "give a goal tolerance >= 0");
    readVolume(r, cfg);
    readBenchmark(r, cfg);
    readUnboltSection(r, cfg);
    return cfg;
}

OmplAppConfig readOmplAppConfig(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "cannot be read", "check the path to the .cfg file");
    std::ostringstream s;
    s << in.rdbuf();
    return parseOmplAppConfig(s.str(), file);
}

std::string mapOmplAppPlanner(const std::string& name, const std::vector<std::string>& registered) {
    static const std::map<std::string, std::string> kSame = {
        {"rrt", "rrt"}, {"rrtconnect", "rrtconnect"}, {"kpiece", "kpiece"}, {"bitrrt", "bitrrt"}};
    auto it = kSame.find(name);
    const std::string ours = it != kSame.end() ? it->second : name;
    for (const auto& r : registered)
        if (r == ours) return ours;
    return {};
}

}  // namespace unbolt
