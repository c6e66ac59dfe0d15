/* ptscene.h — scene stage: what the public opaque PtScene handle holds. */
#ifndef PT_PTSCENE_H
#define PT_PTSCENE_H

#include "povtrace.h"
#include "scene/scene.h"

struct PtScene {
    Scene *scene;
    double parse_seconds;
    double working_gamma; /* set by the parser (see pt_scene_working_gamma) */
};

#endif
