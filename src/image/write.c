/* write.c — image output stage: pt_image_write, the one entry point that
 * picks the format (options or file extension) and dispatches to the PNG,
 * PPM or OpenImageIO writers. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "image/image.h"

void image_error(PtError *err, int code, const char *fmt, ...)
{
    va_list ap;
    if (!err)
        return;
    err->code = code;
    va_start(ap, fmt);
    vsnprintf(err->text, sizeof err->text, fmt, ap);
    va_end(ap);
}

static const struct {
    const char *ext;
    PtFormat fmt;
} EXTENSIONS[] = {
    {".png", PT_FMT_PNG},  {".ppm", PT_FMT_PPM},  {".pnm", PT_FMT_PPM},
    {".tga", PT_FMT_TGA},  {".exr", PT_FMT_EXR},  {".hdr", PT_FMT_HDR},
    {".tif", PT_FMT_TIFF}, {".tiff", PT_FMT_TIFF}, {".jpg", PT_FMT_JPEG},
    {".jpeg", PT_FMT_JPEG}, {".bmp", PT_FMT_BMP},
};

PtFormat image_format_from_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(slash ? slash + 1 : path, '.');
    if (!dot)
        return PT_FMT_AUTO;
    for (size_t i = 0; i < sizeof EXTENSIONS / sizeof EXTENSIONS[0]; i++)
        if (strcasecmp(dot, EXTENSIONS[i].ext) == 0)
            return EXTENSIONS[i].fmt;
    return PT_FMT_AUTO;
}

const char *image_format_extension(PtFormat fmt)
{
    switch (fmt) {
    case PT_FMT_PPM: return ".ppm";
    case PT_FMT_TGA: return ".tga";
    case PT_FMT_EXR: return ".exr";
    case PT_FMT_HDR: return ".hdr";
    case PT_FMT_TIFF: return ".tif";
    case PT_FMT_JPEG: return ".jpg";
    case PT_FMT_BMP: return ".bmp";
    case PT_FMT_AUTO:
    case PT_FMT_PNG:
    default: return ".png";
    }
}

/* Contract: see povtrace.h.  Checks the arguments, then writes; the
 * buffer is read only.  Errors: PT_ERR_OPTION (bad size), PT_ERR_IO,
 * PT_ERR_NOMEM, PT_ERR_UNSUPPORTED (format needs the missing module). */
int pt_image_write(const char *path, const float *rgba, int width,
                   int height, double working_gamma, const PtOptions *opt,
                   PtError *err)
{
    ImageEncoder enc;
    PtFormat fmt;

    if (err) {
        err->code = PT_OK;
        err->text[0] = '\0';
    }
    if (!path || !*path || !rgba || !opt) {
        image_error(err, PT_ERR_OPTION,
                    "povtrace: error: no output file or image given");
        return PT_ERR_OPTION;
    }
    if (width <= 0 || height <= 0) {
        image_error(err, PT_ERR_OPTION,
                    "povtrace: error: bad image size %dx%d", width, height);
        return PT_ERR_OPTION;
    }
    fmt = opt->format != PT_FMT_AUTO ? opt->format
                                     : image_format_from_name(path);
    if (fmt == PT_FMT_AUTO)
        fmt = PT_FMT_PNG;
    image_encoder_init(&enc, working_gamma, opt);
    image_encoder_tabulate(&enc, (size_t)width * (size_t)height);
    switch (fmt) {
    case PT_FMT_PNG:
        return image_write_png(path, rgba, width, height, &enc, err);
    case PT_FMT_PPM:
        return image_write_ppm(path, rgba, width, height, &enc, err);
    default:
        return image_write_oiio(path, fmt, rgba, width, height, working_gamma,
                                opt, err);
    }
}
