#include "planners/mabrrt/Core.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace unbolt::planners::mabrrt {

Core::Core(const ompl::base::SpaceInformationPtr& spaceInformation, const MabRrtParams& params, Counters& counters)
    : si(spaceInformation), p(params), tree(spaceInformation, counters),
      view(spaceInformation->getStateSpace().get(), DisplacementView::Mode::Translation),
      probeView(spaceInformation->getStateSpace().get(), DisplacementView::Mode::Translation) {}

void Core::resetSearch() {
    static_cast<SearchState&>(*this) = SearchState{};
    probeFrame.resize(0, 0);
}

void Core::moveAnchor(Motion* node, const Eigen::VectorXd& translation) {
    anchor = node;
    anchorTranslation = translation;
    for (const auto& listener : anchorListeners) listener(node);
}

double Core::sceneScaleOrExtent() const {
    if (p.sceneScale > 0.0) return p.sceneScale;
    const double e = view.largestExtent();
    return e > 0.0 && std::isfinite(e) ? e : si->getMaximumExtent();
}

double Core::turnRadius() const {
    if (p.turnRadius > 0.0) return p.turnRadius;
    return angularResult.radius > 0.0 ? view.rotationScale() : kTurnRadiusFraction * sceneScaleOrExtent();
}

double Core::contactLengthInUse() const {
    return p.contactLength > 0.0 ? p.contactLength : kContactFraction * sceneScaleOrExtent();
}

double Core::probeBackoff() const {
    const double contacts = std::max(p.backoffContacts, rotationPossible ? p.se3ProbeClearance : 0.0);
    return std::max(p.axisProbeBackoff * sceneScaleOrExtent(), contacts * contactLengthInUse());
}

const Eigen::MatrixXd& Core::frame(unsigned int dimension) {
    if (probeFrame.size() != 0) return probeFrame;
    const auto n = static_cast<Eigen::Index>(dimension);
    if (p.probeFrame == MabRrtParams::kFrameGiven && givenDirections.cols() > 0 && givenDirections.rows() == n) {
        probeFrame = givenDirections;
    } else if (p.probeFrame == MabRrtParams::kFramePca && pca && pca->dimension() == n) {
        probeFrame = pca->eigenvectors();
    } else if (p.probeFrame == MabRrtParams::kFrameWorld) {
        probeFrame = Eigen::MatrixXd::Identity(n, n);
    } else {
        Eigen::MatrixXd g(n, n);
        for (Eigen::Index i = 0; i < n; ++i)
            for (Eigen::Index j = 0; j < n; ++j) g(i, j) = rng.gaussian01();
        Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
        probeFrame = qr.householderQ();
    }
    return probeFrame;
}

}  // namespace unbolt::planners::mabrrt
