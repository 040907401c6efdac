// Built only by the layering tests: a core source that includes an OpenSceneGraph header. The
// core/guard/ stub must stop it with its #error.
#include <osg/Node>

int hbfLayeringProbeOsg() { return 0; }
