#include "planners/PcaCylinderSampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace unbolt::planners {

PcaCylinderSampler::PcaCylinderSampler(unsigned int dimension) : dim_(dimension) {
    if (dim_ == 0) throw std::invalid_argument("PcaCylinderSampler: dimension must be at least 1");
    clear();
}

void PcaCylinderSampler::setRadiusQuantile(double q) {
    if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("PcaCylinderSampler: radius quantile must be in [0, 1]");
    quantile_ = q;
}

void PcaCylinderSampler::clear() {
    offsets_.clear();
    moment_ = Eigen::MatrixXd::Zero(dim_, dim_);
    sum_ = Eigen::VectorXd::Zero(dim_);
    axis_ = Eigen::VectorXd::Unit(dim_, 0);
    basis_ = orthonormalComplement(axis_);
    eigenvalues_ = Eigen::VectorXd::Zero(dim_);
    eigenvectors_ = Eigen::MatrixXd::Identity(dim_, dim_);
    radius_ = floor_;
    hasAxis_ = false;
}

void PcaCylinderSampler::addSample(const Eigen::VectorXd& offset) {
    if (static_cast<unsigned int>(offset.size()) != dim_)
        throw std::invalid_argument("PcaCylinderSampler::addSample: offset has the wrong dimension");
    offsets_.push_back(offset);
    moment_.noalias() += offset * offset.transpose();
    sum_ += offset;
}

Eigen::MatrixXd PcaCylinderSampler::orthonormalComplement(const Eigen::VectorXd& axis) {
    const auto n = axis.size();
    if (n <= 1) return Eigen::MatrixXd(n, 0);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(axis);
    const Eigen::MatrixXd q = qr.householderQ();
    return q.rightCols(n - 1);
}

void PcaCylinderSampler::recompute() {
    if (offsets_.empty()) {
        radius_ = floor_;
        return;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(moment_ / static_cast<double>(offsets_.size()));
    eigenvalues_ = solver.eigenvalues();
    eigenvectors_ = solver.eigenvectors().rowwise().reverse();
    Eigen::VectorXd next = solver.eigenvectors().col(dim_ - 1);
    usedMean_ = false;
    if (dim_ >= 2 && eigenvalues_[dim_ - 1] < isotropyRatio_ * eigenvalues_[dim_ - 2] && sum_.norm() > 0.0) {
        next = sum_;  // no principal direction: escape along the mean offset
        usedMean_ = true;
    }
    next.normalize();
    if (hasAxis_) {
        if (next.dot(axis_) < 0.0) next = -next;  // keep the sign of the previous axis
    } else {
        double s = next.dot(sum_);
        if (std::abs(s) <= 1e-12 * sum_.norm()) {  // symmetric cloud: make the largest component positive
            Eigen::Index idx = 0;
            next.cwiseAbs().maxCoeff(&idx);
            s = next[idx];
        }
        if (s < 0.0) next = -next;
    }
    axis_ = next;
    hasAxis_ = true;
    basis_ = orthonormalComplement(axis_);

    std::vector<double> orth;
    orth.reserve(offsets_.size());
    for (const auto& o : offsets_) orth.push_back((o - o.dot(axis_) * axis_).norm());
    const auto k = static_cast<std::size_t>(std::ceil(quantile_ * static_cast<double>(orth.size()))) ;
    const std::size_t idx = k == 0 ? 0 : std::min(orth.size() - 1, k - 1);
    std::nth_element(orth.begin(), orth.begin() + static_cast<std::ptrdiff_t>(idx), orth.end());
    radius_ = std::max(orth[idx], floor_);
}

Eigen::VectorXd PcaCylinderSampler::sample(int direction, double hmin, double hmax, double* height) {
    const double h = hmax > hmin ? rng_.uniformReal(hmin, hmax) : hmin;
    if (height != nullptr) *height = h;
    Eigen::VectorXd out = (direction >= 0 ? h : -h) * axis_;
    if (dim_ == 1) return out;
    const unsigned int m = dim_ - 1;
    const double p = radius_ * std::pow(rng_.uniform01(), 1.0 / static_cast<double>(m));
    Eigen::VectorXd t(m);
    double norm = 0.0;
    do {
        for (unsigned int i = 0; i < m; ++i) t[i] = rng_.gaussian01();
        norm = t.norm();
    } while (norm < 1e-12);
    out += basis_ * (p * t / norm);
    return out;
}

}  // namespace unbolt::planners
