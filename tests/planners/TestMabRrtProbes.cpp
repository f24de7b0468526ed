// MabRrt's probes, the choices that save motion checks (issue 14): how far a leg's node stays from its
// contact (axis_probe_backoff_contacts) and straight probes before slides (axis_probe_slides_last).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "AnalyticProblems.h"
#include "MabRrtTestUtil.h"
#include "planners/MabRrt.h"

namespace {

namespace ob = ompl::base;
namespace test = unbolt::planners::test;
using unbolt::planners::MabRrt;
using unbolt::planners::MabRrtParams;
using namespace unbolt::planners::test::mabrrt;

MabRrtParams worldFrame() {
    MabRrtParams params;
    params.probeFrame = MabRrtParams::kFrameWorld;
    return params;
}

// Largest x of a tree vertex in the L passage's slot (z ~ 0): the end of the +x probe, short of the slot's end.
double slotEnd(const test::AnalyticProblem& p, const MabRrt& planner) {
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    double best = -1e300;
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
        const double* v = data.getVertex(i).getState()->as<ob::RealVectorStateSpace::StateType>()->values;
        if (std::abs(v[2]) < 0.25) best = std::max(best, v[0]);
    }
    return best;
}

TEST(MabRrtProbes, ALegsNodeStaysTwoContactLengthsShortOfItsContact) {
    // A validator that accepts a contact up to one tolerance deep leaves a probe's contact up to that deep in
    // the wall: a node backed off by less makes the next leg slide in contact (one tolerance per query).
    const double c = 0.5, length = 20.0, contact = 0.1;  // slot end at x = length + c
    const double declared = [&] {
        auto p = test::makeLPassage(c, length);
        MabRrt planner(p.si);
        EXPECT_TRUE(planner.params().hasParam("axis_probe_backoff_contacts"));
        return planner.getAxisProbeBackoffContacts();
    }();
    EXPECT_EQ(declared, 2.0);
    for (const double contacts : {2.0, 0.0}) {
        SCOPED_TRACE(contacts);
        test::seed(1201);
        auto p = test::makeLPassage(c, length);
        MabRrtParams params = worldFrame();
        params.contactLength = contact;
        params.backoffContacts = contacts;
        auto planner = expectSolves(p, 1201, 5.0, params);
        const double gap = length + c - slotEnd(p, *planner);
        const double backoff = std::max(params.axisProbeBackoff * planner->sceneScaleInUse(), contacts * contact);
        EXPECT_GE(gap, backoff - 1e-9);
        EXPECT_LE(gap, backoff + 0.2 * c);  // the contact itself is found within a validator step
        if (contacts > 0.0) EXPECT_GE(gap, 2.0 * contact - 1e-9);
        else EXPECT_LT(gap, 2.0 * contact);
    }
}

TEST(MabRrtProbes, StraightProbesComeBeforeTheSlidesOfProbesBlockedAtOnce) {
    // The L passage along the world axes: +x to the corner, then +z. The probes blocked at once (-x, +-y,
    // +-z from the start, in the clearance's play) wait; the straight probes reach the goal first, so none of
    // them creeps or slides. Without axis_probe_slides_last each of them searches for a tangent at once.
    std::size_t checks[2] = {0, 0};
    for (const bool last : {true, false}) {
        SCOPED_TRACE(last);
        test::seed(1301);
        auto p = test::makeLPassage();
        MabRrtParams params = worldFrame();
        params.slidesLast = last;
        auto planner = expectSolves(p, 1301, 5.0, params);
        EXPECT_EQ(planner->iterations(), 0u);
        const auto& s = planner->stats();
        if (last) {
            EXPECT_GE(s.deferredProbes, 4u);
            EXPECT_EQ(s.slides, 0u);
            EXPECT_LE(s.slideChecks, 8u);  // at most the +x probe's ring at the corner (head-on: no tangent)
        } else {
            EXPECT_EQ(s.deferredProbes, 0u);
            EXPECT_GT(s.slideChecks, 8u);
        }
        checks[last ? 0 : 1] = planner->motionChecks();
    }
    EXPECT_LT(checks[0], checks[1]);
    std::printf("L passage, world frame: %zu motion checks with slides last, %zu without\n", checks[0], checks[1]);
}

TEST(MabRrtProbes, DeferredSlidesStillSolveTheRotatedLPassage) {
    // In a turned scene every straight probe is blocked at once: the deferred slides are what solves it.
    test::seed(1401);
    auto p = test::makeRotatedLPassage(test::randomRotation(3));
    auto planner = expectSolves(p, 1401, 1.0);
    EXPECT_EQ(planner->iterations(), 0u);
    EXPECT_GT(planner->stats().deferredProbes, 0u);
    EXPECT_GT(planner->stats().slides, 0u);
}

}  // namespace
