#include "SceneDocument.h"

#include "EntityId.h"
#include "SceneEditCommand.h"
#include "planio/ProblemFile.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneError.h"
#include "scene/SceneWriter.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace hbf::gui {

namespace {

template <typename T>
T* findIn(std::vector<T>& items, const std::string& id) {
    auto it = std::find_if(items.begin(), items.end(), [&](const T& x) { return x.id == id; });
    return it == items.end() ? nullptr : &*it;
}

// What the tree shows: when this changes, the tree is rebuilt rather than repainted.
std::vector<std::string> structureOf(const scene::Scene& s) {
    std::vector<std::string> out;
    out.push_back(s.robot.model + "|" + s.robot.urdf);
    for (const auto& f : s.fixtures) out.push_back("f:" + f.id);
    for (const auto& r : s.regions) out.push_back("r:" + r.id);
    for (const auto& o : s.objects) out.push_back("o:" + o.id);
    out.push_back("goals:" + std::to_string(s.goal.size()));
    return out;
}

scene::ScenePose* poseOf(scene::Scene& s, const EntityId& e) {
    switch (e.kind) {
        case EntityId::Kind::Robot:
            return &s.robot.base;
        case EntityId::Kind::Fixture: {
            auto* f = findIn(s.fixtures, e.id);
            return f ? &f->pose : nullptr;
        }
        case EntityId::Kind::Object: {
            auto* o = findIn(s.objects, e.id);
            return o ? &o->pose : nullptr;
        }
        default:
            return nullptr;
    }
}

scene::Color* colorOf(scene::Scene& s, const EntityId& e) {
    switch (e.kind) {
        case EntityId::Kind::Fixture: {
            auto* f = findIn(s.fixtures, e.id);
            return f ? &f->color : nullptr;
        }
        case EntityId::Kind::Region: {
            auto* r = findIn(s.regions, e.id);
            return r ? &r->color : nullptr;
        }
        case EntityId::Kind::Object: {
            auto* o = findIn(s.objects, e.id);
            return o ? &o->color : nullptr;
        }
        default:
            return nullptr;
    }
}

scene::ShapeSpec* shapeOf(scene::Scene& s, const EntityId& e) {
    if (e.kind == EntityId::Kind::Fixture) {
        auto* f = findIn(s.fixtures, e.id);
        return f ? &f->shape : nullptr;
    }
    if (e.kind == EntityId::Kind::Object) {
        auto* o = findIn(s.objects, e.id);
        return o ? &o->shape : nullptr;
    }
    return nullptr;
}

// Colours given to new objects in turn: distinct under the view's lighting.
const scene::Color kPalette[] = {{0.85, 0.2, 0.2, 1},  {0.2, 0.4, 0.9, 1}, {0.2, 0.75, 0.3, 1},
                                 {0.95, 0.75, 0.1, 1}, {0.6, 0.3, 0.8, 1}, {0.1, 0.7, 0.75, 1}};

bool goalUses(const scene::GoalConstraint& g, const std::string& id) {
    return g.object == id || g.region == id || g.base == id;
}

}  // namespace

SceneDocument::SceneDocument(scene::Scene scene, const QString& filePath, QObject* parent)
    : QObject(parent), scene_(std::move(scene)), filePath_(filePath) {
    connect(&undo_, &QUndoStack::cleanChanged, this,
            [this] { emit modifiedChanged(isModified()); });
}

SceneDocument::~SceneDocument() = default;

scene::SceneLoadOptions SceneDocument::loadOptions() {
    scene::SceneLoadOptions options = planio::problemLoadOptions();
    // Unlike the headless commands, the window opens a scene whose robot cannot be loaded: the
    // robot's own error is reported when it is drawn.
    options.robotJointCount = [](const scene::RobotSpec& spec) -> std::optional<std::size_t> {
        try {
            return scene::robotJointCount(spec);
        } catch (const std::exception&) {
            return std::nullopt;
        }
    };
    return options;
}

scene::Scene SceneDocument::readFile(const QString& path) {
    return scene::loadScene(std::filesystem::path(path.toStdString()), loadOptions());
}

