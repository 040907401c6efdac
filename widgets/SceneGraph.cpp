#include "SceneGraph.h"

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/Shape>
#include <osg/ShapeDrawable>
#include <osgUtil/SmoothingVisitor>

#include <cmath>

namespace hbf::gui {

osg::ref_ptr<osg::Node> makeGrid(float halfExtent, float spacing, const osg::Vec4& colour) {
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    const int n = static_cast<int>(halfExtent / spacing);
    for (int i = -n; i <= n; ++i) {
        const float t = static_cast<float>(i) * spacing;
        vertices->push_back({t, -halfExtent, 0.f});
        vertices->push_back({t, halfExtent, 0.f});
        vertices->push_back({-halfExtent, t, 0.f});
        vertices->push_back({halfExtent, t, 0.f});
    }
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(vertices);
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
    colours->push_back(colour);
    geometry->setColorArray(colours, osg::Array::BIND_OVERALL);
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices->size())));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry);
    geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    return geode;
}

osg::ref_ptr<osg::Node> makeAxes(float length) {
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
    const osg::Vec3 dirs[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const osg::Vec4 cols[3] = {{0.9f, 0.2f, 0.2f, 1}, {0.2f, 0.8f, 0.2f, 1}, {0.2f, 0.4f, 0.95f, 1}};
    for (int i = 0; i < 3; ++i) {
        vertices->push_back({0, 0, 0.001f});
        vertices->push_back(dirs[i] * length + osg::Vec3(0, 0, 0.001f));
        colours->push_back(cols[i]);
        colours->push_back(cols[i]);
    }
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(vertices);
    geometry->setColorArray(colours, osg::Array::BIND_PER_VERTEX);
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 6));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry);
    auto* state = geode->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setAttributeAndModes(new osg::LineWidth(3.f));
    return geode;
}

osg::ref_ptr<osg::Node> makeBox(const osg::Vec3& centre, const osg::Vec3& size, const osg::Vec4& colour) {
    osg::ref_ptr<osg::ShapeDrawable> drawable =
        new osg::ShapeDrawable(new osg::Box(centre, size.x(), size.y(), size.z()));
    drawable->setColor(colour);
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(drawable);
    return geode;
}

osg::ref_ptr<osg::Group> makeTable(float cx, float cy, float length, float width, float topZ) {
    const osg::Vec4 wood(0.62f, 0.45f, 0.30f, 1.f);
    const float thickness = 0.04f;
    const float leg = 0.05f;
    osg::ref_ptr<osg::Group> table = new osg::Group;
    table->setName("table");
    table->addChild(makeBox({cx, cy, topZ - thickness / 2}, {length, width, thickness}, wood));
    const float legHeight = topZ - thickness;
    for (int sx : {-1, 1}) {
        for (int sy : {-1, 1}) {
            const osg::Vec3 c(cx + sx * (length / 2 - leg), cy + sy * (width / 2 - leg), legHeight / 2);
            table->addChild(makeBox(c, {leg, leg, legHeight}, wood * 0.8f));
        }
    }
    return table;
}

namespace {
const char* const kEntityKey = "hbf.entity";

osg::ref_ptr<osg::Drawable> meshDrawable(const geometry::TriangleMesh& mesh) {
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    vertices->reserve(mesh.triangles.size() * 3);
    // Unshared vertices give flat facets after smoothing, which reads better for CAD-like meshes.
    for (const auto& t : mesh.triangles) {
        for (std::uint32_t i : t) {
            const Eigen::Vector3d& v = mesh.vertices[i];
            vertices->push_back(osg::Vec3(float(v.x()), float(v.y()), float(v.z())));
        }
    }
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(vertices);
    geometry->addPrimitiveSet(
        new osg::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices->size())));
    osgUtil::SmoothingVisitor::smooth(*geometry, osg::PI / 6);
    return geometry;
}
}  // namespace

osg::Matrixd toOsg(const geometry::Pose& pose) {
    // Eigen is column-major with column vectors; OSG uses row vectors, i.e. the transpose.
    const Eigen::Matrix4d m = pose.matrix();
    osg::Matrixd out;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) out(c, r) = m(r, c);
    }
    return out;
}

