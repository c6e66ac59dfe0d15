/* povtrace.h — the public C API of libpovtrace.
 *
 * Parse a POV-Ray 3.7 scene (from a file or a string), set render options,
 * render to a linear float RGBA buffer or to an image file.  The library never
 * prints to stdout and never calls exit(): every failure is returned as a
 * PtError whose text is a complete diagnostic ("file:line:col: error: ...",
 * the source line and a caret) ready for the caller to print.
 */
#ifndef POVTRACE_H
#define POVTRACE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PT_VERSION_STRING "0.1.0"

/* Result codes. */
enum {
    PT_OK = 0,
    PT_ERR_PARSE = 1,   /* lexical, syntax or semantic error in the scene */
    PT_ERR_IO = 2,      /* a file could not be read or written            */
    PT_ERR_OPTION = 3,  /* a bad option value                             */
    PT_ERR_NOMEM = 4,   /* allocation failed                              */
    PT_ERR_UNSUPPORTED = 5 /* a feature or format that is not available   */
};

/* A diagnostic.  `text` holds the whole message, possibly several lines,
 * NUL-terminated; it is empty when code == PT_OK. */
typedef struct PtError {
    int code;
    char text[2048];
} PtError;

/* Output file formats (POV-Ray's +F letters in brackets). */
typedef enum PtFormat {
    PT_FMT_AUTO = 0, /* from the output file's extension, PNG if none */
    PT_FMT_PNG,      /* +FN */
    PT_FMT_PPM,      /* +FP */
    PT_FMT_TGA,      /* +FT (uncompressed) / +FC (compressed) */
    PT_FMT_EXR,      /* +FE */
    PT_FMT_HDR,      /* +FH */
    PT_FMT_TIFF,     /* extension .tif/.tiff */
    PT_FMT_JPEG,     /* +FJ */
    PT_FMT_BMP       /* +FB */
} PtFormat;

/* Kinds of the messages a scene prints while it is parsed. */
enum {
    PT_MSG_DEBUG = 0,  /* #debug: the text as the scene wrote it */
    PT_MSG_WARNING = 1 /* #warning: "file:line:col: warning: text\n" */
};
/* Receives each message as it is met; `text` is valid during the call. */
typedef void (*PtMessageFn)(void *ctx, int kind, const char *text);

/* A Declare=NAME=VALUE setting: a float identifier the scene finds
 * already declared (global), as if by #declare before its first line. */
typedef struct PtDeclare {
    const char *name;
    double value;
} PtDeclare;

/* Render options.  pt_options_default() gives POV-Ray 3.7's defaults. */
typedef struct PtOptions {
    int width, height;          /* +W +H                      (default 320x240) */
    int antialias;              /* +A / -A                    (default off)     */
    double aa_threshold;        /* +A0.3                      (default 0.3)     */
    int aa_depth;               /* +R                         (default 3)       */
    int aa_method;              /* +AM1 / +AM2                (default 1)       */
    int jitter;                 /* +J / -J                    (default off here: deterministic) */
    double jitter_amount;       /* +J0.5                      (default 1.0)     */
    double aa_gamma;            /* Antialias_Gamma            (default 2.5)     */
    int threads;                /* +WT; 0 = all cores                           */
    int output_alpha;           /* +UA                                          */
    int bits_per_channel;       /* +FN16 -> 16, default 8                       */
    PtFormat format;            /* +F                                           */
    double file_gamma;          /* File_Gamma; <= 0 means sRGB (the default)    */
    double display_gamma;       /* Display_Gamma (default 2.2)                  */
    int quality;                /* +Q (accepted; default 9)                     */
    int progress;               /* print progress to stderr                     */
    int verbose;                /* print statistics to stderr                   */
    double clock;               /* +K (default 0.0)                             */
    /* Render window in pixels, inclusive start, exclusive end; 0,0 = whole. */
    int start_row, end_row, start_col, end_col;
    /* Library (include) paths searched in order after the scene's own
     * directory.  Owned by the caller; must outlive parse calls. */
    const char *const *library_paths;
    int n_library_paths;
    int tga_rle;                /* +FC: run-length compressed TGA (+FT: not) */
    /* #debug/#warning output; NULL discards it (the library never prints:
     * the povtrace program passes a function printing to stderr). */
    PtMessageFn message;
    void *message_ctx;
    /* A directory #fopen may use besides the scene's own (the output
     * file's); NULL: only the scene's directory. */
    const char *output_dir;
    /* Language version in force before the scene's first #version (+MV,
     * Version=); 0 = 3.7.  Under 3.1 or lower a #declare of a float
     * needs no ';' and a camera's negative up with look_at stays a
     * vertical flip. */
    double language_version;
    /* Declare= settings, declared in this order before parsing; a name
     * that is a reserved word or a built-in (pi, sphere...) is left alone,
     * as POV-Ray does.  Owned by the caller; must outlive parse calls. */
    const PtDeclare *declares;
    int n_declares;
    /* -UR (Remove_Bounds=off): keep every bounded_by.  By default, as in
     * POV-Ray, the bounds of simple shapes that would not help are dropped
     * (scene.h, CsgBoundRule). */
    int keep_bounds;
    /* +SU (Split_Unions=on): drop the bounded_by of unions too. */
    int split_unions;
    /* Bounding_Threshold (+MBn): the fewest objects and lights for which
     * POV-Ray builds its bounding tree (0: its built-in default, 1), and
     * Bounding=off (-MB): never.  povtrace's own tree does not depend on
     * them; they decide one rule of bounded_by (scene.h, CsgBoundRule). */
    int bounding_threshold;
    int bounding_off;
} PtOptions;

