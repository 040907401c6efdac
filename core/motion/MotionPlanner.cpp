#include "motion/MotionPlanner.h"

#include "util/Random.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace hbf::motion {

const char* toString(MotionStatus status) {
    switch (status) {
        case MotionStatus::Solved:
            return "solved";
        case MotionStatus::InvalidStart:
            return "invalid start";
        case MotionStatus::InvalidGoal:
            return "invalid goal";
        case MotionStatus::Timeout:
            return "timeout";
        case MotionStatus::Cancelled:
            return "cancelled";
    }
    return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

void silenceOmpl() {
    static std::once_flag once;
    std::call_once(once, [] {
        ompl::msg::noOutputHandler();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    });
}

// Uniform samples drawn from an hbf::Rng instead of OMPL's process-global-seeded generator, so a
// query is reproducible from its seed. RRT-Connect draws nothing else at random.
class RngStateSampler : public ob::StateSampler {
  public:
    RngStateSampler(const ob::StateSpace* space, Rng* engine)
        : ob::StateSampler(space),
          engine_(engine),
          bounds_(space->as<ob::RealVectorStateSpace>()->getBounds()) {}

    void sampleUniform(ob::State* state) override {
        double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        for (std::size_t i = 0; i < bounds_.low.size(); ++i)
            v[i] = engine_->uniform(bounds_.low[i], bounds_.high[i]);
    }
    void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
        double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        const double* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
        for (std::size_t i = 0; i < bounds_.low.size(); ++i)
            v[i] = engine_->uniform(std::max(bounds_.low[i], c[i] - distance),
                                    std::min(bounds_.high[i], c[i] + distance));
    }
    void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
        double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        const double* c = mean->as<ob::RealVectorStateSpace::StateType>()->values;
        for (std::size_t i = 0; i < bounds_.low.size(); ++i)
            v[i] = std::clamp(c[i] + stdDev * engine_->normal(), bounds_.low[i], bounds_.high[i]);
    }

  private:
    Rng* engine_;
    ob::RealVectorBounds bounds_;
};

// Fixtures and self-collision only: the movable objects are the swept volume's business.
class FixtureValidityChecker : public ob::StateValidityChecker {
  public:
    FixtureValidityChecker(const ob::SpaceInformationPtr& si,
                           const collision::CollisionWorld& world,
                           const std::optional<collision::Attachment>& held, std::int64_t* checks)
        : ob::StateValidityChecker(si),
          world_(world),
          held_(held),
          checks_(checks),
          q_(world.robot().dof()) {}

    bool isValid(const ob::State* state) const override {
        const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        for (Eigen::Index i = 0; i < q_.size(); ++i) q_[i] = v[i];
        ++*checks_;
        return !world_.robotCollidesWithFixtures(q_, held_);
    }

  private:
    const collision::CollisionWorld& world_;
    const std::optional<collision::Attachment>& held_;
    std::int64_t* checks_;
    mutable Eigen::VectorXd q_;
};

// RRT-Connect's tree edges: every sample at the search resolution after the edge's first state
// (the samples OMPL's DiscreteMotionValidator tests: ceil(distance / resolution) steps), through
// CollisionWorld::checkSegmentSamples, which skips the samples its clearance bound proves free.
class SegmentMotionValidator : public ob::MotionValidator {
  public:
    SegmentMotionValidator(const ob::SpaceInformationPtr& si,
                           const collision::CollisionWorld& world,
                           const std::optional<collision::Attachment>& held, double resolution,
                           std::int64_t* checks)
        : ob::MotionValidator(si),
          world_(world),
          held_(held),
          resolution_(resolution),
          checks_(checks),
          a_(world.robot().dof()),
          b_(world.robot().dof()) {}

    bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
        const collision::SegmentCheck r = check(s1, s2);
        (r.free ? valid_ : invalid_)++;
        return r.free;
    }

    bool checkMotion(const ob::State* s1, const ob::State* s2,
                     std::pair<ob::State*, double>& lastValid) const override {
        const collision::SegmentCheck r = check(s1, s2);
        if (r.free) {
            ++valid_;
            return true;
        }
        ++invalid_;
        // Every sample before the first hit is free.
        const int steps = std::max(1, int(std::ceil((b_ - a_).norm() / resolution_)));
        lastValid.second = double(r.hitSample - 1) / steps;
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }

  private:
    collision::SegmentCheck check(const ob::State* s1, const ob::State* s2) const {
        const double* v1 = s1->as<ob::RealVectorStateSpace::StateType>()->values;
        const double* v2 = s2->as<ob::RealVectorStateSpace::StateType>()->values;
        for (Eigen::Index i = 0; i < a_.size(); ++i) {
            a_[i] = v1[i];
            b_[i] = v2[i];
        }
        const collision::SegmentCheck r = world_.checkSegmentSamples(
            a_, b_, held_, {}, resolution_, true, 1, std::numeric_limits<int>::max());
        *checks_ += r.tested;
        return r;
    }

    const collision::CollisionWorld& world_;
    const std::optional<collision::Attachment>& held_;
    double resolution_;
    std::int64_t* checks_;
    mutable Eigen::VectorXd a_, b_;
};

// The planner's own segment checks (shortcutting), counting checks and polling the stop condition.
struct SegmentChecker {
    const collision::CollisionWorld& world;
    const std::optional<collision::Attachment>& held;
    double resolution;
    std::int64_t& checks;

    // Interior points only: both endpoints are known valid.
    // Every interior sample at `resolution`, skipping those a clearance bound proves free
    // (CollisionWorld::checkSegment); each tested sample counts as a check.
    bool interiorValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
        const collision::SegmentCheck r =
            world.checkSegment(a, b, held, {}, resolution, true, true);
        checks += r.tested;
        return r.free;
    }
};

// Greedy vertex reduction: from each kept waypoint, jump to the farthest later waypoint reachable
// in a straight line. Deterministic, and it removes most of RRT-Connect's detours by itself.
std::vector<Eigen::VectorXd> reduceVertices(const std::vector<Eigen::VectorXd>& path,
                                            const SegmentChecker& check,
                                            const std::function<bool()>& stop) {
    if (path.size() < 3) return path;
    std::vector<Eigen::VectorXd> out{path.front()};
    std::size_t i = 0;
    while (i + 1 < path.size()) {
        std::size_t next = i + 1;
        for (std::size_t j = path.size() - 1; j > i + 1; --j) {
            if (stop()) break;
            if (check.interiorValid(path[i], path[j])) {
                next = j;
                break;
            }
        }
        out.push_back(path[next]);
        i = next;
    }
    return out;
}

// Random shortcuts between two points on different segments (OMPL's PathSimplifier does the same
// but draws from its own generator, seeded from the process-global seed).
std::vector<Eigen::VectorXd> shortcut(std::vector<Eigen::VectorXd> path,
                                      const SegmentChecker& check, Rng& rng, int attempts,
                                      const std::function<bool()>& stop) {
    for (int attempt = 0; attempt < attempts && path.size() >= 3; ++attempt) {
        if (stop()) break;
        std::vector<double> cumulative{0.0};
        for (std::size_t i = 1; i < path.size(); ++i)
            cumulative.push_back(cumulative.back() + (path[i] - path[i - 1]).norm());
        const double total = cumulative.back();
        if (total <= 0.0) break;
        double s1 = rng.uniform(0.0, total), s2 = rng.uniform(0.0, total);
        if (s1 > s2) std::swap(s1, s2);
        const auto seg = [&](double s) {
            const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
            return std::min<std::size_t>(std::size_t(it - cumulative.begin()),
                                         path.size() - 1);  // end index
        };
        const std::size_t e1 = seg(s1), e2 = seg(s2);  // s1 on segment (e1-1, e1), s2 on (e2-1, e2)
        if (e1 >= e2) continue;                        // same segment: nothing to gain
        const auto point = [&](double s, std::size_t e) {
            const double len = cumulative[e] - cumulative[e - 1];
            const double t = len > 0.0 ? (s - cumulative[e - 1]) / len : 0.0;
            return Eigen::VectorXd(path[e - 1] + (path[e] - path[e - 1]) * t);
        };
        const Eigen::VectorXd p1 = point(s1, e1), p2 = point(s2, e2);
        const double before = (cumulative[e1] - s1) + (cumulative[e2 - 1] - cumulative[e1]) +
                              (s2 - cumulative[e2 - 1]);
        if ((p2 - p1).norm() >= before - 1e-9) continue;
        ++check.checks;
        if (check.world.robotCollidesWithFixtures(p1, check.held) ||
            check.world.robotCollidesWithFixtures(p2, check.held))
            continue;  // the interpolated points of a valid segment at a finer spacing than checked
        if (!check.interiorValid(p1, p2)) continue;
        std::vector<Eigen::VectorXd> next(path.begin(), path.begin() + std::ptrdiff_t(e1));
        next.push_back(p1);
        next.push_back(p2);
        next.insert(next.end(), path.begin() + std::ptrdiff_t(e2), path.end());
        path = std::move(next);
    }
    return path;
}

