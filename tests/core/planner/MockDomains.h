#pragma once

#include "planner/model/Problem.h"

#include <memory>
#include <string>

namespace hbf::planner::testing {

// Key and door. Variables robot ∈ {r0, r1, r2}, key ∈ {at-r1, held}, door ∈ {locked, open}.
// Actions: move(r0,r1), move(r1,r0), move(r1,r2) [needs door = open], pick-key [robot = r1,
// key = at-r1], unlock [robot = r1, key = held]. Goal robot = r2: the optimal plan is move(r0,r1),
// pick-key, unlock, move(r1,r2) (4 actions). From the initial state, by hand: h_add = 6, h_max = 4,
// H_FF = 4. With `returnHome`, the goal is {robot = r0, door = open}: optimal plan 4 actions
// (…, unlock, move(r1,r0)), but the relaxation thinks robot = r0 still holds: H_FF = 3, h_add = 4.
// Without `withKey` there is no pick-key: infeasible, and every sampler exhausts. `withEstimate`
// adds move(r0,r2) as an estimate (Action::estimate): the relaxation may use it (H_FF = 1 from the
// start), the search may not.
std::unique_ptr<Problem> keyDoorProblem(bool returnHome = false, bool withKey = true,
                                        bool withEstimate = false);

// A heuristic plateau with a never-exhausting sampler (the shape of the paper's P4, unstack then
// stack). Block A rests on B; B must be pushed (goal b = goal). push-b needs the hand empty and A
// off B (a test constraint, achieved by anything that moves A); pick-a works at r0 (the start), and
// A can only be put down at r1. H_FF = 2 at the start (pick-a, push-b: the relaxation keeps the
// hand empty) but 3 after pick-a (move, place-a, push-b): the only way forward goes uphill. The
// sampler of robot = r1 also yields, on every call, a move to r1 from a new place nobody can reach,
// so the start state never stops being worth regenerating. Plan: pick-a, move(r0,r1), place-a,
// push-b.
std::unique_ptr<Problem> plateauProblem();

// One pick feeds two preconditions (the tabletop's Pick writes holding = o and grasp = g, and
// MoveHolding / Place need both). hand ∈ {empty, A}, grasp ∈ {none, g0, g1}, a ∈ {table, held,
// goal}; pick-g0 and pick-g1 (listed in that order, so pick-g0 is the h_add best supporter of
// hand = A: the tie breaks on the first to lower the cost) and place-g1 [hand = A, grasp = g1].
// Goal a = goal. The relaxed plan is pick-g1, place-g1 (H_FF = 2): pick-g1 supports both of
// place-g1's preconditions. Each precondition taking its own best supporter counted pick-g0 too.
std::unique_ptr<Problem> twoGraspProblem();

// A continuous mock: one continuous variable `x` (the pose of an object), initially 0, and a test
// goal InRegion(x, [lo, hi]). Its sampler draws x uniformly in [0, 10) from its Rng, rejects draws
// outside the region ("outside region") and yields move-to(x) actions for the accepted ones; it
// never exhausts. With lo > 10 it never succeeds. `delayMicros` makes each draw slow and the
// sampler poll cancel between draws (as an IK or motion-planner call would).
std::unique_ptr<Problem> regionProblem(double lo, double hi, int drawsPerCall = 4,
                                       int delayMicros = 0);

}  // namespace hbf::planner::testing
