#include "collision/ConvexCore.h"

#include <algorithm>
#include <cmath>

namespace hbf::collision {

Eigen::Vector3d ConvexCore::support(const Eigen::Vector3d& d) const {
    switch (kind) {
        case Kind::Point: return Eigen::Vector3d::Zero();
        case Kind::Segment: return {0, 0, d.z() >= 0 ? half.z() : -half.z()};
        case Kind::Box:
            return {d.x() >= 0 ? half.x() : -half.x(), d.y() >= 0 ? half.y() : -half.y(),
                    d.z() >= 0 ? half.z() : -half.z()};
        case Kind::Cylinder: {
            const double r = std::hypot(d.x(), d.y());
            const double z = d.z() >= 0 ? half.z() : -half.z();
            if (r < 1e-15) return {0, 0, z};
            return {radius * d.x() / r, radius * d.y() / r, z};
        }
        case Kind::Polytope: {
            std::size_t best = 0;
            double bestDot = -INFINITY;
            for (std::size_t i = 0; i < points.size(); ++i) {
                const double v = points[i].dot(d);
                if (v > bestDot) {
                    bestDot = v;
                    best = i;
                }
            }
            return points.empty() ? Eigen::Vector3d::Zero() : points[best];
        }
        case Kind::Triangle: {
            const double d0 = triangle[0].dot(d), d1 = triangle[1].dot(d), d2 = triangle[2].dot(d);
            return d0 >= d1 ? (d0 >= d2 ? triangle[0] : triangle[2]) : (d1 >= d2 ? triangle[1] : triangle[2]);
        }
    }
    return Eigen::Vector3d::Zero();
}

namespace {

using Vec = Eigen::Vector3d;

// The simplex of GJK: up to four points of the Minkowski difference A − B, newest last.
struct Simplex {
    Vec p[4];
    int n = 0;
};

// Closest point to the origin on a segment / triangle / tetrahedron, reducing the simplex to the
// smallest feature that contains it (Ericson, Real-Time Collision Detection, 5.1.2, 5.1.5, 5.1.6).
Vec closestOnSegment(Simplex& s) {
    const Vec& a = s.p[0];
    const Vec& b = s.p[1];
    const Vec ab = b - a;
    const double denom = ab.squaredNorm();
    const double t = denom > 0 ? std::clamp(-a.dot(ab) / denom, 0.0, 1.0) : 0.0;
    if (t <= 0.0) {
        s.n = 1;
        return a;
    }
    if (t >= 1.0) {
        s.p[0] = b;
        s.n = 1;
        return b;
    }
    return a + ab * t;
}

Vec closestOnTriangle(const Vec& a, const Vec& b, const Vec& c, Vec out[3], int& count) {
    const Vec ab = b - a, ac = c - a, ap = -a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) {
        out[0] = a;
        count = 1;
        return a;
    }
    const Vec bp = -b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) {
        out[0] = b;
        count = 1;
        return b;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        out[0] = a;
        out[1] = b;
        count = 2;
        return a + ab * v;
    }
    const Vec cp = -c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) {
        out[0] = c;
        count = 1;
        return c;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        out[0] = a;
        out[1] = c;
        count = 2;
        return a + ac * w;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        out[0] = b;
        out[1] = c;
        count = 2;
        return b + (c - b) * w;
    }
    const double denom = 1.0 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    out[0] = a;
    out[1] = b;
    out[2] = c;
    count = 3;
    return a + ab * v + ac * w;
}

// Whether the origin and point d lie on opposite sides of the plane through a, b, c.
bool originOutsidePlane(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
    const Vec n = (b - a).cross(c - a);
    const double signO = (-a).dot(n), signD = (d - a).dot(n);
    return signO * signD < 0;
}

// Returns false when the origin is inside the tetrahedron (the cores intersect).
bool closestOnTetrahedron(Simplex& s, Vec& closest) {
    const Vec &a = s.p[0], &b = s.p[1], &c = s.p[2], &d = s.p[3];
    double best = INFINITY;
    Vec bestPts[3];
    int bestCount = 0;
    bool outside = false;
    const Vec* faces[4][4] = {{&a, &b, &c, &d}, {&a, &c, &d, &b}, {&a, &d, &b, &c}, {&b, &d, &c, &a}};
    for (const auto& f : faces) {
        if (!originOutsidePlane(*f[0], *f[1], *f[2], *f[3])) continue;
        outside = true;
        Vec pts[3];
        int count = 0;
        const Vec q = closestOnTriangle(*f[0], *f[1], *f[2], pts, count);
        const double dist = q.squaredNorm();
        if (dist < best) {
            best = dist;
            closest = q;
            bestCount = count;
            for (int i = 0; i < count; ++i) bestPts[i] = pts[i];
        }
    }
    if (!outside) return false;
    for (int i = 0; i < bestCount; ++i) s.p[i] = bestPts[i];
    s.n = bestCount;
    return true;
}

}  // namespace

// Distance between segments p1-q1 and p2-q2 (points when an end equals the other), in closed form
// (Ericson, Real-Time Collision Detection, 5.1.9).
double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                       const Eigen::Vector3d& q2) {
    const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    constexpr double kTiny = 1e-18;
    double s = 0.0, t = 0.0;
    if (a <= kTiny && e <= kTiny) return r.norm();
    if (a <= kTiny) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= kTiny) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

double coreDistance(const PlacedCore& a, const PlacedCore& b, double threshold) {
    constexpr double kGap = 1e-7;  // stop once the distance is bracketed this tightly
    constexpr int kMaxIterations = 128;
    Vec v = a.centre() - b.centre();
    if (v.squaredNorm() < 1e-24) v = Vec::UnitX();
    Simplex s;
    double upper = INFINITY;
    for (int it = 0; it < kMaxIterations; ++it) {
        const Vec w = a.support(-v) - b.support(v);
        const double vv = v.squaredNorm();
        const double vn = std::sqrt(vv);
        const double lower = v.dot(w) / vn;  // distance >= lower (separating plane)
        if (s.n > 0) upper = vn;
        if (threshold >= 0 && lower > threshold) return lower;
        if (s.n > 0 && upper - lower <= kGap) return upper;
        // Points already in the simplex mean no progress: v is as close as it gets.
        bool duplicate = false;
        for (int i = 0; i < s.n; ++i) duplicate |= (s.p[i] - w).squaredNorm() < 1e-24;
        if (duplicate) return s.n > 0 ? upper : std::max(lower, 0.0);
        s.p[s.n++] = w;
        Vec closest;
        switch (s.n) {
            case 1: closest = s.p[0]; break;
            case 2: closest = closestOnSegment(s); break;
            case 3: {
                Vec pts[3];
                int count = 0;
                closest = closestOnTriangle(s.p[0], s.p[1], s.p[2], pts, count);
                for (int i = 0; i < count; ++i) s.p[i] = pts[i];
                s.n = count;
                break;
            }
            default:
                if (!closestOnTetrahedron(s, closest)) return 0.0;
                break;
        }
        const double cn = closest.norm();
        if (cn < 1e-12) return 0.0;  // the origin is on the simplex: the cores touch or intersect
        if (threshold >= 0 && cn < threshold) return cn;
        v = closest;
    }
    return v.norm();
}

bool coresPenetrate(const PlacedCore& a, const PlacedCore& b, double tolerance) {
    const double threshold = a.core->rounding + b.core->rounding - tolerance;
    if (threshold <= 0) return false;  // (both cores unrounded: not a case the world builds)
    return coreDistance(a, b, threshold) < threshold;
}

}  // namespace hbf::collision