scene::Scene SceneDocument::defaultScene() {
    scene::Scene s;
    s.name = "untitled";
    s.robot.model = "gripper";
    s.robot.base = scene::ScenePose::fromRpy({0, 0, 0});
    // Hand above the near edge of the table, yaw 0.
    s.robot.initial = {-0.45, 0.0, 1.0, 0.0};
    scene::Fixture table;
    table.id = "table";
    table.role = scene::FixtureRole::Table;
    table.shape.shape = geometry::Shape::box(1.2, 0.8, 0.04);
    table.pose = scene::ScenePose::fromRpy({0, 0, 0.72});
    table.color = {0.62, 0.45, 0.30, 1.0};
    s.fixtures.push_back(table);
    return s;
}

QString SceneDocument::displayName() const {
    return filePath_.isEmpty() ? tr("untitled") : QFileInfo(filePath_).fileName();
}

void SceneDocument::markRecovered() {
    recovered_ = true;
    emit modifiedChanged(true);
}

void SceneDocument::save(const QString& path) {
    // A goal naming a deleted entity would make a file the loader refuses.
    if (const QString why = goalIssues(); !why.isEmpty()) {
        throw scene::SceneError(path.toStdString(), 0, 0, "goal",
                                why.toStdString() + "; remove or fix it in the Goals dock first");
    }
    scene::saveScene(scene_, std::filesystem::path(path.toStdString()));
    scene_.baseDir = std::filesystem::path(QFileInfo(path).absolutePath().toStdString());
    const bool renamed = path != filePath_;
    filePath_ = path;
    recovered_ = false;
    undo_.setClean();
    emit modifiedChanged(isModified());
    if (renamed) emit filePathChanged(filePath_);
}

void SceneDocument::setSelection(const QString& entity) {
    const QString next = hasEntity(entity) ? entity : QString();
    if (next == selection_) return;
    selection_ = next;
    emit selectionChanged(selection_);
}

bool SceneDocument::hasEntity(const QString& entity) const {
    const EntityId e = EntityId::parse(entity);
    switch (e.kind) {
        case EntityId::Kind::Robot:
            return true;
        case EntityId::Kind::Fixture:
            return scene_.findFixture(e.id) != nullptr;
        case EntityId::Kind::Region:
            return scene_.findRegion(e.id) != nullptr;
        case EntityId::Kind::Object:
            return scene_.findObject(e.id) != nullptr;
        case EntityId::Kind::Goal:
            return e.goalIndex < static_cast<int>(scene_.goal.size());
        case EntityId::Kind::None:
            return false;
    }
    return false;
}

QStringList SceneDocument::entities() const {
    QStringList out{EntityId::robot()};
    for (const auto& f : scene_.fixtures) out << EntityId::fixture(f.id);
    for (const auto& r : scene_.regions) out << EntityId::region(r.id);
    for (const auto& o : scene_.objects) out << EntityId::object(o.id);
    return out;
}

void SceneDocument::replaceScene(const scene::Scene& scene, const QString& selection) {
    const bool structural = structureOf(scene) != structureOf(scene_);
    const QString previous = selection_;
    scene_ = scene;
    // The selection is settled before any signal, so that observers never see a stale one.
    selection_ = hasEntity(selection) ? selection : QString();
    if (structural) emit structureChanged();
    emit sceneChanged();
    if (selection_ != previous) emit selectionChanged(selection_);
}

template <typename Change>
bool SceneDocument::edit(const QString& text, Change&& change, const QString& selectionAfter,
                         const QString& mergeKey) {
    scene::Scene after = scene_;
    if (!change(after)) return false;
    if (after == scene_ && structureOf(after) == structureOf(scene_)) return false;
    undo_.push(new SceneEditCommand(this, text, scene_, std::move(after), selection_,
                                    selectionAfter, mergeKey));
    return true;
}

QString SceneDocument::uniqueId(const std::string& stem) const {
    std::set<std::string> used;
    for (const auto& f : scene_.fixtures) used.insert(f.id);
    for (const auto& r : scene_.regions) used.insert(r.id);
    for (const auto& o : scene_.objects) used.insert(o.id);
    for (int i = 1;; ++i) {
        const std::string id = stem + std::to_string(i);
        if (!used.count(id)) return QString::fromStdString(id);
    }
}

