/* read_oiio.c — image input stage: image_map files in the formats not
 * decoded in the library (JPEG, TIFF, OpenEXR), read by the
 * OpenImageIO module povtrace_oiio.so, loaded only when such a file is
 * used (oiio.c finds it). */
#include <stdio.h>
#include <string.h>

#include "image/image.h"
#include "image/imread.h"
#include "image/oiio_module.h"
#include "util/alloc.h"

int imread_oiio(const char *path, Imread *out, char *msg, size_t n)
{
    char where[2048];
    memset(out, 0, sizeof *out);
    void *sym = image_oiio_symbol(PT_OIIO_READ_ENTRY_NAME, where, sizeof where);
    if (!sym) {
        snprintf(msg, n, "this format needs the OpenImageIO module %s, not found (looked in %s)%s",
                 PT_OIIO_MODULE_FILE, where, image_oiio_load_failure());
        return -1;
    }
    PtOiioReadFn fn;
    /* POSIX guarantees object/function pointer conversion for dlsym. */
    memcpy(&fn, &sym, sizeof fn);
    PtOiioRead r;
    memset(&r, 0, sizeof r);
    int rc = fn(path, pt_malloc, &r, msg, n);
    pt_free(r.scratch);
    if (rc != 0) {
        pt_free(r.rgba);
        return -1;
    }
    out->width = r.width;
    out->height = r.height;
    out->rgba = r.rgba;
    out->has_alpha = r.has_alpha != 0;
    out->gamma = IMREAD_GAMMA_NONE;
    return 0;
}