typedef struct PtScene PtScene;   /* opaque: a parsed, ready-to-render scene */

/* Most object kinds counted separately in PtStats.kinds. */
#define PT_STATS_KINDS 24

/* Render statistics, filled by pt_render(). */
typedef struct PtStats {
    unsigned long long rays, shadow_rays, samples, intersection_tests;
    double parse_seconds, prepare_seconds, trace_seconds;
    /* Intersection tests of top-level objects by kind (its class name:
     * "sphere", "union"...), and how many found a hit in the interval. */
    struct { const char *name; unsigned long long tests, hits; } kinds[PT_STATS_KINDS];
    int n_kinds;
    unsigned long long bbox_tests;        /* BVH node box tests */
    unsigned long long shadow_cache_hits; /* feelers settled by the last blocker */
    unsigned long long radiosity_values;  /* irradiance values cached by the pretrace */
} PtStats;

void pt_options_default(PtOptions *opt);

/* Parse a scene file.  On success *out is a scene to free with
 * pt_scene_free(); on failure *out is NULL and err holds the diagnostic. */
int pt_parse_file(const char *path, const PtOptions *opt, PtScene **out,
                  PtError *err);

/* Parse a scene from a string; `name` is used in diagnostics. */
int pt_parse_string(const char *text, size_t len, const char *name,
                    const PtOptions *opt, PtScene **out, PtError *err);

void pt_scene_free(PtScene *scene);

/* Render into `rgba`, an array of width*height*4 floats, row 0 at the top,
 * linear light (before output gamma).  Alpha is 1 where an object was hit
 * and follows the background's transmit elsewhere.  RGB is the colour as
 * composited over black (premultiplied by alpha), which is what POV-Ray
 * writes without +UA; pt_image_write divides by alpha for +UA PNG/TGA/BMP
 * (straight alpha, as POV-Ray 3.7). */
int pt_render(PtScene *scene, const PtOptions *opt, float *rgba,
              PtStats *stats, PtError *err);

/* The scene's working gamma (POV-Ray's assumed_gamma as in force for the
 * scene's #version: 1.0 for a 3.7 scene that does not set it).  The render
 * buffer holds values in that space.  0.0 means a pre-3.7 scene without
 * assumed_gamma: POV-Ray then does no gamma handling, and the values are
 * written to the file as they are. */
double pt_scene_working_gamma(const PtScene *scene);

/* Write a float RGBA buffer (values in a space of gamma `working_gamma`,
 * 1.0 = linear) to an image file, encoding with opt->file_gamma (sRGB by
 * default) in the format chosen by opt->format or the file's extension. */
int pt_image_write(const char *path, const float *rgba, int width,
                   int height, double working_gamma, const PtOptions *opt,
                   PtError *err);

/* Convenience: render and write in one call. */
int pt_render_to_file(PtScene *scene, const PtOptions *opt, const char *path,
                      PtStats *stats, PtError *err);

#ifdef __cplusplus
}
#endif
#endif /* POVTRACE_H */