QString SceneDocument::addObject(geometry::ShapeKind kind) {
    scene::MovableObject o;
    double height = 0.1;
    switch (kind) {
        case geometry::ShapeKind::Box:
            o.shape.shape = geometry::Shape::box(0.05, 0.05, 0.1);
            break;
        case geometry::ShapeKind::Cylinder:
            o.shape.shape = geometry::Shape::cylinder(0.03, 0.1);
            break;
        case geometry::ShapeKind::Sphere:
            o.shape.shape = geometry::Shape::sphere(0.03);
            height = 0.06;
            break;
        case geometry::ShapeKind::Capsule:
            o.shape.shape = geometry::Shape::capsule(0.025, 0.05);
            break;
        case geometry::ShapeKind::Mesh:
            return {};
    }
    o.id = uniqueId(geometry::toString(kind)).toStdString();
    o.color = kPalette[scene_.objects.size() % std::size(kPalette)];
    // On the first table, at its centre; on the floor when there is none.
    double x = 0, y = 0, z = height / 2;
    for (const auto& f : scene_.fixtures) {
        if (f.role != scene::FixtureRole::Table) continue;
        const Eigen::Vector3d c = f.pose.isometry().translation();
        x = c.x();
        y = c.y();
        z = scene_.fixtureTop(f) + height / 2;
        break;
    }
    o.pose = scene::ScenePose::fromRpy({x, y, z});
    const QString entity = EntityId::object(o.id);
    const bool done = edit(
        tr("Add %1").arg(QString::fromStdString(o.id)),
        [&](scene::Scene& s) {
            s.objects.push_back(o);
            return true;
        },
        entity);
    return done ? entity : QString();
}

bool SceneDocument::removeEntity(const QString& entity) {
    const EntityId e = EntityId::parse(entity);
    if (!hasEntity(entity)) return false;
    int goalsFlagged = 0;
    const bool done = edit(
        tr("Delete %1").arg(QString::fromStdString(e.id)),
        [&](scene::Scene& s) {
            std::set<std::string> gone{e.id};
            switch (e.kind) {
                case EntityId::Kind::Fixture:
                    s.fixtures.erase(std::remove_if(s.fixtures.begin(), s.fixtures.end(),
                                                    [&](const auto& f) { return f.id == e.id; }),
                                     s.fixtures.end());
                    // A region lies on its fixture: it goes with it.
                    for (const auto& r : s.regions) {
                        if (r.kind == scene::Region::Kind::Area && r.fixture == e.id)
                            gone.insert(r.id);
                    }
                    s.regions.erase(
                        std::remove_if(s.regions.begin(), s.regions.end(),
                                       [&](const auto& r) { return gone.count(r.id) > 0; }),
                        s.regions.end());
                    for (auto& r : s.regions) {
                        if (r.fixture == e.id) r.fixture.clear();
                    }
                    break;
                case EntityId::Kind::Region:
                    s.regions.erase(std::remove_if(s.regions.begin(), s.regions.end(),
                                                   [&](const auto& r) { return r.id == e.id; }),
                                    s.regions.end());
                    break;
                case EntityId::Kind::Object:
                    s.objects.erase(std::remove_if(s.objects.begin(), s.objects.end(),
                                                   [&](const auto& o) { return o.id == e.id; }),
                                    s.objects.end());
                    break;
                case EntityId::Kind::Goal:
                    s.goal.erase(s.goal.begin() + e.goalIndex);
                    return true;
                default:
                    return false;
            }
            // Goals naming what is gone stay, flagged in the Goals dock (goalIssue): the user
            // chooses to retarget, remove or undo; the planner and the saver refuse them.
            for (const auto& g : s.goal) {
                for (const auto& id : gone) {
                    if (goalUses(g, id)) {
                        ++goalsFlagged;
                        break;
                    }
                }
            }
            return true;
        },
        {});
    if (done && goalsFlagged > 0) {
        const_cast<QUndoCommand*>(undo_.command(undo_.index() - 1))
            ->setText(tr("Delete %1 (%n goal(s) flagged)", nullptr, goalsFlagged)
                          .arg(QString::fromStdString(e.id)));
    }
    return done;
}

