#include "geometry/ConvexHull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hbf::geometry {

namespace {

using Vec = Eigen::Vector3d;

// Plane arithmetic type. (long double was tried: it does not change results on thin slabs, whose
// residual non-convexity comes from the tolerance, not from rounding.)
using Ext = double;
using VecX = Eigen::Matrix<Ext, 3, 1>;

struct Face {
    std::array<int, 3> v{};         // counter-clockwise seen from outside
    std::array<int, 3> neighbor{};  // face across edge v[i] -> v[(i + 1) % 3]
    VecX normal = VecX::Zero();
    Ext offset = 0.0;
    std::vector<int> outside;  // points strictly above this face, the conflict list
    bool alive = true;
    int visited = -1;
};

void setPlane(Face& f, const std::vector<Vec>& p) {
    const VecX a = p[static_cast<std::size_t>(f.v[0])].cast<Ext>();
    const VecX b = p[static_cast<std::size_t>(f.v[1])].cast<Ext>();
    const VecX c = p[static_cast<std::size_t>(f.v[2])].cast<Ext>();
    // The cross product of the two edges from the vertex opposite the longest edge is the most
    // accurate of the three choices.
    const VecX ab = b - a, bc = c - b, ca = a - c;
    const Ext lab = ab.squaredNorm(), lbc = bc.squaredNorm(), lca = ca.squaredNorm();
    VecX n;
    if (lab >= lbc && lab >= lca)
        n = bc.cross(ca);  // opposite c
    else if (lbc >= lab && lbc >= lca)
        n = ca.cross(ab);  // opposite a
    else
        n = ab.cross(bc);  // opposite b
    const Ext len = n.norm();
    f.normal = len > 0 ? VecX(n / len) : VecX::Zero();
    f.offset = f.normal.dot(a);
}

double distance(const Face& f, const Vec& x) {
    return static_cast<double>(f.normal.dot(x.cast<Ext>()) - f.offset);
}

// Planar hull (Andrew's monotone chain) of points projected on the plane spanned by u, w.
std::vector<int> planarHull(const std::vector<Vec>& pts, const Vec& origin, const Vec& u,
                            const Vec& w, double eps) {
    std::vector<std::pair<Eigen::Vector2d, int>> q;
    q.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec d = pts[i] - origin;
        q.push_back({Eigen::Vector2d(d.dot(u), d.dot(w)), static_cast<int>(i)});
    }
    std::sort(q.begin(), q.end(), [](const auto& a, const auto& b) {
        return a.first.x() < b.first.x() ||
               (a.first.x() == b.first.x() && a.first.y() < b.first.y());
    });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    };
    std::vector<std::pair<Eigen::Vector2d, int>> h(2 * q.size());
    std::size_t k = 0;
    // A turn counts only when it clears eps times the edge length: collinear points are dropped.
    auto left = [&](const auto& o, const auto& a, const auto& b) {
        return cross(o.first, a.first, b.first) > eps * (a.first - o.first).norm() + 0.0;
    };
    for (std::size_t i = 0; i < q.size(); ++i) {
        while (k >= 2 && !left(h[k - 2], h[k - 1], q[i])) --k;
        h[k++] = q[i];
    }
    for (std::size_t i = q.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && !left(h[k - 2], h[k - 1], q[i - 1])) --k;
        h[k++] = q[i - 1];
    }
    std::vector<int> out;
    for (std::size_t i = 0; i + 1 < k; ++i) out.push_back(h[i].second);
    return out;
}

}  // namespace

bool ConvexHull::contains(const Eigen::Vector3d& p, double tolerance) const {
    if (dimension != 3) return false;
    for (const auto& t : mesh.triangles) {
        const Vec& a = mesh.vertices[t[0]];
        const Vec n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
        const double len = n.norm();
        if (len == 0) continue;
        if ((n / len).dot(p - a) > tolerance) return false;
    }
    return true;
}

ConvexHull computeConvexHull(const TriangleMesh& mesh) {
    return computeConvexHull(mesh.vertices);
}

