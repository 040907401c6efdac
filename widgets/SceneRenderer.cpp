#include "SceneRenderer.h"

#include "EntityId.h"
#include "SceneGraph.h"

#include <osg/Geode>
#include <osg/ShapeDrawable>

namespace hbf::gui {

namespace {

osg::Vec4 toOsg(const scene::Color& c) {
    return osg::Vec4(float(c.r), float(c.g), float(c.b), float(c.a));
}

void tag(osg::Node* node, const QString& entity) { tagEntity(node, entity.toStdString()); }

// A table fixture is a box standing for its top; when it floats above the floor, draw four legs
// under it (part of the same entity) so that it reads as a table.
void addTableLegs(osg::Group* group, const scene::Scene& s, const scene::Fixture& f) {
    if (f.shape.shape.kind != geometry::ShapeKind::Box) return;
    const Eigen::AlignedBox3d box = f.shape.shape.worldBounds(f.pose.isometry());
    const double bottom = box.min().z();
    if (bottom < 0.05) return;
    const double leg = 0.05;
    const osg::Vec4 colour = toOsg(f.color) * 0.8f;
    for (int sx : {-1, 1}) {
        for (int sy : {-1, 1}) {
            const osg::Vec3 c(float(box.center().x() + sx * (box.sizes().x() / 2 - leg)),
                              float(box.center().y() + sy * (box.sizes().y() / 2 - leg)),
                              float(bottom / 2));
            group->addChild(makeBox(c, {float(leg), float(leg), float(bottom)},
                                    osg::Vec4(colour.r(), colour.g(), colour.b(), 1.f)));
        }
    }
    (void)s;
}

}  // namespace

SceneRenderer::SceneRenderer() = default;
SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::loadRobot(const scene::RobotSpec& spec) {
    const std::string key = spec.model.empty() ? "urdf:" + spec.urdfFile.string() : spec.model;
    if (key == robotKey_ && (robot_ || !robotError_.empty())) return;
    robotKey_ = key;
    robot_.reset();
    robotError_.clear();
    try {
        robot_ = std::make_unique<robot::RobotModel>(
            spec.model.empty() ? robot::RobotModel::fromUrdfFile(spec.urdfFile)
                               : robot::RobotModel::builtin(spec.model));
    } catch (const std::exception& e) {
        robotError_ = e.what();
    }
}

osg::ref_ptr<osg::Group> SceneRenderer::build(const scene::Scene& s) {
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("scene");
    for (const auto& f : s.fixtures) {
        osg::ref_ptr<osg::Group> group = new osg::Group;
        group->addChild(makePlacedShape(f.shape.shape, f.pose.isometry(), toOsg(f.color)));
        if (f.role == scene::FixtureRole::Table) addTableLegs(group, s, f);
        tag(group, EntityId::fixture(f.id));
        root->addChild(group);
    }
    for (const auto& o : s.objects) {
        osg::ref_ptr<osg::MatrixTransform> node =
            makePlacedShape(o.shape.shape, o.pose.isometry(), toOsg(o.color));
        tag(node, EntityId::object(o.id));
        root->addChild(node);
    }
    for (const auto& r : s.regions) {
        const Eigen::AlignedBox3d box = s.regionBox(r);
        Eigen::Vector3d size = box.sizes();
        Eigen::Vector3d centre = box.center();
        if (r.kind == scene::Region::Kind::Area) {
            // A thin coloured patch lying on the surface (the region's volume above it is implied).
            size.z() = 0.004;
            centre.z() = box.min().z() + 0.002 + 0.0005;
        }
        scene::Color c = r.color;
        if (c.a >= 0.999) c.a = 0.5;  // regions are always seen through
        osg::ref_ptr<osg::MatrixTransform> node = makePlacedShape(
            geometry::Shape::box(size.x(), size.y(), size.z()),
            geometry::makePose(centre.x(), centre.y(), centre.z()), toOsg(c));
        tag(node, EntityId::region(r.id));
        root->addChild(node);
    }
    for (std::size_t i = 0; i < s.goal.size(); ++i) {
        const scene::GoalConstraint& g = s.goal[i];
        osg::Vec4 colour(1.f, 0.8f, 0.1f, 1.f);
        std::optional<Eigen::Vector3d> at;
        auto topOf = [&](const std::string& id) -> std::optional<Eigen::Vector3d> {
            if (const auto* o = s.findObject(id)) {
                const auto b = o->shape.shape.worldBounds(o->pose.isometry());
                return Eigen::Vector3d(b.center().x(), b.center().y(), b.max().z() + 0.02);
            }
            if (const auto* f = s.findFixture(id)) {
                const auto b = f->shape.shape.worldBounds(f->pose.isometry());
                return Eigen::Vector3d(b.center().x(), b.center().y(), b.max().z() + 0.02);
            }
            return std::nullopt;
        };
        // A goal about an object that no longer exists has no marker (the Goals dock flags it).
        const bool aboutObject = g.type == scene::GoalConstraint::Type::InRegion ||
                                 g.type == scene::GoalConstraint::Type::On;
        if (aboutObject && s.findObject(g.object) == nullptr) continue;
        switch (g.type) {
            case scene::GoalConstraint::Type::InRegion:
                if (const auto* r = s.findRegion(g.region)) {
                    const auto b = s.regionBox(*r);
                    at = Eigen::Vector3d(b.center().x(), b.center().y(), b.min().z());
                    colour = toOsg(r->color);
                    colour.a() = 1.f;
                }
                break;
            case scene::GoalConstraint::Type::On: at = topOf(g.base); break;
            case scene::GoalConstraint::Type::Holding:
            case scene::GoalConstraint::Type::Cleaned:
            case scene::GoalConstraint::Type::Cooked: at = topOf(g.object); break;
            default: break;
        }
        if (!at) continue;  // a goal whose subject is gone, or one about the robot
        osg::ref_ptr<osg::Node> marker =
            makeGoalMarker(osg::Vec3(float(at->x()), float(at->y()), float(at->z())), 0.06f, colour);
        tag(marker, EntityId::goal(static_cast<int>(i)));
        root->addChild(marker);
    }
    loadRobot(s.robot);
    if (robot_) {
        auto node = std::make_unique<RobotNode>(*robot_, osg::Vec4(0.78f, 0.80f, 0.84f, 1.f));
        Eigen::VectorXd q = robot_->middleConfiguration();
        if (static_cast<int>(s.robot.initial.size()) == robot_->dof()) {
            q = Eigen::Map<const Eigen::VectorXd>(s.robot.initial.data(), robot_->dof());
        }
        node->setConfiguration(q, s.robot.base.isometry());
        tag(node->node(), EntityId::robot());
        root->addChild(node->node());
    }
    return root;
}

}  // namespace hbf::gui