QString SceneDocument::duplicateEntity(const QString& entity) {
    const EntityId e = EntityId::parse(entity);
    if (!hasEntity(entity)) return {};
    const QString newId = uniqueId(e.id + "_");
    QString newEntity;
    switch (e.kind) {
        case EntityId::Kind::Object:
            newEntity = EntityId::object(newId.toStdString());
            break;
        case EntityId::Kind::Fixture:
            newEntity = EntityId::fixture(newId.toStdString());
            break;
        case EntityId::Kind::Region:
            newEntity = EntityId::region(newId.toStdString());
            break;
        default:
            return {};
    }
    const bool done = edit(
        tr("Duplicate %1").arg(QString::fromStdString(e.id)),
        [&](scene::Scene& s) {
            const std::string id = newId.toStdString();
            if (e.kind == EntityId::Kind::Object) {
                scene::MovableObject copy = *findIn(s.objects, e.id);
                copy.id = id;
                // Beside the original, one body width along x, so the copy is seen at once.
                const double dx = copy.shape.shape.localBounds().sizes().x() + 0.02;
                Eigen::Vector3d xyz = copy.pose.isometry().translation();
                xyz.x() += dx;
                copy.pose = scene::ScenePose::fromRpy(xyz, rpyOf(copy.pose.isometry()));
                s.objects.push_back(copy);
                return true;
            }
            if (e.kind == EntityId::Kind::Fixture) {
                scene::Fixture copy = *findIn(s.fixtures, e.id);
                copy.id = id;
                const double dx = copy.shape.shape.localBounds().sizes().x() + 0.05;
                Eigen::Vector3d xyz = copy.pose.isometry().translation();
                xyz.x() += dx;
                copy.pose = scene::ScenePose::fromRpy(xyz, rpyOf(copy.pose.isometry()));
                s.fixtures.push_back(copy);
                return true;
            }
            if (e.kind == EntityId::Kind::Region) {
                scene::Region copy = *findIn(s.regions, e.id);
                copy.id = id;
                const double dx = copy.max.x() - copy.min.x();
                copy.min.x() += dx;
                copy.max.x() += dx;
                s.regions.push_back(copy);
                return true;
            }
            return false;
        },
        newEntity);
    return done ? newEntity : QString();
}

bool SceneDocument::isValidId(const QString& id) {
    if (id.isEmpty() || id.size() > 64) return false;
    for (qsizetype i = 0; i < id.size(); ++i) {
        const QChar c = id[i];
        const bool alpha = (c >= QLatin1Char('a') && c <= QLatin1Char('z')) ||
                           (c >= QLatin1Char('A') && c <= QLatin1Char('Z')) ||
                           c == QLatin1Char('_');
        const bool other = (c >= QLatin1Char('0') && c <= QLatin1Char('9')) ||
                           c == QLatin1Char('-') || c == QLatin1Char('.');
        if (!(alpha || (i > 0 && other))) return false;
    }
    return true;
}