std::string describeContacts(const collision::CollisionWorld& world, const Eigen::VectorXd& q,
                             const std::optional<collision::Attachment>& held) {
    std::string text;
    for (const auto& c : world.robotContacts(q, held, {})) {
        if (c.b.kind == collision::BodyKind::Object) continue;
        if (!text.empty()) text += ", ";
        text += std::string(collision::toString(c.a.kind)) + " '" + world.bodyName(c.a) +
                "' with " + collision::toString(c.b.kind) + " '" + world.bodyName(c.b) + "'";
    }
    return text;
}

}  // namespace

MotionPlanner::MotionPlanner(const collision::CollisionWorld& world, MotionOptions options)
    : world_(world), options_(options) {
    if (!world_.hasRobot())
        throw std::invalid_argument("MotionPlanner: the collision world has no robot");
    if (!(options_.resolution > 0.0))
        throw std::invalid_argument("MotionOptions.resolution must be positive, got " +
                                    std::to_string(options_.resolution));
    if (options_.checkBudget < 0)
        throw std::invalid_argument("MotionOptions.checkBudget must not be negative, got " +
                                    std::to_string(options_.checkBudget));
    if (!(options_.timeBudget >= 0.0))
        throw std::invalid_argument("MotionOptions.timeBudget must not be negative, got " +
                                    std::to_string(options_.timeBudget));
    if (options_.certifyFactor < 1)
        throw std::invalid_argument("MotionOptions.certifyFactor must be at least 1, got " +
                                    std::to_string(options_.certifyFactor));
    if (options_.range < 0.0)
        throw std::invalid_argument("MotionOptions.range must not be negative, got " +
                                    std::to_string(options_.range));
}

bool MotionPlanner::isValid(const Eigen::VectorXd& q,
                            const std::optional<collision::Attachment>& held) const {
    const auto& robot = world_.robot();
    for (Eigen::Index i = 0; i < q.size() && i < robot.dof(); ++i)
        if (q[i] < robot.lower[i] - tuning::kLimitTolerance ||
            q[i] > robot.upper[i] + tuning::kLimitTolerance)
            return false;
    return !world_.robotCollidesWithFixtures(q, held);
}

bool MotionPlanner::isSegmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                   const std::optional<collision::Attachment>& held,
                                   double resolution) const {
    if (!isValid(a, held) || !isValid(b, held)) return false;
    std::int64_t checks = 0;
    const SegmentChecker check{world_, held, resolution > 0.0 ? resolution : certifiedResolution(),
                               checks};
    return check.interiorValid(a, b);
}

bool MotionPlanner::isTrajectoryValid(const Trajectory& trajectory,
                                      const std::optional<collision::Attachment>& held,
                                      double resolution) const {
    const auto& w = trajectory.waypoints();
    if (w.empty()) return false;
    if (w.size() == 1) return isValid(w.front(), held);
    for (std::size_t i = 1; i < w.size(); ++i)
        if (!isSegmentValid(w[i - 1], w[i], held, resolution)) return false;
    return true;
}

namespace {

// One plan() call: the stop condition (cancel, check budget, time cap), the result being filled,
// and the steps of the query.
class MotionQuery {
  public:
    MotionQuery(const collision::CollisionWorld& world, const MotionOptions& options,
                const MotionRequest& request, Rng& rng, const std::function<bool()>& cancel,
                double certifiedResolution)
        : world_(world),
          options_(options),
          request_(request),
          cancel_(cancel),
          t0_(Clock::now()),
          deadline_(t0_ + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(options.timeBudget))),
          engine_(rng.fork(0x4d4f54494f4eULL)),  // "MOTION"
          dof_(world.robot().dof()),
          check_{world, request.held, certifiedResolution, result_.stats.collisionChecks} {}

