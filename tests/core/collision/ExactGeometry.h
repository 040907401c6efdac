#pragma once

// Exact reference tests, written independently of Bullet, to measure the collision layer against.

#include "geometry/Pose.h"
#include "util/Random.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hbf::testsupport {

inline Eigen::Quaterniond randomRotation(Rng& rng) {
    Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    q.normalize();
    return q;
}

inline geometry::Pose randomPose(Rng& rng, const Eigen::Vector3d& centre, double spread) {
    geometry::Pose p = geometry::Pose::Identity();
    p.linear() = randomRotation(rng).toRotationMatrix();
    p.translation() = centre + Eigen::Vector3d(rng.uniform(-spread, spread), rng.uniform(-spread, spread),
                                               rng.uniform(-spread, spread));
    return p;
}

// Separating-axis test of two boxes (half extents ha, hb). Returns the penetration depth when they
// overlap (> 0, exact: the minimum translation distance is along one of the 15 axes), otherwise
// minus the largest gap along the axes (a lower bound on their distance, negated).
inline double boxBoxPenetration(const Eigen::Vector3d& ha, const geometry::Pose& a, const Eigen::Vector3d& hb,
                                const geometry::Pose& b) {
    const Eigen::Matrix3d A = a.linear(), B = b.linear();
    const Eigen::Vector3d d = b.translation() - a.translation();
    std::array<Eigen::Vector3d, 15> axes;
    int n = 0;
    for (int i = 0; i < 3; ++i) axes[std::size_t(n++)] = A.col(i);
    for (int i = 0; i < 3; ++i) axes[std::size_t(n++)] = B.col(i);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) axes[std::size_t(n++)] = A.col(i).cross(B.col(j));
    double minOverlap = std::numeric_limits<double>::infinity();
    for (const auto& raw : axes) {
        const double len = raw.norm();
        if (len < 1e-9) continue;  // parallel edges: covered by the face axes
        const Eigen::Vector3d l = raw / len;
        double ra = 0, rb = 0;
        for (int i = 0; i < 3; ++i) {
            ra += ha[i] * std::abs(l.dot(A.col(i)));
            rb += hb[i] * std::abs(l.dot(B.col(i)));
        }
        minOverlap = std::min(minOverlap, ra + rb - std::abs(l.dot(d)));
    }
    return minOverlap;
}

// Signed distance sphere (centre c, radius r) to box (half extents h at pose b); exact.
inline double sphereBoxDistance(const Eigen::Vector3d& c, double r, const Eigen::Vector3d& h, const geometry::Pose& b) {
    const Eigen::Vector3d p = b.inverse() * c;
    const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
    if ((p - q).norm() > 0) return (p - q).norm() - r;
    const Eigen::Vector3d inside = h - p.cwiseAbs();
    return -inside.minCoeff() - r;
}

// Signed distance sphere to cylinder (radius R, length L along local z at pose b); exact.
inline double sphereCylinderDistance(const Eigen::Vector3d& c, double r, double R, double L, const geometry::Pose& b) {
    const Eigen::Vector3d p = b.inverse() * c;
    const double rho = std::hypot(p.x(), p.y()), z = std::abs(p.z()), h = L / 2;
    if (rho <= R && z <= h) return -std::min(R - rho, h - z) - r;
    const double dr = std::max(rho - R, 0.0), dz = std::max(z - h, 0.0);
    return std::hypot(dr, dz) - r;
}

// Distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection, 5.1.9).
inline double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& q2) {
    const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    const double c = d1.dot(r), bb = d1.dot(d2), denom = a * e - bb * bb;
    s = denom > 1e-15 ? std::clamp((bb * f - c * e) / denom, 0.0, 1.0) : 0.0;
    t = (bb * s + f) / e;
    if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
    } else if (t > 1) {
        t = 1;
        s = std::clamp((bb - c) / a, 0.0, 1.0);
    }
    return ((p1 + d1 * s) - (p2 + d2 * t)).norm();
}

// Signed distance of two capsules (radius r, segment length L along local z); exact.
inline double capsuleCapsuleDistance(double ra, double la, const geometry::Pose& a, double rb, double lb,
                                     const geometry::Pose& b) {
    const Eigen::Vector3d za = a.linear().col(2) * (la / 2), zb = b.linear().col(2) * (lb / 2);
    return segmentDistance(a.translation() - za, a.translation() + za, b.translation() - zb, b.translation() + zb) -
           ra - rb;
}

}  // namespace hbf::testsupport