bool SceneDocument::renameEntity(const QString& entity, const QString& newId, QString* error) {
    const EntityId e = EntityId::parse(entity);
    auto fail = [&](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (!hasEntity(entity) || e.kind == EntityId::Kind::Robot || e.kind == EntityId::Kind::Goal) {
        return fail(tr("this cannot be renamed"));
    }
    if (newId == QString::fromStdString(e.id)) return false;
    if (!isValidId(newId)) {
        return fail(tr("'%1' is not a valid id (a letter or '_' first, then letters, digits, "
                       "'_', '-', '.'; at most 64 characters)")
                        .arg(newId));
    }
    const std::string id = newId.toStdString();
    if (scene_.findFixture(id) || scene_.findRegion(id) || scene_.findObject(id)) {
        return fail(tr("the id '%1' is already used").arg(newId));
    }
    QString renamed;
    switch (e.kind) {
        case EntityId::Kind::Fixture:
            renamed = EntityId::fixture(id);
            break;
        case EntityId::Kind::Region:
            renamed = EntityId::region(id);
            break;
        default:
            renamed = EntityId::object(id);
            break;
    }
    const bool wasSelected = selection_ == entity;
    return edit(
        tr("Rename %1 to %2").arg(QString::fromStdString(e.id), newId),
        [&](scene::Scene& s) {
            if (auto* f = findIn(s.fixtures, e.id)) f->id = id;
            if (auto* r = findIn(s.regions, e.id)) r->id = id;
            if (auto* o = findIn(s.objects, e.id)) o->id = id;
            // References follow the rename: goals, and regions lying on a fixture.
            for (auto& r : s.regions) {
                if (r.fixture == e.id) r.fixture = id;
            }
            for (auto& g : s.goal) {
                if (g.object == e.id) g.object = id;
                if (g.region == e.id) g.region = id;
                if (g.base == e.id) g.base = id;
            }
            return true;
        },
        wasSelected ? renamed : selection_);
}

Eigen::Vector3d SceneDocument::rpyOf(const geometry::Pose& pose) {
    const Eigen::Matrix3d r = pose.rotation();
    // R = Rz(yaw) Ry(pitch) Rx(roll); pitch in [-pi/2, pi/2].
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    double roll, yaw;
    if (std::abs(std::cos(pitch)) > 1e-9) {
        roll = std::atan2(r(2, 1), r(2, 2));
        yaw = std::atan2(r(1, 0), r(0, 0));
    } else {  // gimbal lock: put it all in yaw
        roll = 0;
        yaw = std::atan2(-r(0, 1), r(1, 1));
    }
    return {roll, pitch, yaw};
}

bool SceneDocument::setPose(const QString& entity, const Eigen::Vector3d& xyz,
                            const Eigen::Vector3d& rpy, bool merge) {
    const EntityId e = EntityId::parse(entity);
    if (!xyz.allFinite() || !rpy.allFinite()) return false;
    return edit(
        tr("Move %1").arg(e.kind == EntityId::Kind::Robot ? tr("robot")
                                                          : QString::fromStdString(e.id)),
        [&](scene::Scene& s) {
            scene::ScenePose* pose = poseOf(s, e);
            if (!pose) return false;
            const scene::ScenePose next = scene::ScenePose::fromRpy(xyz, rpy);
            if (geometry::approxEqual(pose->isometry(), next.isometry(), 1e-12, 1e-12))
                return false;
            *pose = next;
            return true;
        },
        selection_, merge ? QStringLiteral("pose:") + entity : QString());
}

Eigen::Isometry3d SceneDocument::clampToSupport(const QString& entity,
                                                const Eigen::Isometry3d& pose) const {
    const EntityId e = EntityId::parse(entity);
    if (e.kind != EntityId::Kind::Object) return pose;
    const scene::MovableObject* object = scene_.findObject(e.id);
    if (!object) return pose;
    // The support: a body whose top is at the object's bottom (within 1 cm) and whose footprint
    // holds the object's centre, as the object is now; the highest such top if several.
    const Eigen::Isometry3d now = object->pose.isometry();
    const double bottom = object->shape.shape.worldBounds(now).min().z();
    const Eigen::Vector3d centre = now.translation();
    const geometry::Shape* supportShape = nullptr;
    Eigen::Isometry3d supportPose = Eigen::Isometry3d::Identity();
    double best = -std::numeric_limits<double>::infinity();
    auto consider = [&](const geometry::Shape& shape, const Eigen::Isometry3d& at) {
        const Eigen::AlignedBox3d world = shape.worldBounds(at);
        const double top = world.max().z();
        if (std::abs(top - bottom) > 0.01 || top <= best) return;
        const Eigen::Vector3d local = at.inverse() * centre;
        const Eigen::AlignedBox3d box = shape.localBounds();
        if (local.x() < box.min().x() || local.x() > box.max().x() || local.y() < box.min().y() ||
            local.y() > box.max().y())
            return;
        best = top;
        supportShape = &shape;
        supportPose = at;
    };
    for (const scene::Fixture& f : scene_.fixtures) consider(f.shape.shape, f.pose.isometry());
    for (const scene::MovableObject& o : scene_.objects) {
        if (o.id != object->id) consider(o.shape.shape, o.pose.isometry());
    }
    if (!supportShape) return pose;
    // In the support's frame: shift the object's footprint back inside the support's bounds.
    const Eigen::Isometry3d inSupport = supportPose.inverse() * pose;
    const Eigen::AlignedBox3d footprint = object->shape.shape.worldBounds(inSupport);
    const Eigen::AlignedBox3d surface = supportShape->localBounds();
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 2; ++axis) {
        const double lo = surface.min()(axis), hi = surface.max()(axis);
        const double a = footprint.min()(axis), b = footprint.max()(axis);
        if (b - a >= hi - lo)
            shift(axis) = (lo + hi) / 2 - (a + b) / 2;
        else if (a < lo)
            shift(axis) = lo - a;
        else if (b > hi)
            shift(axis) = hi - b;
    }
    Eigen::Isometry3d clamped = pose;
    Eigen::Vector3d worldShift = supportPose.linear() * shift;
    worldShift.z() = 0;  // the drag keeps the height
    clamped.translation() += worldShift;
    return clamped;
}