    MotionResult run() {
        // Start and goal first: an invalid endpoint is reported with the bodies in the way.
        if (!endpointValid(request_.start, "start", MotionStatus::InvalidStart) ||
            !endpointValid(request_.goal, "goal", MotionStatus::InvalidGoal))
            return result_;
        // The straight segment is tried before any search (cheap, and common on an open table).
        if (check_.interiorValid(request_.start, request_.goal)) {
            result_.stats.direct = true;
            result_.stats.rawWaypoints = 2;
            result_.stats.rawLength = (request_.goal - request_.start).norm();
            result_.trajectory = Trajectory({request_.start, request_.goal});
            return finish(MotionStatus::Solved);
        }
        const ob::SpaceInformationPtr si = spaceInformation();
        while (!stop()) {
            std::vector<Eigen::VectorXd> path;
            if (!searchPath(si, path)) break;
            const auto ts = Clock::now();
            const bool certified = simplifyAndCertify(path);
            result_.stats.simplifySeconds +=
                std::chrono::duration<double>(Clock::now() - ts).count();
            if (certified && !cancelled_) {
                result_.trajectory = Trajectory(std::move(path));
                return finish(MotionStatus::Solved);
            }
        }
        if (cancelled_)
            result_.message = "cancelled";
        else if (budgetSpent())
            result_.message = "no path found within " + std::to_string(options_.checkBudget) +
                              " collision checks";
        else
            result_.message = "no path found within " + std::to_string(options_.timeBudget) + " s";
        return finish(cancelled_ ? MotionStatus::Cancelled : MotionStatus::Timeout);
    }

  private:
    bool budgetSpent() const {
        return options_.checkBudget > 0 && result_.stats.collisionChecks >= options_.checkBudget;
    }

    bool stop() {
        if (cancelled_) return true;
        if (cancel_ && cancel_()) return cancelled_ = true;
        if (budgetSpent()) return true;
        return options_.timeBudget > 0.0 && Clock::now() >= deadline_;
    }

    MotionResult finish(MotionStatus status) {
        result_.status = status;
        result_.stats.seconds = std::chrono::duration<double>(Clock::now() - t0_).count();
        return result_;
    }

    // Within the limits and free of fixtures and self-collision; otherwise the result says why.
    bool endpointValid(const Eigen::VectorXd& q, const char* which, MotionStatus bad) {
        const collision::RobotGeometry& robot = world_.robot();
        ++result_.stats.collisionChecks;
        for (int i = 0; i < dof_; ++i)
            if (q[i] < robot.lower[i] - tuning::kLimitTolerance ||
                q[i] > robot.upper[i] + tuning::kLimitTolerance) {
                result_.message = std::string(which) + " configuration: joint " +
                                  std::to_string(i) + " = " + std::to_string(q[i]) +
                                  " is outside [" + std::to_string(robot.lower[i]) + ", " +
                                  std::to_string(robot.upper[i]) + "]";
                finish(bad);
                return false;
            }
        if (world_.robotCollidesWithFixtures(q, request_.held)) {
            result_.message = std::string(which) + " configuration in collision: " +
                              describeContacts(world_, q, request_.held);
            finish(bad);
            return false;
        }
        return true;
    }

    // The joint space with the robot's limits, sampled from engine_, checked against the fixtures
    // at options_.resolution.
    ob::SpaceInformationPtr spaceInformation() {
        const collision::RobotGeometry& robot = world_.robot();
        space_ = std::make_shared<ob::RealVectorStateSpace>(unsigned(dof_));
        ob::RealVectorBounds bounds(static_cast<unsigned>(dof_));
        for (int i = 0; i < dof_; ++i) {
            bounds.setLow(unsigned(i), robot.lower[i]);
            // OMPL needs a non-empty interval; a joint locked by its limits gets a hair of room.
            bounds.setHigh(unsigned(i),
                           std::max(robot.upper[i], robot.lower[i] + tuning::kLimitTolerance));
        }
        space_->setBounds(bounds);
        space_->setStateSamplerAllocator([this](const ob::StateSpace* s) {
            return std::make_shared<RngStateSampler>(s, &engine_);
        });
        auto si = std::make_shared<ob::SpaceInformation>(space_);
        si->setStateValidityChecker(std::make_shared<FixtureValidityChecker>(
            si, world_, request_.held, &result_.stats.collisionChecks));
        // OMPL's resolution is a fraction of the space's extent; ours is a joint-space distance.
        si->setStateValidityCheckingResolution(
            std::min(1.0, options_.resolution / space_->getMaximumExtent()));
        si->setMotionValidator(std::make_shared<SegmentMotionValidator>(
            si, world_, request_.held, options_.resolution, &result_.stats.collisionChecks));
        si->setup();
        return si;
    }

