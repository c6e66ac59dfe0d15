// oiio_module.cpp — image output stage: the OpenImageIO module
// (povtrace_oiio.so), loaded by libpovtrace with dlopen() only when a
// format other than PNG/PPM is asked for, so that ordinary runs never pay
// for linking OpenImageIO.  It writes samples the library has already
// encoded; see oiio_module.h.
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <OpenImageIO/imageio.h>

#include "oiio_module.h"

namespace {

void set_error(char *err, std::size_t errlen, const std::string &msg)
{
    if (errlen == 0)
        return;
    std::snprintf(err, errlen, "%s", msg.c_str());
}

OIIO::TypeDesc sample_type(PtOiioSample s)
{
    switch (s) {
    case PT_OIIO_UINT16:
        return OIIO::TypeDesc::UINT16;
    case PT_OIIO_FLOAT:
        return OIIO::TypeDesc::FLOAT;
    case PT_OIIO_UINT8:
    default:
        return OIIO::TypeDesc::UINT8;
    }
}

// Runs body (returning 0 or a failure code), turning any exception into
// failure 1 with a message in err: the entry points never throw.
template <class Body> int guarded(char *err, std::size_t errlen, Body body)
{
    try {
        return body();
    } catch (const std::exception &e) {
        set_error(err, errlen, std::string("OpenImageIO: ") + e.what());
        return 1;
    } catch (...) {
        set_error(err, errlen, "OpenImageIO: unknown failure");
        return 1;
    }
}

} // namespace

// Contract: writes img to img->path in img->format.  Returns 0, or 1 with
// a message in err.  Never throws (OpenImageIO reports by return values).
extern "C" __attribute__((visibility("default"))) int
pt_oiio_write_v1(const PtOiioImage *img, char *err, std::size_t errlen)
{
    return guarded(err, errlen, [&]() -> int {
        auto out = OIIO::ImageOutput::create(img->format);
        if (!out) {
            set_error(err, errlen,
                      std::string("OpenImageIO cannot write format '") +
                          img->format + "': " + OIIO::geterror());
            return 1;
        }
        OIIO::TypeDesc type = sample_type(img->sample);
        OIIO::ImageSpec spec(img->width, img->height, img->channels, type);
        if (img->channels == 4) {
            spec.alpha_channel = 3;
            if (!img->associated_alpha)
                spec.attribute("oiio:UnassociatedAlpha", 1);
        }
        if (img->compression)
            spec.attribute("compression", img->compression);
        if (img->quality > 0)
            spec.attribute("CompressionQuality", img->quality);
        if (img->sample == PT_OIIO_FLOAT || img->file_gamma == 1.0)
            spec.attribute("oiio:ColorSpace", "Linear");
        else if (img->file_gamma <= 0.0)
            spec.attribute("oiio:ColorSpace", "sRGB");
        else
            spec.attribute("oiio:Gamma", (float)img->file_gamma);
        if (img->software)
            spec.attribute("Software", img->software);
        if (!out->open(img->path, spec)) {
            set_error(err, errlen,
                      std::string("cannot write '") + img->path +
                          "': " + out->geterror());
            return 1;
        }
        if (!out->write_image(type, img->pixels)) {
            set_error(err, errlen,
                      std::string("cannot write '") + img->path +
                          "': " + out->geterror());
            out->close();
            return 1;
        }
        if (!out->close()) {
            set_error(err, errlen,
                      std::string("cannot write '") + img->path +
                          "': " + out->geterror());
            return 1;
        }
        return 0;
    });
}

// Contract: reads the first subimage of path as RGBA floats into memory
// from alloc (see oiio_module.h).  Never throws.
extern "C" __attribute__((visibility("default"))) int
pt_oiio_read_v1(const char *path, void *(*alloc)(std::size_t), PtOiioRead *out, char *err,
                std::size_t errlen)
{
    return guarded(err, errlen, [&]() -> int {
        std::FILE *f = std::fopen(path, "rb");
        if (!f) {
            set_error(err, errlen, "cannot open");
            return 2;
        }
        std::fclose(f);
        auto in = OIIO::ImageInput::open(path);
        if (!in) {
            set_error(err, errlen, std::string("OpenImageIO: ") + OIIO::geterror());
            return 1;
        }
        const OIIO::ImageSpec &spec = in->spec();
        int w = spec.width, h = spec.height, nc = spec.nchannels;
        if (w <= 0 || h <= 0 || nc <= 0) {
            set_error(err, errlen, "empty image");
            return 1;
        }
        std::size_t np = (std::size_t)w * (std::size_t)h;
        float *tmp = static_cast<float *>(alloc(np * (std::size_t)nc * sizeof(float)));
        float *rgba = static_cast<float *>(alloc(np * 4 * sizeof(float)));
        out->rgba = rgba;
        out->scratch = tmp;
        if (!tmp || !rgba) {
            set_error(err, errlen, "out of memory");
            return 1;
        }
        if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, tmp)) { // caller frees both
            set_error(err, errlen, std::string("OpenImageIO: ") + in->geterror());
            in->close();
            return 1;
        }
        in->close();
        // OpenImageIO 2.4's GIF reader says alpha_channel 4 for RGBA: an index
        // past the channels means the last one.
        int alpha = spec.alpha_channel >= 0 && spec.alpha_channel < nc ? spec.alpha_channel
                    : (nc == 2 || nc >= 4)                              ? nc - 1
                                                                        : -1;
        for (std::size_t i = 0; i < np; i++) {
            const float *s = tmp + i * (std::size_t)nc;
            float *d = rgba + 4 * i;
            if (nc < 3) {
                d[0] = d[1] = d[2] = s[0];
            } else {
                d[0] = s[0];
                d[1] = s[1];
                d[2] = s[2];
            }
            d[3] = alpha >= 0 ? s[alpha] : 1.0f;
        }
        out->width = w;
        out->height = h;
        out->has_alpha = alpha >= 0;
        out->rgba = rgba;
        out->scratch = tmp; // the caller's memory as well: it frees both
        return 0;
    });
}