bool SceneDocument::setColor(const QString& entity, const scene::Color& requested) {
    // Three decimals: every 8-bit channel value survives (1/255 > 0.001), and a saved file reads
    // 0.667, not the 0.6666666865348816 of a colour dialog's float.
    auto round3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };
    const scene::Color color{round3(requested.r), round3(requested.g), round3(requested.b),
                             round3(requested.a)};
    const EntityId e = EntityId::parse(entity);
    return edit(
        tr("Recolour %1").arg(QString::fromStdString(e.id)),
        [&](scene::Scene& s) {
            scene::Color* c = colorOf(s, e);
            if (!c || *c == color) return false;
            *c = color;
            return true;
        },
        selection_, QStringLiteral("color:") + entity);
}

bool SceneDocument::setShape(const QString& entity, const scene::ShapeSpec& shape) {
    const EntityId e = EntityId::parse(entity);
    const geometry::Shape& g = shape.shape;
    if (!g.size.allFinite() || !std::isfinite(g.radius) || !std::isfinite(g.length)) return false;
    return edit(
        tr("Resize %1").arg(QString::fromStdString(e.id)),
        [&](scene::Scene& s) {
            scene::ShapeSpec* spec = shapeOf(s, e);
            if (!spec || *spec == shape) return false;
            // A movable object keeps its bottom where it was (resting on its support stays
            // resting), as a resize in a 3D editor grows from the floor, not from the centre.
            scene::MovableObject* o =
                e.kind == EntityId::Kind::Object ? findIn(s.objects, e.id) : nullptr;
            if (o) {
                const geometry::Pose pose = o->pose.isometry();
                const double rise = spec->shape.worldBounds(pose).min().z() -
                                    shape.shape.worldBounds(pose).min().z();
                Eigen::Vector3d xyz = o->pose.xyz();
                xyz.z() += rise;
                o->pose = o->pose.form() == scene::ScenePose::Form::Rpy
                              ? scene::ScenePose::fromRpy(xyz, o->pose.rpy())
                              : scene::ScenePose::fromQuaternion(xyz, o->pose.wxyz());
            }
            *spec = shape;
            return true;
        },
        selection_, QStringLiteral("shape:") + entity);
}

bool SceneDocument::setRegionBounds(const QString& entity, const Eigen::Vector3d& min,
                                    const Eigen::Vector3d& max) {
    const EntityId e = EntityId::parse(entity);
    if (e.kind != EntityId::Kind::Region || !min.allFinite() || !max.allFinite()) return false;
    if ((max.head<2>().array() <= min.head<2>().array()).any()) return false;
    return edit(
        tr("Resize %1").arg(QString::fromStdString(e.id)),
        [&](scene::Scene& s) {
            scene::Region* r = findIn(s.regions, e.id);
            if (!r) return false;
            Eigen::Vector3d lo = min, hi = max;
            if (r->kind == scene::Region::Kind::Area)
                lo.z() = hi.z() = 0;
            else if (hi.z() <= lo.z())
                return false;
            if (r->min == lo && r->max == hi) return false;
            r->min = lo;
            r->max = hi;
            return true;
        },
        selection_, QStringLiteral("bounds:") + entity);
}

QString SceneDocument::describeGoal(const scene::GoalConstraint& g) {
    using T = scene::GoalConstraint::Type;
    const QString object = QString::fromStdString(g.object);
    switch (g.type) {
        case T::InRegion:
            return tr("%1 in region %2").arg(object, QString::fromStdString(g.region));
        case T::On:
            return tr("%1 on %2").arg(object, QString::fromStdString(g.base));
        case T::Holding:
            return tr("holding %1").arg(object);
        case T::HandEmpty:
            return tr("hand empty");
        case T::RobotAtHome:
            return tr("robot at home");
        case T::Cleaned:
            return tr("%1 cleaned").arg(object);
        case T::Cooked:
            return tr("%1 cooked").arg(object);
    }
    return {};
}

QString SceneDocument::goalIssue(int index) const {
    if (index < 0 || index >= static_cast<int>(scene_.goal.size())) return tr("no such goal");
    const scene::GoalConstraint& g = scene_.goal[static_cast<std::size_t>(index)];
    using T = scene::GoalConstraint::Type;
    const bool needsObject = g.type != T::HandEmpty && g.type != T::RobotAtHome;
    if (needsObject && !scene_.findObject(g.object)) {
        return tr("object '%1' no longer exists").arg(QString::fromStdString(g.object));
    }
    if (g.type == T::InRegion && !scene_.findRegion(g.region)) {
        return tr("region '%1' no longer exists").arg(QString::fromStdString(g.region));
    }
    if (g.type == T::On && !scene_.findObject(g.base) && !scene_.findFixture(g.base)) {
        return tr("'%1' (what it should rest on) no longer exists")
            .arg(QString::fromStdString(g.base));
    }
    return {};
}