    // One RRT-Connect run; false when it stopped without an exact solution.
    bool searchPath(const ob::SpaceInformationPtr& si, std::vector<Eigen::VectorXd>& path) {
        ob::ScopedState<ob::RealVectorStateSpace> start(space_), goal(space_);
        for (int i = 0; i < dof_; ++i) {
            start[unsigned(i)] = request_.start[i];
            goal[unsigned(i)] = request_.goal[i];
        }
        ++result_.stats.attempts;
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<og::RRTConnect>(si);
        // Exact linear nearest-neighbour search: GNAT, OMPL's default, picks its pivots with its
        // own generator, which could break ties differently from run to run.
        planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
        if (options_.range > 0.0) planner->setRange(options_.range);
        planner->setProblemDefinition(pdef);
        planner->setup();

        const auto tp = Clock::now();
        const ob::PlannerStatus status =
            planner->solve(ob::PlannerTerminationCondition([this] { return stop(); }));
        result_.stats.planSeconds += std::chrono::duration<double>(Clock::now() - tp).count();
        if (status != ob::PlannerStatus::EXACT_SOLUTION) return false;
        for (const ob::State* st : pdef->getSolutionPath()->as<og::PathGeometric>()->getStates()) {
            const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
            path.emplace_back(Eigen::Map<const Eigen::VectorXd>(v, dof_));
        }
        // OMPL's path starts and ends on copies of our states; keep ours exactly.
        path.front() = request_.start;
        path.back() = request_.goal;
        result_.stats.rawWaypoints = int(path.size());
        result_.stats.rawLength = Trajectory(path).length();
        return true;
    }

    // Simplifies the path, then checks every segment at the validator's density. A tree edge that
    // grazes an obstacle between its checks fails here, and the query is planned again (the
    // engine has moved on, so the next run differs).
    bool simplifyAndCertify(std::vector<Eigen::VectorXd>& path) {
        const std::function<bool()> stop = [this] { return this->stop(); };
        if (options_.simplify && path.size() > 2) {
            path = reduceVertices(path, check_, stop);
            path = shortcut(std::move(path), check_, engine_, options_.shortcutAttempts, stop);
            path = reduceVertices(path, check_, stop);
        }
        bool certified = true;
        for (std::size_t i = 1; i < path.size() && certified; ++i)
            certified = check_.interiorValid(path[i - 1], path[i]);
        return certified;
    }

    const collision::CollisionWorld& world_;
    const MotionOptions& options_;
    const MotionRequest& request_;
    const std::function<bool()>& cancel_;
    const Clock::time_point t0_;
    const Clock::time_point deadline_;
    Rng engine_;
    const int dof_;
    MotionResult result_;
    bool cancelled_ = false;
    // Shortcuts and the final certification run at the validator's density.
    const SegmentChecker check_;
    std::shared_ptr<ob::RealVectorStateSpace> space_;
};

}  // namespace

MotionResult MotionPlanner::plan(const MotionRequest& request, Rng& rng,
                                 const std::function<bool()>& cancel) const {
    silenceOmpl();
    const collision::RobotGeometry& robot = world_.robot();
    const int dof = robot.dof();
    if (request.start.size() != dof || request.goal.size() != dof)
        throw std::invalid_argument("MotionPlanner::plan: start has " +
                                    std::to_string(request.start.size()) + " and goal " +
                                    std::to_string(request.goal.size()) + " entries, robot '" +
                                    robot.name + "' has " + std::to_string(dof) + " joints");
    MotionQuery query(world_, options_, request, rng, cancel, certifiedResolution());
    return query.run();
}

}  // namespace hbf::motion
