#include "sequence/SequenceFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/Errors.h"

namespace unbolt::sequence {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kWriteIt = "write it with `unbolt disassemble --out DIR` (DIR/sequence.json)";

double finite(const json& v, const std::string& where) {
    if (!v.is_number()) throw InputError(where, "is " + v.dump() + ", not a number", kWriteIt);
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw InputError(where, "is not a finite number", kWriteIt);
    return x;
}

Pose poseOf(const json& a, bool rotation, const std::string& where) {
    const std::size_t n = rotation ? 7 : 3;
    if (!a.is_array() || a.size() != n)
        throw InputError(where, std::string("must be ") + (rotation ? "[x, y, z, qx, qy, qz, qw] (state_space SE3)"
                                                                    : "[x, y, z] (state_space R3)"),
                         kWriteIt);
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(finite(a[i], where + "[" + std::to_string(i) + "]"));
    Pose p;
    p.translation = {v[0], v[1], v[2]};
    if (rotation) {
        p.rotation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
        if (p.rotation.norm() < 1e-9) throw InputError(where, "has a zero quaternion", kWriteIt);
        p.rotation.normalize();
    }
    return p;
}

const json& field(const json& object, const char* key, const std::string& where) {
    if (!object.is_object() || !object.contains(key))
        throw InputError(where, std::string("has no \"") + key + "\"", kWriteIt);
    return object[key];
}

std::string text(const json& v, const std::string& where) {
    if (!v.is_string()) throw InputError(where, "is " + v.dump() + ", not a part name", kWriteIt);
    return v.get<std::string>();
}

}  // namespace

RecordedSequence readSequenceFile(const fs::path& given) {
    std::error_code ec;
    const fs::path file = fs::is_directory(given, ec) ? given / "sequence.json" : given;
    RecordedSequence out;
    out.file = file.string();
    std::ifstream in(file);
    if (!in)
        throw InputError(out.file, fs::exists(file, ec) ? "cannot be read" : "does not exist",
                         "give the sequence.json (or the --out folder) of `unbolt disassemble`");
    json doc;
    try {
        doc = json::parse(in);
    } catch (const json::parse_error& e) {
        throw InputError(out.file, std::string("is not JSON (") + e.what() + ")", kWriteIt);
    }
    if (!doc.is_object()) throw InputError(out.file, "is not a JSON object", kWriteIt);
    out.assembly = text(field(doc, "assembly", out.file), out.file + ": assembly");
    const std::string space = doc.value("state_space", std::string("R3"));
    if (space != "R3" && space != "SE3")
        throw InputError(out.file + ": state_space", "is \"" + space + "\", not R3 or SE3", kWriteIt);
    out.rotation = space == "SE3";
    if (doc.contains("penetration_tolerance")) {
        const double t = finite(doc["penetration_tolerance"], out.file + ": penetration_tolerance");
        if (!(t > 0)) throw InputError(out.file + ": penetration_tolerance", "must be > 0", kWriteIt);
        out.tolerance = t;
    }
    const json& steps = field(doc, "steps", out.file);
    if (!steps.is_array()) throw InputError(out.file + ": steps", "is not a list", kWriteIt);
    if (steps.empty())
        throw InputError(out.file + ": steps", "is empty: no part came out, nothing to replay",
                         "plan it again (a longer --time-limit), or replay a sequence with steps");
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const std::string where = out.file + ": steps[" + std::to_string(k) + "]";
        const json& s = steps[k];
        RecordedStep step;
        step.part = text(field(s, "part", where), where + ".part");
        const json& present = field(s, "present", where);
        if (!present.is_array()) throw InputError(where + ".present", "is not a list of part names", kWriteIt);
        for (std::size_t i = 0; i < present.size(); ++i)
            step.present.push_back(text(present[i], where + ".present[" + std::to_string(i) + "]"));
        const json& path = field(s, "path", where);
        if (!path.is_array() || path.empty()) throw InputError(where + ".path", "is not a list of poses", kWriteIt);
        for (std::size_t i = 0; i < path.size(); ++i)
            step.path.push_back(poseOf(path[i], out.rotation, where + ".path[" + std::to_string(i) + "]"));
        if (s.contains("rotation_center")) {
            const json& c = s["rotation_center"];
            if (!c.is_array() || c.size() != 3) throw InputError(where + ".rotation_center", "is not [x, y, z]", kWriteIt);
            step.rotationCenter = Eigen::Vector3d(finite(c[0], where + ".rotation_center[0]"),
                                                  finite(c[1], where + ".rotation_center[1]"),
                                                  finite(c[2], where + ".rotation_center[2]"));
        }
        out.steps.push_back(std::move(step));
    }
    return out;
}

std::vector<ReplayStep> matchSteps(const RecordedSequence& recorded, const MultiPartAssembly& assembly) {
    std::map<std::string, std::size_t> index;
    std::string names;
    for (std::size_t i = 0; i < assembly.size(); ++i) {
        index[assembly.name(i)] = i;
        names += (names.empty() ? "" : ", ") + assembly.name(i);
    }
    auto find = [&](const std::string& name, const std::string& where) {
        auto it = index.find(name);
        if (it == index.end())
            throw InputError(where, "names " + name + ", which is not a part of " + assembly.label,
                             "replay it on the assembly it was planned on (--assembly DIR or --builtin NAME); parts: " +
                                 names);
        return it->second;
    };
    std::vector<bool> out(assembly.size(), false);
    std::vector<ReplayStep> steps;
    for (std::size_t k = 0; k < recorded.steps.size(); ++k) {
        const RecordedStep& r = recorded.steps[k];
        const std::string where = recorded.file + ": steps[" + std::to_string(k) + "]";
        ReplayStep s;
        s.part = find(r.part, where + ".part");
        if (out[s.part]) throw InputError(where + ".part", r.part + " came out at an earlier step", kWriteIt);
        for (const std::string& p : r.present) {
            const std::size_t i = find(p, where + ".present");
            if (out[i]) throw InputError(where + ".present", p + " is present after it came out", kWriteIt);
            if (i == s.part) throw InputError(where + ".present", "holds the part itself (" + p + ")", kWriteIt);
            s.present.push_back(i);
        }
        if (r.rotationCenter && (*r.rotationCenter - assembly.centers.at(s.part)).norm() > 1e-6 * assembly.scale) {
            std::ostringstream what;
            what << "rotation_center of " << r.part << " is (" << r.rotationCenter->transpose() << "), the assembly's ("
                 << assembly.centers.at(s.part).transpose() << ")";
            throw InputError(where, what.str(), "the sequence was planned on other meshes: replay it on those");
        }
        s.path = r.path;
        out[s.part] = true;
        steps.push_back(std::move(s));
    }
    return steps;
}

}  // namespace unbolt::sequence
