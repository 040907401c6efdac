#include "motion/Trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hbf::motion {

Trajectory::Trajectory(std::vector<Eigen::VectorXd> waypoints) : waypoints_(std::move(waypoints)) {
    for (std::size_t i = 1; i < waypoints_.size(); ++i)
        if (waypoints_[i].size() != waypoints_[0].size())
            throw std::invalid_argument("Trajectory: waypoint " + std::to_string(i) + " has " +
                                        std::to_string(waypoints_[i].size()) + " entries, waypoint 0 has " +
                                        std::to_string(waypoints_[0].size()));
}

double Trajectory::length() const {
    double total = 0.0;
    for (std::size_t i = 1; i < waypoints_.size(); ++i) total += (waypoints_[i] - waypoints_[i - 1]).norm();
    return total;
}

std::vector<Eigen::VectorXd> Trajectory::densify(double resolution) const {
    if (!(resolution > 0.0))
        throw std::invalid_argument("Trajectory::densify: resolution must be positive, got " + std::to_string(resolution));
    std::vector<Eigen::VectorXd> out;
    if (waypoints_.empty()) return out;
    out.push_back(waypoints_.front());
    for (std::size_t i = 1; i < waypoints_.size(); ++i) {
        const Eigen::VectorXd& a = waypoints_[i - 1];
        const Eigen::VectorXd& b = waypoints_[i];
        const int steps = std::max(1, int(std::ceil((b - a).norm() / resolution)));
        for (int k = 1; k < steps; ++k) out.push_back(a + (b - a) * (double(k) / steps));
        out.push_back(b);
    }
    return out;
}

Eigen::VectorXd Trajectory::at(double s) const {
    if (waypoints_.empty()) throw std::logic_error("Trajectory::at: empty trajectory");
    if (s <= 0.0) return waypoints_.front();
    for (std::size_t i = 1; i < waypoints_.size(); ++i) {
        const double len = (waypoints_[i] - waypoints_[i - 1]).norm();
        if (s <= len && len > 0.0) return waypoints_[i - 1] + (waypoints_[i] - waypoints_[i - 1]) * (s / len);
        s -= len;
    }
    return waypoints_.back();
}

Trajectory Trajectory::reversed() const {
    return Trajectory(std::vector<Eigen::VectorXd>(waypoints_.rbegin(), waypoints_.rend()));
}

}  // namespace hbf::motion
