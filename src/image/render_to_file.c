/* render_to_file.c — image output stage: pt_render_to_file, the public
 * convenience that renders into a temporary buffer and writes it.  Kept in
 * its own file so programs that only write images do not pull in the
 * renderer from the static library. */
#include <stdint.h>
#include <string.h>

#include "povtrace.h"
#include "util/alloc.h"

/* Contract: see povtrace.h.  The buffer is allocated and freed here;
 * errors from pt_render or pt_image_write are passed through. */
int pt_render_to_file(PtScene *scene, const PtOptions *opt, const char *path,
                      PtStats *stats, PtError *err)
{
    size_t npx;
    float *rgba;
    int rc;

    if (!scene || !opt || !path || opt->width <= 0 || opt->height <= 0) {
        if (err) {
            err->code = PT_ERR_OPTION;
            strcpy(err->text, "povtrace: error: bad arguments to "
                              "pt_render_to_file");
        }
        return PT_ERR_OPTION;
    }
    npx = (size_t)opt->width * (size_t)opt->height;
    rgba = npx <= SIZE_MAX / (4 * sizeof *rgba) ? pt_big_calloc(npx * 4 * sizeof *rgba) : NULL;
    if (!rgba) {
        if (err) {
            err->code = PT_ERR_NOMEM;
            strcpy(err->text, "povtrace: error: out of memory");
        }
        return PT_ERR_NOMEM;
    }
    rc = pt_render(scene, opt, rgba, stats, err);
    if (rc == PT_OK)
        rc = pt_image_write(path, rgba, opt->width, opt->height,
                            pt_scene_working_gamma(scene), opt, err);
    pt_big_free(rgba);
    return rc;
}
