// Built only by the layering tests: the control case. A source linked to the robot layer includes
// the robot and geometry headers it may use; this must build, so that a refusal above is the
// layering and not a broken probe.
#include "geometry/Pose.h"
#include "robot/RobotModel.h"

int hbfLayeringProbeAllowed() { return 0; }