QString SceneDocument::goalIssues() const {
    for (int i = 0; i < static_cast<int>(scene_.goal.size()); ++i) {
        const QString why = goalIssue(i);
        if (!why.isEmpty()) {
            return tr("goal %1 (%2): %3")
                .arg(i + 1)
                .arg(describeGoal(scene_.goal[static_cast<std::size_t>(i)]), why);
        }
    }
    return {};
}

bool SceneDocument::addGoal(const scene::GoalConstraint& g, QString* error) {
    auto fail = [&](const QString& why) {
        if (error) *error = why;
        return false;
    };
    using T = scene::GoalConstraint::Type;
    const bool needsObject = g.type != T::HandEmpty && g.type != T::RobotAtHome;
    if (needsObject && !scene_.findObject(g.object)) {
        return fail(g.object.empty()
                        ? tr("choose an object")
                        : tr("there is no object '%1'").arg(QString::fromStdString(g.object)));
    }
    if (g.type == T::InRegion && !scene_.findRegion(g.region)) {
        return fail(g.region.empty()
                        ? tr("choose a region (the scene has none: add one first)")
                        : tr("there is no region '%1'").arg(QString::fromStdString(g.region)));
    }
    if (g.type == T::On) {
        if (!scene_.findObject(g.base) && !scene_.findFixture(g.base)) {
            return fail(tr("choose what %1 should rest on").arg(QString::fromStdString(g.object)));
        }
        if (g.base == g.object) return fail(tr("an object cannot rest on itself"));
    }
    const auto hasRole = [&](scene::RegionRole role) {
        return std::any_of(scene_.regions.begin(), scene_.regions.end(),
                           [&](const scene::Region& r) { return r.role == role; });
    };
    if (g.type == T::Cleaned && !hasRole(scene::RegionRole::Sink)) {
        return fail(
            tr("'cleaned' needs a region with role 'sink' to clean in; the scene has none"));
    }
    if (g.type == T::Cooked && !hasRole(scene::RegionRole::Stove)) {
        return fail(tr("'cooked' needs a region with role 'stove' to cook on; the scene has none"));
    }
    if (g.type == T::RobotAtHome && !scene_.robot.home) {
        return fail(
            tr("'robot at home' needs the robot's home configuration (robot.home in the "
               "scene file); this scene has none"));
    }
    if (g.type == T::Holding && !scene_.robot.effectiveCapabilities().grasp) {
        const QString who = scene_.robot.model.empty()
                                ? tr("the robot")
                                : tr("the %1 robot").arg(QString::fromStdString(scene_.robot.model));
        return fail(tr("%1 cannot hold objects").arg(who));
    }
    for (std::size_t j = 0; j < scene_.goal.size(); ++j) {
        const scene::GoalConstraint& h = scene_.goal[j];
        if (h == g) return fail(tr("goal %1 already says that").arg(j + 1));
        const bool handClash = (h.type == T::HandEmpty && g.type == T::Holding) ||
                               (h.type == T::Holding && g.type == T::HandEmpty) ||
                               (h.type == T::Holding && g.type == T::Holding);
        if (handClash) return fail(tr("contradicts goal %1: the robot has one hand").arg(j + 1));
    }
    // Keep only the fields the goal's type uses, so equal goals compare equal.
    scene::GoalConstraint clean;
    clean.type = g.type;
    if (needsObject) clean.object = g.object;
    if (g.type == T::InRegion) clean.region = g.region;
    if (g.type == T::On) clean.base = g.base;
    const int index = static_cast<int>(scene_.goal.size());
    return edit(
        tr("Add goal: %1").arg(describeGoal(clean)),
        [&](scene::Scene& s) {
            s.goal.push_back(clean);
            return true;
        },
        EntityId::goal(index));
}

bool SceneDocument::removeGoal(int index) {
    if (index < 0 || index >= static_cast<int>(scene_.goal.size())) return false;
    const QString text =
        tr("Remove goal: %1").arg(describeGoal(scene_.goal[static_cast<std::size_t>(index)]));
    return edit(text,
                [&](scene::Scene& s) {
                    s.goal.erase(s.goal.begin() + index);
                    return true;
                },
                {});
}

}  // namespace hbf::gui
