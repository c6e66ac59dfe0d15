/* imread.h — image input stage: reading image files for image_map (PNG
 * through libpng, PPM/PGM built in, the rest through OpenImageIO).  The samples are returned as stored
 * (still gamma-encoded), with what the file says about its encoding; the
 * caller (src/lang/imagemap.c) decodes them as POV-Ray 3.7 does. */
#ifndef PT_IMAGE_IMREAD_H
#define PT_IMAGE_IMREAD_H

#include <stdbool.h>
#include <stddef.h>

/* How a file says its samples are encoded. */
typedef enum ImreadGamma {
    IMREAD_GAMMA_NONE, /* nothing said (POV-Ray 3.7 then assumes sRGB for PNG) */
    IMREAD_GAMMA_SRGB, /* PNG sRGB chunk */
    IMREAD_GAMMA_POWER /* PNG gAMA chunk: decode with v^power */
} ImreadGamma;

/* One image.  rgba: width*height*4 samples in [0, 1], row 0 the top row,
 * alpha 1 where the file has none.  index: for palette images, each
 * pixel's palette entry (else NULL).  Both from pt_malloc; free with
 * imread_free. */
typedef struct Imread {
    int width, height;
    float *rgba;
    unsigned char *index;
    int n_palette;
    bool has_alpha;   /* an alpha channel or a tRNS chunk */
    ImreadGamma gamma;
    double power;     /* IMREAD_GAMMA_POWER: linear = sample^power */
} Imread;

/* Read a PNG file.  0 on success; else -1 and a message (no prefix, e.g.
 * "not a PNG file") in msg[0..n).  Out of memory is reported the same way. */
int imread_png(const char *path, Imread *out, char *msg, size_t n);
/* Read a binary or ASCII PPM/PGM (P2, P3, P5, P6), 8 or 16 bits. */
int imread_ppm(const char *path, Imread *out, char *msg, size_t n);
/* Any other format OpenImageIO reads (GIF, TGA, JPEG, TIFF, OpenEXR, HDR),
 * through the module (read_oiio.c): samples as stored, float files as
 * they are; gamma IMREAD_GAMMA_NONE (the caller knows the format's
 * default).  No palette indices. */
int imread_oiio(const char *path, Imread *out, char *msg, size_t n);
/* Radiance HDR as POV-Ray 3.7 decodes it (measured: a channel whose RGBE
 * mantissa is 0 reads as 1/512 of the pixel's scale, not 0): adds half a
 * mantissa step, 2^(e-137), to each channel of each non-black pixel of an
 * image OpenImageIO decoded as mantissa * 2^(e-136). */
void imread_rgbe_centre(Imread *im);
void imread_free(Imread *im);

#endif /* PT_IMAGE_IMREAD_H */
