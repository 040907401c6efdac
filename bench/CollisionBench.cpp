// Collision checks per second for the Panda arm against a table and 10 boxes (issue 4's target:
// at least 200 k/s per core), the same scene through Bullet's btCollisionWorld for comparison,
// and swept-volume queries. Numbers: docs/benchmarks.md, "Collision and motion".

#include "collision/CollisionWorld.h"
#include "collision/RobotGeometry.h"
#include "collision/SweptVolume.h"
#include "geometry/Shape.h"
#include "robot/RobotModel.h"
#include "util/Random.h"

#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <memory>
#include <vector>

using namespace hbf;
using collision::CollisionWorld;
using collision::RobotGeometry;
using geometry::makePose;
using geometry::Shape;

namespace {

std::shared_ptr<const robot::RobotModel> panda() {
    static auto model = std::make_shared<const robot::RobotModel>(robot::RobotModel::builtin("panda"));
    return model;
}

struct BoxSpec {
    Eigen::Vector3d size;
    geometry::Pose pose;
};

// The table (its top at z = 0, the arm's base at the origin) and 10 boxes on it, 5–15 cm, within reach.
std::vector<BoxSpec> tableScene() {
    std::vector<BoxSpec> out{{Eigen::Vector3d(1.2, 1.6, 0.04), makePose(0.45, 0, -0.02)}};
    Rng rng(42);
    while (out.size() < 11) {
        const Eigen::Vector3d size(rng.uniform(0.05, 0.15), rng.uniform(0.05, 0.15), rng.uniform(0.05, 0.15));
        const geometry::Pose pose = makePose(rng.uniform(0.3, 0.8), rng.uniform(-0.6, 0.6), size.z() / 2, rng.uniform(-3, 3));
        out.push_back({size, pose});
    }
    return out;
}

// The Panda's moving links, each reduced to the bounding box of its collision shapes: a chain of
// boxes (7 links, the hand and fingers) checked against the fixtures only (no self-collision),
// the measuring set-up.
RobotGeometry boxChain(const RobotGeometry& full) {
    RobotGeometry g = full;
    g.shapes.clear();
    g.filteredPairs.clear();
    for (int a = 0; a < full.linkCount(); ++a)
        for (int b = a + 1; b < full.linkCount(); ++b) g.filteredPairs.emplace_back(a, b);
    for (int l = 0; l < full.linkCount(); ++l) {
        if (std::find(full.staticLinks.begin(), full.staticLinks.end(), l) != full.staticLinks.end()) continue;
        Eigen::AlignedBox3d box;
        for (const auto& s : full.shapes)
            if (s.link == l) box.extend(s.shape.worldBounds(s.origin));
        if (box.isEmpty()) continue;
        g.shapes.push_back({l, Shape::box(box.sizes().x(), box.sizes().y(), box.sizes().z()), makePose(box.center(), Eigen::Quaterniond::Identity())});
    }
    return g;
}

std::vector<Eigen::VectorXd> configurations(int n) {
    Rng rng(7);
    std::vector<Eigen::VectorXd> qs;
    for (int i = 0; i < n; ++i) qs.push_back(panda()->randomConfiguration(rng));
    return qs;
}

CollisionWorld world(bool boxes, bool asObjects) {
    CollisionWorld w;
    const RobotGeometry full = RobotGeometry::fromModel(panda());
    w.setRobot(boxes ? boxChain(full) : full);
    const auto scene = tableScene();
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const Shape s = Shape::box(scene[i].size.x(), scene[i].size.y(), scene[i].size.z());
        if (i == 0 || !asObjects)
            w.addFixture(i == 0 ? "table" : "box" + std::to_string(i), s, scene[i].pose);
        else
            w.addObject("box" + std::to_string(i), s);
    }
    return w;
}

void runFixtureChecks(benchmark::State& state, bool boxes) {
    const CollisionWorld w = world(boxes, false);
    const auto qs = configurations(4096);
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        hits += w.robotCollidesWithFixtures(qs[i]);
        i = (i + 1) % qs.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["colliding_%"] = 100.0 * double(hits) / double(state.iterations());
}

}  // namespace

// Full robot check at a random configuration: forward kinematics, self-collision and fixtures.
static void BM_PandaCapsulesVsTableAnd10Boxes(benchmark::State& state) { runFixtureChecks(state, false); }
BENCHMARK(BM_PandaCapsulesVsTableAnd10Boxes);

static void BM_PandaBoxChainVsTableAnd10Boxes(benchmark::State& state) { runFixtureChecks(state, true); }
BENCHMARK(BM_PandaBoxChainVsTableAnd10Boxes);

