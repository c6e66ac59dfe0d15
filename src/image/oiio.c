/* oiio.c — image output stage: formats other than PNG/PPM, through the
 * OpenImageIO module povtrace_oiio.so, dlopen()ed only here so that PNG
 * runs never load OpenImageIO (0.5 s and ~128 MB per start).  The loader
 * also serves the module's reader (read_oiio.c, image_map files).
 *
 * The module is looked for in $POVTRACE_OIIO_MODULE (a file), then next
 * to the running program (/proc/self/exe: the build tree), then in
 * PT_PKGLIBDIR (the installed location).
 */
#include <dlfcn.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image/image.h"
#include "image/oiio_module.h"
#include "util/alloc.h"

#ifndef PT_PKGLIBDIR
#define PT_PKGLIBDIR "/usr/local/lib/povtrace"
#endif

#define JPEG_DEFAULT_QUALITY 85 /* POV-Ray 3.7's documented default */

static const char *format_name(PtFormat fmt)
{
    switch (fmt) {
    case PT_FMT_TGA: return "targa";
    case PT_FMT_EXR: return "openexr";
    case PT_FMT_HDR: return "hdr";
    case PT_FMT_TIFF: return "tiff";
    case PT_FMT_JPEG: return "jpeg";
    case PT_FMT_BMP: return "bmp";
    default: return NULL;
    }
}

static const char *format_label(PtFormat fmt)
{
    switch (fmt) {
    case PT_FMT_TGA: return "TGA";
    case PT_FMT_EXR: return "OpenEXR";
    case PT_FMT_HDR: return "Radiance HDR";
    case PT_FMT_TIFF: return "TIFF";
    case PT_FMT_JPEG: return "JPEG";
    case PT_FMT_BMP: return "BMP";
    default: return "this format";
    }
}

/* Why a module file that exists could not be loaded (dlerror's text), so
 * the user is told about a broken module rather than a missing one. */
static char module_load_failure[512];

/* Try to open `path` and find the entry point; NULL if either fails. */
static void *module_try(const char *path, const char *entry)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    void *sym;
    if (!h) {
        if (access(path, F_OK) == 0 && !module_load_failure[0])
            /* Each part cut to fit the buffer (GCC -O3 warns of the
             * truncation of a 4 KiB path otherwise). */
            snprintf(module_load_failure, sizeof module_load_failure,
                     " (%.240s could not be loaded: %.240s)", path, dlerror());
        return NULL;
    }
    sym = dlsym(h, entry);
    if (!sym) {
        dlclose(h);
        return NULL;
    }
    return sym; /* never closed: OpenImageIO does not like being unloaded */
}

void *image_oiio_symbol(const char *entry, char *where, size_t n)
{
    char exe[PATH_MAX], path[PATH_MAX + 64];
    const char *env = getenv("POVTRACE_OIIO_MODULE");
    void *fn;
    ssize_t len;

    where[0] = '\0';
    if (env && *env) {
        if ((fn = module_try(env, entry)))
            return fn;
        snprintf(where, n, "%s, ", env);
    }
    len = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (len > 0) {
        char *slash;
        exe[len] = '\0';
        slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            snprintf(path, sizeof path, "%s/%s", exe, PT_OIIO_MODULE_FILE);
            if ((fn = module_try(path, entry)))
                return fn;
            size_t used = strlen(where);
            snprintf(where + used, n - used, "%s/, ", exe);
        }
    }
    snprintf(path, sizeof path, "%s/%s", PT_PKGLIBDIR, PT_OIIO_MODULE_FILE);
    if ((fn = module_try(path, entry)))
        return fn;
    size_t used = strlen(where);
    snprintf(where + used, n - used, "%s/", PT_PKGLIBDIR);
    return NULL;
}

const char *image_oiio_load_failure(void) { return module_load_failure; }

/* Encode the buffer into samples for the module: linear floats for
 * EXR/HDR, else gamma-encoded 8/16-bit integers.  Returns the pixel array
 * (free with pt_free) or NULL when out of memory. */