ConvexHull computeConvexHull(const std::vector<Eigen::Vector3d>& input) {
    ConvexHull hull;
    std::vector<Vec> pts;
    pts.reserve(input.size());
    for (const auto& p : input) {
        if (p.allFinite()) pts.push_back(p);
    }
    if (pts.empty()) return hull;

    Vec maxAbs = Vec::Zero();
    for (const auto& p : pts) maxAbs = maxAbs.cwiseMax(p.cwiseAbs());
    // Tolerance relative to the coordinates' magnitude (as qhull does), floored for tiny inputs.
    const double eps = std::max(1e-10 * maxAbs.sum(), 1e-15);

    auto finish = [&](const std::vector<int>& keep, std::vector<std::array<std::uint32_t, 3>> tris,
                      int dim) {
        for (int i : keep) hull.mesh.vertices.push_back(pts[static_cast<std::size_t>(i)]);
        hull.mesh.triangles = std::move(tris);
        hull.dimension = dim;
        return hull;
    };

    // Initial simplex: the two extreme points farthest apart among the six axis extremes, then the
    // point farthest from their line, then the point farthest from that plane.
    std::array<int, 6> ext{};
    for (int axis = 0; axis < 3; ++axis) {
        int lo = 0, hi = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            if (pts[i][axis] < pts[static_cast<std::size_t>(lo)][axis]) lo = static_cast<int>(i);
            if (pts[i][axis] > pts[static_cast<std::size_t>(hi)][axis]) hi = static_cast<int>(i);
        }
        ext[static_cast<std::size_t>(2 * axis)] = lo;
        ext[static_cast<std::size_t>(2 * axis + 1)] = hi;
    }
    int i0 = ext[0], i1 = ext[1];
    double best = -1;
    for (int a : ext) {
        for (int b : ext) {
            const double d =
                (pts[static_cast<std::size_t>(a)] - pts[static_cast<std::size_t>(b)]).squaredNorm();
            if (d > best) {
                best = d;
                i0 = a;
                i1 = b;
            }
        }
    }
    if (std::sqrt(best) <= eps) return finish({i0}, {}, 0);
    const Vec p0 = pts[static_cast<std::size_t>(i0)];
    const Vec dir = (pts[static_cast<std::size_t>(i1)] - p0).normalized();
    int i2 = -1;
    best = eps;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec d = pts[i] - p0;
        const double dist = (d - dir * d.dot(dir)).norm();
        if (dist > best) {
            best = dist;
            i2 = static_cast<int>(i);
        }
    }
    if (i2 < 0) {
        int lo = i0, hi = i0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const double t = (pts[i] - p0).dot(dir);
            if (t < (pts[static_cast<std::size_t>(lo)] - p0).dot(dir)) lo = static_cast<int>(i);
            if (t > (pts[static_cast<std::size_t>(hi)] - p0).dot(dir)) hi = static_cast<int>(i);
        }
        return finish({lo, hi}, {}, 1);
    }
    const Vec planeN = (pts[static_cast<std::size_t>(i1)] - p0)
                           .cross(pts[static_cast<std::size_t>(i2)] - p0)
                           .normalized();
    int i3 = -1;
    best = eps;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const double dist = std::abs(planeN.dot(pts[i] - p0));
        if (dist > best) {
            best = dist;
            i3 = static_cast<int>(i);
        }
    }
    if (i3 < 0) {
        const Vec u = dir;
        const Vec w = planeN.cross(u);
        const std::vector<int> poly = planarHull(pts, p0, u, w, eps);
        std::vector<std::array<std::uint32_t, 3>> tris;
        // Both windings: a flat hull has two faces, each must face outward.
        for (std::uint32_t k = 1; k + 1 < poly.size(); ++k) {
            tris.push_back({0u, k, k + 1});
            tris.push_back({0u, k + 1, k});
        }
        return finish(poly, std::move(tris), 2);
    }

    std::vector<Face> faces;
    faces.reserve(64);
    {
        std::array<int, 4> s{i0, i1, i2, i3};
        // Orient so that (s0, s1, s2) faces away from s3.
        if (planeN.dot(pts[static_cast<std::size_t>(i3)] - p0) > 0) std::swap(s[1], s[2]);
        const std::array<std::array<int, 3>, 4> tv{
            {{s[0], s[1], s[2]}, {s[0], s[3], s[1]}, {s[1], s[3], s[2]}, {s[2], s[3], s[0]}}};
        for (const auto& t : tv) {
            Face f;
            f.v = t;
            setPlane(f, pts);
            faces.push_back(std::move(f));
        }
        // Neighbours by matching reversed edges.
        for (std::size_t a = 0; a < 4; ++a) {
            for (int e = 0; e < 3; ++e) {
                const int u = faces[a].v[static_cast<std::size_t>(e)],
                          w = faces[a].v[static_cast<std::size_t>((e + 1) % 3)];
                for (std::size_t b = 0; b < 4; ++b) {
                    if (b == a) continue;
                    for (int g = 0; g < 3; ++g) {
                        if (faces[b].v[static_cast<std::size_t>(g)] == w &&
                            faces[b].v[static_cast<std::size_t>((g + 1) % 3)] == u) {
                            faces[a].neighbor[static_cast<std::size_t>(e)] = static_cast<int>(b);
                        }
                    }
                }
            }
        }
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const int ii = static_cast<int>(i);
            if (ii == i0 || ii == i1 || ii == i2 || ii == i3) continue;
            int bestFace = -1;
            double bestDist = eps;
            for (int f = 0; f < 4; ++f) {
                const double d = distance(faces[static_cast<std::size_t>(f)], pts[i]);
                if (d > bestDist) {
                    bestDist = d;
                    bestFace = f;
                }
            }
            if (bestFace >= 0) faces[static_cast<std::size_t>(bestFace)].outside.push_back(ii);
        }
    }

    std::vector<int> work{0, 1, 2, 3};
    std::vector<int> visible, stack;
    std::vector<std::pair<int, int>> cycle;
    std::vector<std::pair<int, int>>
        horizon;  // (visible face, edge index) whose neighbour is hidden
    std::vector<int> newFaces, freeFaces;
    int pass = 0;
    while (!work.empty()) {
        const int fi = work.back();
        work.pop_back();
        if (!faces[static_cast<std::size_t>(fi)].alive ||
            faces[static_cast<std::size_t>(fi)].outside.empty())
            continue;
        const Face& seed = faces[static_cast<std::size_t>(fi)];
        int eye = seed.outside.front();
        double eyeDist = -1;
        for (int p : seed.outside) {
            const double d = distance(seed, pts[static_cast<std::size_t>(p)]);
            if (d > eyeDist) {
                eyeDist = d;
                eye = p;
            }
        }
        const Vec& e = pts[static_cast<std::size_t>(eye)];

        // Visible region by flood fill from the seed face, and its boundary (the horizon), which
        // must be one simple cycle for the new cone to close the surface. Near-coplanar faces can
        // pinch the region at a vertex; counting faces the eye lies (almost) on as visible too
        // repairs that at the cost of a dent of at most a few eps.
        auto findVisible = [&](double threshold) {
            ++pass;
            visible.clear();
            horizon.clear();
            stack.assign(1, fi);
            faces[static_cast<std::size_t>(fi)].visited = pass;
            while (!stack.empty()) {
                const int f = stack.back();
                stack.pop_back();
                visible.push_back(f);
                for (int k = 0; k < 3; ++k) {
                    const int nb =
                        faces[static_cast<std::size_t>(f)].neighbor[static_cast<std::size_t>(k)];
                    Face& n = faces[static_cast<std::size_t>(nb)];
                    if (n.visited == pass) continue;
                    if (distance(n, e) > threshold) {
                        n.visited = pass;
                        stack.push_back(nb);
                    } else {
                        horizon.emplace_back(f, k);
                    }
                }
            }
            // A face first seen from one side may have become visible from another.
            horizon.erase(
                std::remove_if(horizon.begin(), horizon.end(),
                               [&](const auto& h) {
                                   const int nb = faces[static_cast<std::size_t>(h.first)]
                                                      .neighbor[static_cast<std::size_t>(h.second)];
                                   return faces[static_cast<std::size_t>(nb)].visited == pass;
                               }),
                horizon.end());
            if (horizon.size() < 3) return false;
            cycle.clear();
            for (const auto& [f, k] : horizon) {
                const Face& vf = faces[static_cast<std::size_t>(f)];
                cycle.emplace_back(vf.v[static_cast<std::size_t>(k)],
                                   vf.v[static_cast<std::size_t>((k + 1) % 3)]);
            }
            std::vector<std::pair<int, int>> sorted = cycle;
            std::sort(sorted.begin(), sorted.end());
            for (std::size_t x = 1; x < sorted.size(); ++x) {
                if (sorted[x].first == sorted[x - 1].first) return false;  // pinched vertex
            }
            // Walk the cycle: it must visit every horizon edge once (no second loop round a hole).
            std::size_t steps = 0;
            int at = sorted.front().second;
            while (at != sorted.front().first && steps <= sorted.size()) {
                const auto it =
                    std::lower_bound(sorted.begin(), sorted.end(),
                                     std::make_pair(at, std::numeric_limits<int>::min()));
                if (it == sorted.end() || it->first != at) return false;
                at = it->second;
                ++steps;
            }
            return steps + 1 == sorted.size();
        };
        bool ok = false;
        for (const double threshold : {eps, 0.0, -eps, -4 * eps}) {
            if ((ok = findVisible(threshold))) break;
        }
        if (!ok) {
            // Give up on this point: it lies within a few eps of the current hull.
            Face& sf = faces[static_cast<std::size_t>(fi)];
            sf.outside.erase(std::find(sf.outside.begin(), sf.outside.end(), eye));
            work.push_back(fi);
            continue;
        }
        newFaces.clear();
        for (const auto& [f, k] : horizon) {
            const Face& vf = faces[static_cast<std::size_t>(f)];
            const int a = vf.v[static_cast<std::size_t>(k)],
                      b = vf.v[static_cast<std::size_t>((k + 1) % 3)];
            const int hidden = vf.neighbor[static_cast<std::size_t>(k)];
            Face nf;
            nf.v = {a, b, eye};
            nf.neighbor = {hidden, -1, -1};
            setPlane(nf, pts);
            // Dead faces are recycled: nothing refers to them any more, and a large hull would
            // otherwise spend its time growing this vector (page faults, moves).
            int idx = static_cast<int>(faces.size());
            if (!freeFaces.empty()) {
                idx = freeFaces.back();
                freeFaces.pop_back();
            }
            Face& hf = faces[static_cast<std::size_t>(hidden)];
            for (int g = 0; g < 3; ++g) {
                if (hf.v[static_cast<std::size_t>(g)] == b &&
                    hf.v[static_cast<std::size_t>((g + 1) % 3)] == a) {
                    hf.neighbor[static_cast<std::size_t>(g)] = idx;
                }
            }
            if (idx == static_cast<int>(faces.size())) {
                faces.push_back(std::move(nf));
            } else {
                Face& slot = faces[static_cast<std::size_t>(idx)];
                nf.outside.swap(slot.outside);  // keep the old list's capacity
                nf.outside.clear();
                slot = std::move(nf);
            }
            newFaces.push_back(idx);
        }
        // Stitch the cone: face (a, b, eye) meets (b, c, eye) across b -> eye, (x, a, eye) across
        // eye -> a.
        for (int nfi : newFaces) {
            Face& nf = faces[static_cast<std::size_t>(nfi)];
            for (int other : newFaces) {
                if (other == nfi) continue;
                const Face& of = faces[static_cast<std::size_t>(other)];
                if (of.v[0] == nf.v[1]) nf.neighbor[1] = other;
                if (of.v[1] == nf.v[0]) nf.neighbor[2] = other;
            }
        }
        // Reassign the orphaned conflict points.
        for (int f : visible) {
            Face& vf = faces[static_cast<std::size_t>(f)];
            vf.alive = false;
            for (int p : vf.outside) {
                if (p == eye) continue;
                for (int nfi : newFaces) {
                    Face& nf = faces[static_cast<std::size_t>(nfi)];
                    if (distance(nf, pts[static_cast<std::size_t>(p)]) > eps) {
                        nf.outside.push_back(p);
                        break;
                    }
                }
            }
            vf.outside.clear();
        }
        freeFaces.insert(freeFaces.end(), visible.begin(), visible.end());
        for (int nfi : newFaces) {
            if (!faces[static_cast<std::size_t>(nfi)].outside.empty()) work.push_back(nfi);
        }
    }

    std::vector<int> remap(pts.size(), -1);
    std::vector<int> keep;
    std::vector<std::array<std::uint32_t, 3>> tris;
    for (const Face& f : faces) {
        if (!f.alive) continue;
        std::array<std::uint32_t, 3> t{};
        for (int c = 0; c < 3; ++c) {
            int& r = remap[static_cast<std::size_t>(f.v[static_cast<std::size_t>(c)])];
            if (r < 0) {
                r = static_cast<int>(keep.size());
                keep.push_back(f.v[static_cast<std::size_t>(c)]);
            }
            t[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(r);
        }
        tris.push_back(t);
    }
    return finish(keep, std::move(tris), 3);
}

}  // namespace hbf::geometry
