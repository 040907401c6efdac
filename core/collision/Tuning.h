#pragma once

// The numbers that tune collision checking, in one place: each with its unit and why it has its
// value. CollisionOptions takes its defaults from here.

namespace hbf::collision::tuning {

// Collision margin of every Bullet shape (m). Bullet's own default (4 cm) would round box corners
// by 4 cm; a fraction of a millimetre keeps answers at edges and corners within margin·(√3−1) of
// the true surface while leaving Bullet's algorithms a margin to work with. At most 1 mm.
inline constexpr double kMargin = 0.0003;

// Interpenetration depth below which two bodies count as touching, not colliding (m): an object
// resting on the table or on another object is free. Less than half the margin.
inline constexpr double kPenetrationTolerance = 1e-4;

// Segment checks: a pair of bodies whose proven-free stretch ends within this many samples of a
// tested sample is tested again there, while the robot is placed at that sample anyway (samples).
// A fresh clearance usually proves the pair free for longer than its old one, so fewer samples are
// tested in all; 0 tests each pair only when it is due (the most samples), and past a few samples
// the count stops falling.
inline constexpr int kSegmentRecheckHorizon = 8;

// Segment checks: a stretch between two tested samples that the clearances do not cover is bisected
// down to 1/kGrazeSubdivisions of a step (subdivisions per step), so that a body grazed between two
// samples is found; finer than the plan validator's sampling (4 per step of the certified
// resolution).
inline constexpr int kGrazeSubdivisions = 8;

}  // namespace hbf::collision::tuning
