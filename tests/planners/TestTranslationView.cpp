#include <gtest/gtest.h>

#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include "planners/TranslationView.h"

namespace ob = ompl::base;
using unbolt::planners::TranslationView;

TEST(TranslationView, RealVectorUsesAllDimensions) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(4);
    space->setBounds(-2.0, 3.0);
    TranslationView view(space.get());
    ASSERT_TRUE(view.supported());
    EXPECT_EQ(view.dimension(), 4u);
    ob::ScopedState<> s(space);
    Eigen::Vector4d t(1.0, -1.5, 0.25, 2.0);
    view.set(s.get(), t);
    for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(s[i], t[i]);
    EXPECT_TRUE(view.get(s.get()).isApprox(t));
    EXPECT_DOUBLE_EQ(view.largestExtent(), 5.0);
}

TEST(TranslationView, Se3WritesPositionAndKeepsRotation) {
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    b.setLow(0, -1);
    b.setHigh(0, 1);
    b.setLow(1, -2);
    b.setHigh(1, 2);
    b.setLow(2, -7);
    b.setHigh(2, 1);
    space->setBounds(b);
    TranslationView view(space.get());
    ASSERT_TRUE(view.supported());
    EXPECT_EQ(view.dimension(), 3u);
    ob::ScopedState<ob::SE3StateSpace> s(space);
    s->setXYZ(0.0, 0.0, 0.0);
    s->rotation().x = 0.5;
    s->rotation().y = 0.5;
    s->rotation().z = 0.5;
    s->rotation().w = 0.5;
    view.set(s.get(), Eigen::Vector3d(0.1, 0.2, -0.3));
    EXPECT_DOUBLE_EQ(s->getX(), 0.1);
    EXPECT_DOUBLE_EQ(s->getY(), 0.2);
    EXPECT_DOUBLE_EQ(s->getZ(), -0.3);
    EXPECT_DOUBLE_EQ(s->rotation().w, 0.5);
    EXPECT_DOUBLE_EQ(s->rotation().x, 0.5);
    EXPECT_DOUBLE_EQ(view.largestExtent(), 8.0);
    EXPECT_TRUE(view.lowerBounds().isApprox(Eigen::Vector3d(-1, -2, -7)));
}

TEST(TranslationView, Se2AndNestedCompound) {
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds b2(2);
    b2.setLow(-1.0);
    b2.setHigh(1.0);
    se2->setBounds(b2);
    TranslationView v2(se2.get());
    ASSERT_TRUE(v2.supported());
    EXPECT_EQ(v2.dimension(), 2u);
    ob::ScopedState<ob::SE2StateSpace> s(se2);
    s->setYaw(0.7);
    v2.set(s.get(), Eigen::Vector2d(0.3, -0.4));
    EXPECT_DOUBLE_EQ(s->getX(), 0.3);
    EXPECT_DOUBLE_EQ(s->getY(), -0.4);
    EXPECT_DOUBLE_EQ(s->getYaw(), 0.7);

    // (SE(2) x SO(2)): the translation is found through the first subspace recursively.
    auto compound = std::make_shared<ob::CompoundStateSpace>();
    compound->addSubspace(se2, 1.0);
    compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    TranslationView vc(compound.get());
    ASSERT_TRUE(vc.supported());
    ob::ScopedState<> c(compound);
    vc.set(c.get(), Eigen::Vector2d(-0.5, 0.5));
    EXPECT_TRUE(vc.get(c.get()).isApprox(Eigen::Vector2d(-0.5, 0.5)));
    EXPECT_DOUBLE_EQ(c[0], -0.5);
    EXPECT_DOUBLE_EQ(c[1], 0.5);
}

TEST(TranslationView, SpaceWithoutTranslationIsUnsupported) {
    auto so3 = std::make_shared<ob::SO3StateSpace>();
    TranslationView view(so3.get());
    EXPECT_FALSE(view.supported());
    EXPECT_FALSE(TranslationView::isSupported(so3.get()));
    ob::ScopedState<> s(so3);
    EXPECT_THROW(view.get(s.get()), std::logic_error);
}

TEST(DisplacementView, FullModeRoundTripsTranslationAndScaledRotation) {
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    b.setLow(-5);
    b.setHigh(5);
    space->setBounds(b);
    ASSERT_TRUE(unbolt::planners::DisplacementView::hasRotation(space.get()));
    ob::ScopedState<ob::SE3StateSpace> ref(space), s(space);
    ref->setXYZ(1, 2, 3);
    ref->rotation().setAxisAngle(0, 0, 1, 0.3);
    unbolt::planners::DisplacementView full(space.get(), unbolt::planners::DisplacementView::Mode::Full);
    full.setReference(ref.get());
    full.setRotationScale(2.0);
    ASSERT_EQ(full.dimension(), 6u);
    EXPECT_NEAR(full.get(ref.get()).tail(3).norm(), 0.0, 1e-12);  // no turn relative to the reference
    Eigen::VectorXd d(6);
    d << 0.5, -1.0, 2.0, 0.2, -0.4, 0.6;  // rotation vector (0.1, -0.2, 0.3) rad x rho 2
    s = ref;
    full.set(s.get(), d);
    EXPECT_DOUBLE_EQ(s->getX(), 0.5);
    EXPECT_DOUBLE_EQ(s->getZ(), 2.0);
    EXPECT_TRUE((full.get(s.get()) - d).norm() < 1e-12) << full.get(s.get()).transpose();
    // The turn is applied on top of the reference: its angle from the reference is |(0.1, -0.2, 0.3)|.
    const Eigen::Quaterniond qs(s->rotation().w, s->rotation().x, s->rotation().y, s->rotation().z);
    const Eigen::Quaterniond qr(ref->rotation().w, ref->rotation().x, ref->rotation().y, ref->rotation().z);
    EXPECT_NEAR(qs.angularDistance(qr), std::sqrt(0.01 + 0.04 + 0.09), 1e-12);
    // Rotation mode keeps the translation; bounds are +-pi (x rho in Full mode).
    unbolt::planners::DisplacementView turns(space.get(), unbolt::planners::DisplacementView::Mode::Rotation);
    turns.setReference(ref.get());
    turns.set(s.get(), Eigen::Vector3d(0.0, 0.0, 0.1));
    EXPECT_DOUBLE_EQ(s->getX(), 0.5);
    EXPECT_NEAR(turns.get(s.get())[2], 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(full.upperBounds()[5], 2.0 * M_PI);
    EXPECT_DOUBLE_EQ(full.lowerBounds()[0], -5.0);
    // R^3 has no rotation: a Full view of it is unsupported.
    auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
    EXPECT_FALSE(unbolt::planners::DisplacementView(r3.get(), unbolt::planners::DisplacementView::Mode::Full).supported());
}
