// Built only by the layering tests (tests/layering/CMakeLists.txt): a source of the geometry layer
// that includes a header of a layer above it. The build must refuse it.
#include "planner/model/Problem.h"

int hbfLayeringProbeRefused() { return 0; }
