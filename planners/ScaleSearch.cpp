#include "planners/ScaleSearch.h"

#include <algorithm>
#include <stdexcept>

namespace unbolt::planners {

namespace ob = ompl::base;

void ScaleSearch::validate(const ScaleSearchParams& p) {
    if (!(p.rmin > 0.0) || !(p.rmax >= p.rmin))
        throw std::invalid_argument("ScaleSearch: need 0 < rmin <= rmax");
    if (p.batchSize == 0) throw std::invalid_argument("ScaleSearch: batch size must be positive");
    if (!(p.growth > 1.0) || !(p.shrink > 1.0))
        throw std::invalid_argument("ScaleSearch: growth and shrink factors must be > 1 (r*g grows, r/s shrinks)");
    if (!(p.alphaMin <= p.alphaMax)) throw std::invalid_argument("ScaleSearch: need alphaMin <= alphaMax");
}

ScaleSearch::ScaleSearch(ob::SpaceInformationPtr si, const ScaleSearchParams& params)
    : ScaleSearch(si, params, DisplacementView(si->getStateSpace().get(), DisplacementView::Mode::Translation)) {}

ScaleSearch::ScaleSearch(ob::SpaceInformationPtr si, const ScaleSearchParams& params, const DisplacementView& view)
    : si_(std::move(si)), params_(params), view_(view), sphere_(std::max(1u, view_.dimension()), params.fiboJitter) {
    if (!view_.supported())
        throw std::invalid_argument("ScaleSearch: the state space '" + si_->getStateSpace()->getName() +
                                    "' has no R^N translation subspace (use R^N, SE(2), SE(3) or a compound "
                                    "whose first subspace is R^N)");
    validate(params_);
}

void ScaleSearch::setParams(const ScaleSearchParams& params) {
    validate(params);
    params_ = params;
    sphere_.setFiboJitter(params.fiboJitter);
}

double ScaleSearch::validityRate(const ob::State* start, double radius, std::vector<Eigen::VectorXd>* valid,
                                 std::size_t* checks) {
    const Eigen::VectorXd centre = view_.get(start);
    std::vector<Eigen::VectorXd> batch;
    sphere_.sampleBatch(centre, radius, params_.batchSize, batch);
    ob::State* candidate = si_->allocState();
    std::size_t nValid = 0;
    for (const auto& point : batch) {
        si_->copyState(candidate, start);
        view_.set(candidate, point);
        if (!si_->satisfiesBounds(candidate)) continue;
        if (checks != nullptr) ++*checks;
        if (si_->checkMotion(start, candidate)) {
            ++nValid;
            if (valid != nullptr) valid->push_back(point);
        }
    }
    si_->freeState(candidate);
    return static_cast<double>(nValid) / static_cast<double>(batch.size());
}

ScaleSearchResult ScaleSearch::run(const ob::State* start, const ob::PlannerTerminationCondition* ptc) {
    ScaleSearchResult result;
    double r = std::clamp(params_.r0, params_.rmin, params_.rmax);
    std::vector<Eigen::VectorXd> lastValid;
    for (unsigned int step = 0; step < params_.maxSteps; ++step) {
        if (ptc != nullptr && (*ptc)()) {
            result.interrupted = true;
            break;
        }
        lastValid.clear();
        const double alpha = validityRate(start, r, &lastValid, &result.motionChecks);
        result.history.push_back({r, alpha, lastValid.size(), params_.batchSize});
        if (alpha >= params_.alphaMin && alpha <= params_.alphaMax) {
            result.converged = true;
            result.radius = r;
            result.validPoints.insert(result.validPoints.end(), lastValid.begin(), lastValid.end());
            while (result.validPoints.size() < params_.minValidSamples && result.extraBatches < params_.maxSteps) {
                if (ptc != nullptr && (*ptc)()) {
                    result.interrupted = true;
                    break;
                }
                validityRate(start, r, &result.validPoints, &result.motionChecks);
                ++result.extraBatches;
            }
            return result;
        }
        double next = r;
        if (alpha < params_.alphaMin) {
            next = r / params_.shrink;
            result.validPoints.insert(result.validPoints.end(), lastValid.begin(), lastValid.end());
            lastValid.clear();  // already kept
        } else {
            next = r * params_.growth;
        }
        next = std::clamp(next, params_.rmin, params_.rmax);
        const bool pinned = next == r;
        r = next;
        if (pinned) break;  // stuck at rmin or rmax: repeating the same radius adds nothing
    }
    // No radius hit the interval: keep the last radius (clipped) and what was gathered.
    result.radius = std::clamp(r, params_.rmin, params_.rmax);
    result.validPoints.insert(result.validPoints.end(), lastValid.begin(), lastValid.end());
    return result;
}

}  // namespace unbolt::planners
