/* oiio_module.h — image output stage: the interface between libpovtrace and
 * the on-demand OpenImageIO module (povtrace_oiio.so).  C and C++.
 *
 * The library encodes the samples itself (gamma, alpha) and hands the
 * module ready pixels; the module only writes the file.  The entry point's
 * name carries the interface version: change both together.
 */
#ifndef PT_OIIO_MODULE_H
#define PT_OIIO_MODULE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PT_OIIO_MODULE_FILE "povtrace_oiio.so"
#define PT_OIIO_ENTRY_NAME "pt_oiio_write_v1"

typedef enum PtOiioSample {
    PT_OIIO_UINT8 = 0,
    PT_OIIO_UINT16 = 1, /* native byte order */
    PT_OIIO_FLOAT = 2   /* linear light */
} PtOiioSample;

typedef struct PtOiioImage {
    const char *path;        /* file to write ("-" not supported)         */
    const char *format;      /* OpenImageIO format name: "openexr", ...   */
    int width, height;
    int channels;            /* 3 (RGB) or 4 (RGBA)                       */
    int associated_alpha;    /* RGB premultiplied by A                    */
    PtOiioSample sample;
    const void *pixels;      /* width*height*channels samples, top row first */
    const char *compression; /* NULL = the format's default               */
    int quality;             /* JPEG quality 1..100, 0 = default          */
    double file_gamma;       /* metadata only; <= 0 = sRGB, 1 = linear    */
    const char *software;    /* "povtrace X.Y.Z"                          */
} PtOiioImage;

/* Returns 0 on success, else writes a NUL-terminated message (without a
 * "povtrace: error:" prefix) into err[0..errlen). */
typedef int (*PtOiioWriteFn)(const PtOiioImage *img, char *err, size_t errlen);

/* Reading (image_map files, read_oiio.c): the file's pixels as RGBA
 * floats, as stored (8/16-bit samples scaled to [0, 1], not decoded; float
 * files as they are), row 0 the top row, alpha 1 where the file has none. */
#define PT_OIIO_READ_ENTRY_NAME "pt_oiio_read_v1"

typedef struct PtOiioRead {
    int width, height;
    int has_alpha;
    float *rgba;             /* width*height*4, from the caller's alloc */
    float *scratch;          /* a second block from alloc (or NULL) */
} PtOiioRead;

/* The caller frees rgba and scratch (each may be NULL) after any return. */

/* Returns 0 on success; 2 if the file cannot be opened (err "cannot open"),
 * 1 for any other failure with a message in err.  alloc(n) must return n
 * bytes or NULL. */
typedef int (*PtOiioReadFn)(const char *path, void *(*alloc)(size_t), PtOiioRead *out, char *err,
                            size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