// The 10 boxes as movable objects at given poses (the CollisionFree path of a single configuration).
static void BM_PandaCapsulesVs10MovableBoxes(benchmark::State& state) {
    const CollisionWorld w = world(false, true);
    const auto scene = tableScene();
    std::vector<collision::ObjectPlacement> placements;
    for (int o = 0; o < w.objectCount(); ++o) placements.push_back({o, scene[std::size_t(o + 1)].pose});
    const auto qs = configurations(4096);
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        hits += w.robotCollidesWithObjects(qs[i], {}, placements);
        i = (i + 1) % qs.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["colliding_%"] = 100.0 * double(hits) / double(state.iterations());
}
BENCHMARK(BM_PandaCapsulesVs10MovableBoxes);

// Baseline: the same box chain in a btCollisionWorld (btDbvtBroadphase), link transforms set from
// the same forward kinematics, one performDiscreteCollisionDetection per configuration, manifolds
// cleared after each.
static void BM_BulletWorldBoxChainVsTableAnd10Boxes(benchmark::State& state) {
    const RobotGeometry chain = boxChain(RobotGeometry::fromModel(panda()));
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher(&config);
    btDbvtBroadphase broadphase;
    btCollisionWorld bw(&dispatcher, &broadphase, &config);
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btCollisionObject>> objects;
    const auto toBt = [](const geometry::Pose& p) {
        const Eigen::Matrix3d& r = p.linear();
        return btTransform(btMatrix3x3(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)),
                                       btScalar(r(1, 1)), btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)),
                                       btScalar(r(2, 2))),
                           btVector3(btScalar(p.translation().x()), btScalar(p.translation().y()),
                                     btScalar(p.translation().z())));
    };
    const auto addBox = [&](const Eigen::Vector3d& size, const geometry::Pose& pose, int group, int mask) {
        auto s = std::make_unique<btBoxShape>(btVector3(btScalar(size.x() / 2), btScalar(size.y() / 2), btScalar(size.z() / 2)));
        s->setMargin(btScalar(0.0003));
        auto o = std::make_unique<btCollisionObject>();
        o->setCollisionShape(s.get());
        o->setWorldTransform(toBt(pose));
        bw.addCollisionObject(o.get(), group, mask);
        shapes.push_back(std::move(s));
        objects.push_back(std::move(o));
        return objects.back().get();
    };
    for (const auto& b : tableScene()) addBox(b.size, b.pose, 1, 2);  // fixtures hit only the robot
    std::vector<btCollisionObject*> links;
    for (const auto& s : chain.shapes) links.push_back(addBox(s.shape.size, s.origin, 2, 1));  // robot vs fixtures
    const auto qs = configurations(4096);
    std::vector<geometry::Pose> poses;
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        chain.linkPoses(qs[i], poses);
        for (std::size_t k = 0; k < links.size(); ++k)
            links[k]->setWorldTransform(toBt(poses[std::size_t(chain.shapes[k].link)] * chain.shapes[k].origin));
        bw.performDiscreteCollisionDetection();
        bool hit = false;
        for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
            btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
            for (int c = 0; c < manifold->getNumContacts(); ++c)
                hit |= manifold->getContactPoint(c).getDistance() < btScalar(-1e-4);
            manifold->clearManifold();
        }
        hits += hit;
        i = (i + 1) % qs.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["colliding_%"] = 100.0 * double(hits) / double(state.iterations());
}
BENCHMARK(BM_BulletWorldBoxChainVsTableAnd10Boxes);

// CollisionFree(o, τ): a box at a random pose on the table against the sweep of a 2-rad motion.
static void BM_SweptVolumeQuery(benchmark::State& state) {
    CollisionWorld w = world(false, false);
    const int box = w.addObject("query box", Shape::box(0.08, 0.08, 0.12));
    Eigen::VectorXd a(7), b(7);
    a << -0.9, 0.9, 0, -1.4, 0, 2.3, 0.785;  // hand low on the table, swinging 1.8 rad
    b << 0.9, 0.9, 0, -1.4, 0, 2.3, 0.785;
    std::vector<Eigen::VectorXd> samples;
    const int n = 360;  // 1.8 rad at the certified 0.005 rad resolution
    for (int k = 0; k <= n; ++k) samples.push_back(a + (b - a) * (double(k) / n));
    const collision::SweptVolume sweep(w, samples);
    Rng rng(3);
    std::vector<geometry::Pose> poses;
    for (int k = 0; k < 1024; ++k) poses.push_back(makePose(rng.uniform(0.2, 0.9), rng.uniform(-0.7, 0.7), 0.06, rng.uniform(-3, 3)));
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        hits += sweep.collides(box, poses[i]);
        i = (i + 1) % poses.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["colliding_%"] = 100.0 * double(hits) / double(state.iterations());
    state.counters["samples"] = sweep.sampleCount();
}
BENCHMARK(BM_SweptVolumeQuery);
