#pragma once

#include <osg/Group>
#include <osg/Vec4>
#include <osg/ref_ptr>

namespace hbf::gui {

// Builders for the static parts of the 3D view. World units are metres, z up (DESIGN.md).
osg::ref_ptr<osg::Node> makeGrid(float halfExtent, float spacing, const osg::Vec4& colour);
osg::ref_ptr<osg::Node> makeAxes(float length);
osg::ref_ptr<osg::Node> makeBox(const osg::Vec3& centre, const osg::Vec3& size, const osg::Vec4& colour);
// A table (top and four legs) whose top surface is at height topZ, centred on (cx, cy).
osg::ref_ptr<osg::Group> makeTable(float cx, float cy, float length, float width, float topZ);

}  // namespace hbf::gui
