#include "SceneGraph.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/Shape>
#include <osg/ShapeDrawable>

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

}  // namespace hbf::gui
