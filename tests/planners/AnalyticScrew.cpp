#include "AnalyticScrew.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace unbolt::planners::test {

namespace ob = ompl::base;

namespace {
// R^T v for a row-major R.
void toLocal(const std::array<double, 9>& r, const double* v, double* out) {
    for (int i = 0; i < 3; ++i) out[i] = r[0 * 3 + i] * v[0] + r[1 * 3 + i] * v[1] + r[2 * 3 + i] * v[2];
}
}  // namespace

bool screwFree(const ScrewSpec& spec, const double* x, const double* rotationVector) {
    double l[3], v[3];
    toLocal(spec.rotation, x, l);
    toLocal(spec.rotation, rotationVector, v);
    const double u = spec.unit, pitch = spec.pitch * u;
    if (l[2] >= spec.turns * pitch) return true;
    if (std::abs(l[0]) > spec.clearance * u || std::abs(l[1]) > spec.clearance * u) return false;
    if (std::hypot(v[0], v[1]) > spec.cAngle || l[2] < -pitch) return false;
    const double a = l[2] - pitch * v[2] / (2.0 * M_PI);  // offset from the helix through the start
    return std::abs(a - pitch * std::round(a / pitch)) <= spec.axialPlay * u;
}

AnalyticProblem makeScrew(const ScrewSpec& spec) {
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    b.setLow(-30.0 * spec.unit);
    b.setHigh(30.0 * spec.unit);
    space->setBounds(b);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([spec, space](const ob::State* s) {  // the space, not si (no ownership cycle)
        if (!space->satisfiesBounds(s)) return false;
        const auto* st = s->as<ob::SE3StateSpace::StateType>();
        const double x[3] = {st->getX(), st->getY(), st->getZ()};
        double rv[3];
        rotationVector(s, rv);
        return screwFree(spec, x, rv);
    });
    // Resolution: a fifth of the smaller play, translation and radians added (SE(3)'s distance).
    finish(si, 0.2 * std::min(spec.clearance * spec.unit, spec.cAngle) / space->getMaximumExtent());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE3StateSpace> start(space);
    start->setXYZ(0, 0, 0);
    start->rotation().setIdentity();
    pdef->addStartState(start);
    class Unscrewed : public ob::GoalRegion {
    public:
        Unscrewed(const ob::SpaceInformationPtr& si, const ScrewSpec& spec) : ob::GoalRegion(si), spec_(spec) {
            setThreshold(1e-12);
        }
        double distanceGoal(const ob::State* s) const override {
            const auto* st = s->as<ob::SE3StateSpace::StateType>();
            const double x[3] = {st->getX(), st->getY(), st->getZ()};
            double l[3];
            toLocal(spec_.rotation, x, l);
            return std::max(0.0, spec_.turns * spec_.pitch * spec_.unit - l[2]);
        }

    private:
        ScrewSpec spec_;
    };
    pdef->setGoal(std::make_shared<Unscrewed>(si, spec));
    return {"screw", si, pdef};
}

}  // namespace unbolt::planners::test
