#pragma once
// Motion validation that cannot step through a wall.
#include <ompl/base/MotionValidator.h>

#include "core/CollisionChecker.h"

namespace unbolt {

struct ExtractionProblem;

/// Checks a straight motion (linear in translation, slerp in rotation) at sub-steps whose largest
/// displacement of any point of the moving part is at most `step` (<= half the thinnest convex piece,
/// so no wall can fit between two checked poses). Checks the end state first, then bisection order.
class SceneMotionValidator : public ompl::base::MotionValidator {
public:
    /// `radius`: largest distance of the moving part's points from its rotation centre (SE(3) only).
    SceneMotionValidator(const ompl::base::SpaceInformationPtr& si, double step, double radius);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& lastValid) const override;

    double step() const { return step_; }
    /// Number of sub-steps needed between two states.
    unsigned int segmentCount(const ompl::base::State* s1, const ompl::base::State* s2) const;

private:
    double step_;
    double radius_;
};

}  // namespace unbolt