void makeTranslucent(osg::Node* node) {
    osg::StateSet* state = node->getOrCreateStateSet();
    state->setMode(GL_BLEND, osg::StateAttribute::ON);
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
    state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
}

osg::ref_ptr<osg::Node> makeShape(const geometry::Shape& shape, const osg::Vec4& colour) {
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    osg::ref_ptr<osg::TessellationHints> hints = new osg::TessellationHints;
    hints->setDetailRatio(0.6f);
    const float r = static_cast<float>(shape.radius);
    const float len = static_cast<float>(shape.length);
    osg::ref_ptr<osg::ShapeDrawable> drawable;
    switch (shape.kind) {
        case geometry::ShapeKind::Box:
            drawable = new osg::ShapeDrawable(
                new osg::Box(osg::Vec3(), float(shape.size.x()), float(shape.size.y()),
                             float(shape.size.z())),
                hints);
            break;
        case geometry::ShapeKind::Cylinder:
            drawable = new osg::ShapeDrawable(new osg::Cylinder(osg::Vec3(), r, len), hints);
            break;
        case geometry::ShapeKind::Sphere:
            drawable = new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(), r), hints);
            break;
        case geometry::ShapeKind::Capsule:
            // osg::Capsule's height is the cylindrical part, like core's `length`.
            drawable = new osg::ShapeDrawable(new osg::Capsule(osg::Vec3(), r, len), hints);
            break;
        case geometry::ShapeKind::Mesh:
            if (shape.mesh && !shape.mesh->triangles.empty()) {
                osg::ref_ptr<osg::Drawable> mesh = meshDrawable(*shape.mesh);
                auto* geometry = static_cast<osg::Geometry*>(mesh.get());
                osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
                colours->push_back(colour);
                geometry->setColorArray(colours, osg::Array::BIND_OVERALL);
                geode->addDrawable(mesh);
            }
            break;
    }
    if (drawable) {
        drawable->setColor(colour);
        geode->addDrawable(drawable);
    }
    if (colour.a() < 0.999f) makeTranslucent(geode);
    return geode;
}

osg::ref_ptr<osg::MatrixTransform> makePlacedShape(const geometry::Shape& shape,
                                                   const geometry::Pose& pose,
                                                   const osg::Vec4& colour) {
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(toOsg(pose));
    transform->addChild(makeShape(shape, colour));
    return transform;
}

osg::ref_ptr<osg::Node> makeGoalMarker(const osg::Vec3& target, float size, const osg::Vec4& colour) {
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    // An osg::Cone's tip is 3/4 of its height above its centre: turned over, the tip sits just
    // above the target.
    osg::ref_ptr<osg::Cone> shape =
        new osg::Cone(target + osg::Vec3(0, 0, size * 0.85f), size * 0.35f, size);
    shape->setRotation(osg::Quat(osg::PI, osg::Vec3(1, 0, 0)));
    osg::ref_ptr<osg::ShapeDrawable> cone = new osg::ShapeDrawable(shape);
    cone->setColor(colour);
    geode->addDrawable(cone);
    osg::ref_ptr<osg::Vec3Array> ring = new osg::Vec3Array;
    constexpr int kSegments = 40;
    for (int i = 0; i < kSegments; ++i) {
        const double a = 2.0 * osg::PI * i / kSegments;
        ring->push_back(target + osg::Vec3(float(std::cos(a)) * size * 0.6f,
                                           float(std::sin(a)) * size * 0.6f, 0.002f));
    }
    osg::ref_ptr<osg::Geometry> lines = new osg::Geometry;
    lines->setVertexArray(ring);
    osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
    colours->push_back(colour);
    lines->setColorArray(colours, osg::Array::BIND_OVERALL);
    lines->addPrimitiveSet(new osg::DrawArrays(GL_LINE_LOOP, 0, kSegments));
    lines->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    lines->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(2.f));
    geode->addDrawable(lines);
    return geode;
}

void tagEntity(osg::Node* node, const std::string& entityId) {
    node->setUserValue(kEntityKey, entityId);
}

std::string entityOf(const osg::Node* node) {
    std::string id;
    if (node) node->getUserValue(kEntityKey, id);
    return id;
}

std::string entityOf(const osg::NodePath& path) {
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
        std::string id = entityOf(*it);
        if (!id.empty()) return id;
    }
    return {};
}

}  // namespace hbf::gui
