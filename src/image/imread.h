/* imread.h — image input stage: reading image files for image_map (PNG
 * through libpng; PPM/PGM, TGA, GIF and Radiance HDR decoded here; the
 * rest through OpenImageIO).  The samples are returned as stored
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
/* Truevision TGA (read_tga.c): image types 1, 2, 3 and their RLE forms
 * 9, 10, 11 at 8, 15, 16, 24 and 32 bits, as POV-Ray 3.7 decodes them
 * (see there).  Colour-mapped files keep their indices. */
int imread_tga(const char *path, Imread *out, char *msg, size_t n);
/* GIF 87a/89a (read_gif.c): the first image, interlaced or not, its
 * palette indices kept; the 89a transparent index has alpha 0. */
int imread_gif(const char *path, Imread *out, char *msg, size_t n);
/* Radiance RGBE (read_hdr.c): -Y N +X M files, flat, old- and new-style
 * run-length scanlines; a channel is (mantissa + 1/2) 2^(exponent - 136)
 * as POV-Ray 3.7 decodes it.  Linear floats, no alpha. */
int imread_hdr(const char *path, Imread *out, char *msg, size_t n);
/* The same three decoders on a file already in memory, d[0..len). */
int imread_tga_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n);
int imread_gif_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n);
int imread_hdr_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n);
/* A reader's answer for a file it leaves to the OpenImageIO module. */
#define IMREAD_DEFER (-2)
/* JPEG through libjpeg (read_jpeg.c), only when configure found it
 * (PT_HAVE_LIBJPEG): RGB, grey widened to RGB; IMREAD_DEFER for CMYK and
 * YCCK files. */
int imread_jpeg(const char *path, Imread *out, char *msg, size_t n);
int imread_jpeg_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n);
/* Any other format OpenImageIO reads (JPEG, TIFF, OpenEXR, ...), through
 * the module (read_oiio.c): samples as stored, float files as they are;
 * gamma IMREAD_GAMMA_NONE (the caller knows the format's default).  No
 * palette indices. */
int imread_oiio(const char *path, Imread *out, char *msg, size_t n);
void imread_free(Imread *im);

/* Shared by the built-in decoders (read_file.c). */

/* Limits on a header's size, checked before anything is allocated. */
#define IMREAD_MAX_SIDE 65535L
#define IMREAD_MAX_PIXELS ((long)1 << 28)
/* The whole file at path in *data (pt_malloc; the caller frees), its
 * size in *len.  0, or -1 with "cannot open" or another message. */
int imread_file_bytes(const char *path, unsigned char **data, size_t *len, char *msg, size_t n);
typedef int (*ImreadBytesFn)(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n);
/* Reads path into memory and decodes it with fn. */
int imread_file_with(const char *path, ImreadBytesFn fn, Imread *out, char *msg, size_t n);
/* Checks a header's size w x h: 1 to IMREAD_MAX_SIDE a side,
 * IMREAD_MAX_PIXELS in all, and no more pixels than avail bytes of data
 * can hold at per_byte pixels a byte at most (so a short file cannot
 * make a large allocation).  0, or -1 with a message. */
int imread_check_size(long w, long h, size_t avail, unsigned per_byte, char *msg, size_t n);
/* Sets im's size to w x h and allocates its rgba (and, if index, its
 * index array), after imread_check_size.  0, or -1 with a message and
 * nothing allocated. */
int imread_alloc_pixels(Imread *im, long w, long h, size_t avail, unsigned per_byte, bool index,
                        char *msg, size_t n);

#endif /* PT_IMAGE_IMREAD_H */
