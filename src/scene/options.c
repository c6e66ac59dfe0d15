/* options.c — scene stage: POV-Ray 3.7's default render options. */
#include <string.h>

#include "povtrace.h"

void pt_options_default(PtOptions *o)
{
    memset(o, 0, sizeof *o);
    o->width = 320;
    o->height = 240;
    o->antialias = 0;
    o->aa_threshold = 0.3;
    o->aa_depth = 3;
    o->aa_method = 1;
    o->jitter = 0;
    o->jitter_amount = 1.0;
    o->aa_gamma = 2.5;
    o->threads = 0;
    o->bits_per_channel = 8;
    o->format = PT_FMT_AUTO;
    o->file_gamma = 0.0; /* sRGB */
    o->display_gamma = 2.2;
    o->quality = 9;
}
