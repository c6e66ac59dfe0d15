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

} // namespace

// Contract: writes img to img->path in img->format.  Returns 0, or 1 with
// a message in err.  Never throws (OpenImageIO reports by return values).
extern "C" __attribute__((visibility("default"))) int
pt_oiio_write_v1(const PtOiioImage *img, char *err, std::size_t errlen)
{
    try {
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
    } catch (const std::exception &e) {
        set_error(err, errlen, std::string("OpenImageIO: ") + e.what());
        return 1;
    } catch (...) {
        set_error(err, errlen, "OpenImageIO: unknown failure");
        return 1;
    }
}