static void *encode_for(PtFormat fmt, const float *rgba, int width,
                        int height, double working_gamma,
                        const PtOptions *opt, PtOiioImage *img)
{
    size_t npx = (size_t)width * (size_t)height;
    int alpha = opt->output_alpha && fmt != PT_FMT_HDR && fmt != PT_FMT_JPEG;
    int nch = alpha ? 4 : 3;
    void *pix;

    img->channels = nch;
    img->associated_alpha = fmt == PT_FMT_EXR || fmt == PT_FMT_TIFF;
    if (fmt == PT_FMT_EXR || fmt == PT_FMT_HDR) {
        /* Linear light, no clipping; alpha associated (EXR's convention). */
        ImageEncoder lin;
        PtOptions o = *opt;
        float *f;
        o.file_gamma = 1.0;
        image_encoder_init(&lin, working_gamma, &o);
        f = pix = pt_malloc(npx * (size_t)nch * sizeof(float));
        if (!f)
            return NULL;
        for (size_t i = 0; i < npx; i++) {
            const float *p = rgba + i * 4;
            for (int c = 0; c < 3; c++) {
                double v = p[c] > 0.0f ? p[c] : 0.0;
                f[i * nch + c] = (float)(lin.working_gamma == 1.0
                                             ? v
                                             : pow(v, lin.working_gamma));
            }
            if (alpha)
                f[i * nch + 3] = p[3] < 0.0f ? 0.0f : p[3] > 1.0f ? 1.0f : p[3];
        }
        img->sample = PT_OIIO_FLOAT;
        return pix;
    }
    ImageEncoder enc;
    PtOptions o = *opt;
    if (fmt != PT_FMT_TIFF)
        o.bits_per_channel = 8;
    o.output_alpha = alpha;
    image_encoder_init(&enc, working_gamma, &o);
    enc.straight = !img->associated_alpha;
    int wide = enc.maxval > 255;
    if (wide)
        enc.maxval = 65535;
    image_encoder_tabulate(&enc, npx);
    pix = pt_malloc(npx * (size_t)nch * (wide ? 2 : 1));
    if (!pix)
        return NULL;
    for (size_t i = 0; i < npx; i++) {
        unsigned s[4];
        image_encode_pixel(&enc, rgba + i * 4, s);
        for (int c = 0; c < nch; c++) {
            if (wide)
                ((uint16_t *)pix)[i * nch + c] = (uint16_t)s[c];
            else
                ((uint8_t *)pix)[i * nch + c] = (uint8_t)s[c];
        }
    }
    img->sample = wide ? PT_OIIO_UINT16 : PT_OIIO_UINT8;
    return pix;
}

/* Contract: see image.h.  PT_ERR_UNSUPPORTED when the module is missing
 * or the path is "-"; PT_ERR_IO when the module fails to write. */
int image_write_oiio(const char *path, PtFormat fmt, const float *rgba,
                     int width, int height, double working_gamma,
                     const PtOptions *opt, PtError *err)
{
    char where[3 * PATH_MAX], msg[1024];
    PtOiioImage img;
    PtOiioWriteFn fn;
    void *pix;
    int rc;

    if (!format_name(fmt)) {
        image_error(err, PT_ERR_UNSUPPORTED,
                    "povtrace: error: unknown output format %d", (int)fmt);
        return PT_ERR_UNSUPPORTED;
    }
    if (strcmp(path, "-") == 0) {
        image_error(err, PT_ERR_UNSUPPORTED,
                    "povtrace: error: %s output cannot go to standard output; "
                    "use PNG (+FN) or PPM (+FP) for '-O-'",
                    format_label(fmt));
        return PT_ERR_UNSUPPORTED;
    }
    void *sym = image_oiio_symbol(PT_OIIO_ENTRY_NAME, where, sizeof where);
    if (!sym) {
        image_error(err, PT_ERR_UNSUPPORTED,
                    "povtrace: error: %s output needs the OpenImageIO module "
                    "%s, which was not found (looked in %s)%s.  Build povtrace "
                    "with OpenImageIO installed (Debian package "
                    "libopenimageio-dev), or write PNG (+FN) or PPM (+FP).",
                    format_label(fmt), PT_OIIO_MODULE_FILE, where, module_load_failure);
        return PT_ERR_UNSUPPORTED;
    }
    /* POSIX guarantees object/function pointer conversion for dlsym. */
    memcpy(&fn, &sym, sizeof fn);
    memset(&img, 0, sizeof img);
    img.path = path;
    img.format = format_name(fmt);
    img.width = width;
    img.height = height;
    img.file_gamma = opt->file_gamma;
    img.software = "povtrace " PT_VERSION_STRING;
    if (fmt == PT_FMT_TGA && opt->tga_rle)
        img.compression = "rle";
    if (fmt == PT_FMT_JPEG)
        img.quality = JPEG_DEFAULT_QUALITY;
    pix = encode_for(fmt, rgba, width, height, working_gamma, opt, &img);
    if (!pix) {
        image_error(err, PT_ERR_NOMEM, "povtrace: error: out of memory");
        return PT_ERR_NOMEM;
    }
    img.pixels = pix;
    msg[0] = '\0';
    rc = fn(&img, msg, sizeof msg);
    pt_free(pix);
    if (rc != 0) {
        image_error(err, PT_ERR_IO, "povtrace: error: %s", msg);
        return PT_ERR_IO;
    }
    return PT_OK;
}
