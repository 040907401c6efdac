#pragma once

#include "geometry/Pose.h"
#include "geometry/Shape.h"

#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include <string>

namespace hbf::gui {

// Builders for the parts of the 3D view. World units are metres, z up (docs/scene-format.md).
osg::ref_ptr<osg::Node> makeGrid(float halfExtent, float spacing, const osg::Vec4& colour);
osg::ref_ptr<osg::Node> makeAxes(float length);
osg::ref_ptr<osg::Node> makeBox(const osg::Vec3& centre, const osg::Vec3& size, const osg::Vec4& colour);
// A table (top and four legs) whose top surface is at height topZ, centred on (cx, cy).
osg::ref_ptr<osg::Group> makeTable(float cx, float cy, float length, float width, float topZ);

// One core shape (box, cylinder, sphere, capsule or triangle mesh) drawn in the given colour,
// without a transform. A colour with alpha < 1 is drawn translucent (blended, depth writes off,
// in the transparent bin) — that is how regions are shown.
osg::ref_ptr<osg::Node> makeShape(const geometry::Shape& shape, const osg::Vec4& colour);
// The shape placed at `pose` (body to world).
osg::ref_ptr<osg::MatrixTransform> makePlacedShape(const geometry::Shape& shape,
                                                   const geometry::Pose& pose,
                                                   const osg::Vec4& colour);
osg::Matrixd toOsg(const geometry::Pose& pose);
void makeTranslucent(osg::Node* node);

// A goal marker: a vertical arrow pointing down at `target` with a ring around its foot.
osg::ref_ptr<osg::Node> makeGoalMarker(const osg::Vec3& target, float size, const osg::Vec4& colour);

// Picking: a node tagged with an entity id is what a click on any of its drawables selects.
// The innermost tagged node on the picked path wins.
void tagEntity(osg::Node* node, const std::string& entityId);
std::string entityOf(const osg::Node* node);  // "" when untagged
std::string entityOf(const osg::NodePath& path);

}  // namespace hbf::gui
