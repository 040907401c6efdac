#pragma once

#include <Eigen/Core>

#include <vector>

namespace hbf::motion {

// A joint-space path: waypoints joined by straight segments (linear interpolation per joint).
// What a Move / MoveHolding action carries, and what playback and the swept volume are built from.
class Trajectory {
public:
    Trajectory() = default;
    explicit Trajectory(std::vector<Eigen::VectorXd> waypoints);

    const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }
    bool empty() const { return waypoints_.empty(); }
    int size() const { return static_cast<int>(waypoints_.size()); }
    const Eigen::VectorXd& front() const { return waypoints_.front(); }
    const Eigen::VectorXd& back() const { return waypoints_.back(); }

    // Sum of the segments' Euclidean joint-space lengths.
    double length() const;
    // The waypoints plus evenly spaced points on every segment, no two consecutive points farther
    // apart than `resolution` (Euclidean, joint space); the endpoints are included exactly.
    std::vector<Eigen::VectorXd> densify(double resolution) const;
    // The configuration at arc length s (clamped to [0, length()]).
    Eigen::VectorXd at(double s) const;
    Trajectory reversed() const;

private:
    std::vector<Eigen::VectorXd> waypoints_;
};

}  // namespace hbf::motion
