/* read_oiio.c — image input stage: image_map files other than PNG and
 * PPM/PGM (GIF, TGA, JPEG, TIFF, OpenEXR, Radiance HDR), read by the
 * OpenImageIO module povtrace_oiio.so, loaded only when such a file is
 * used (oiio.c finds it). */
#include <math.h>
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

void imread_rgbe_centre(Imread *im)
{
    size_t np = (size_t)im->width * (size_t)im->height;
    for (size_t i = 0; i < np; i++) {
        float *p = im->rgba + 4 * i;
        double m = fmax(p[0], fmax(p[1], p[2]));
        if (!(m > 0.0))
            continue; /* RGBE 0: black in both conventions */
        int k;
        (void)frexp(m, &k); /* m = f 2^k, f in [0.5, 1): mantissas are 2^(k-8) apart */
        double half = ldexp(0.5, k - 8);
        for (int c = 0; c < 3; c++)
            p[c] = (float)(p[c] + half);
    }
}
