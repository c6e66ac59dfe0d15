/* imagemap.c — lang stage: the image_map block of a pigment.  Reads the
 * image (src/image: PNG, PPM, PGM, TGA, GIF and HDR built in, JPEG through
 * libjpeg when configure found it, TIFF, EXR and CMYK JPEG through the
 * OpenImageIO module), decodes its gamma and applies the
 * filter and transmit modifiers once, so that the renderer only looks
 * pixels up (src/render/imagemap.c).
 *
 * IMAGE_MAP  = 'image_map' '{' [ BITMAP_TYPE ] STRING
 *              { 'gamma' ( F | 'srgb' ) | 'premultiplied' BOOL } { IMAGE_MOD } '}'
 * BITMAP_TYPE = 'png' | 'ppm' | 'pgm' | 'sys' | 'gif' | 'tga' | 'jpeg' | 'tiff' | 'exr' |
 *              'hdr' | ('iff': "not supported yet")
 * IMAGE_MOD  = 'map_type' F | 'once' | 'interpolate' F
 *            | ( 'filter' | 'transmit' ) ( 'all' F | F [','] F )
 *
 * Gamma, as POV-Ray 3.7 applies it to image files (measured with a 4x3
 * PNG at assumed_gamma 1): a PNG with an sRGB chunk, or with neither sRGB
 * nor gAMA, is sRGB-encoded; one with gAMA g alone is decoded with
 * sample^(1/g) (gAMA 1.0: linear); `gamma G` overrides both (sample^G;
 * `gamma srgb` the sRGB curve).  PPM and PGM carry nothing and are taken
 * as linear (measured: 140/255 renders as .549).  Alpha (PNG alpha channel
 * or tRNS) becomes transmit 1 - alpha, to which `transmit all` and
 * `transmit N` add; `filter` likewise. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "image/imread.h"
#include "lang/lang.h"
#include "util/alloc.h"

/* Palette entries an image can have (8-bit PNG palettes). */
#define IMAGEMAP_PALETTE 256

static double srgb_decode(double v)
{
    return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

/* What the block asked for, collected before the image is built. */
typedef struct MapSpec {
    double gamma;   /* > 0: sample^gamma; 0: as the file says; < 0: sRGB */
    double file_default; /* the same for a file that says nothing */
    bool premultiplied, premult_given;
    double filter_all, transmit_all;
    bool filter_all_given, transmit_all_given;
    double filter_pal[IMAGEMAP_PALETTE], transmit_pal[IMAGEMAP_PALETTE];
    bool filter_pal_given[IMAGEMAP_PALETTE], transmit_pal_given[IMAGEMAP_PALETTE];
} MapSpec;

/* 'filter' or 'transmit' (already consumed): 'all' F | INDEX [','] F */
static void parse_palette_mod(Parser *P, MapSpec *s, bool filter)
{
    if (lang_accept(P, TOK_ALL)) {
        double v = expr_float(P);
        if (filter) {
            s->filter_all = v;
            s->filter_all_given = true;
        } else {
            s->transmit_all = v;
            s->transmit_all_given = true;
        }
        return;
    }
    Token at = P->tok;
    double i = expr_float(P);
    if (i < 0 || i >= IMAGEMAP_PALETTE || i != floor(i))
        lang_error_at(P, &at, PT_ERR_PARSE, "palette index %g out of range (0 to %d)", i,
                      IMAGEMAP_PALETTE - 1);
    lang_accept(P, ',');
    double v = expr_float(P);
    int k = (int)i;
    if (filter) {
        s->filter_pal[k] = v;
        s->filter_pal_given[k] = true;
    } else {
        s->transmit_pal[k] = v;
        s->transmit_pal_given[k] = true;
    }
}

/* The scene's copy of image im: 5 floats a pixel, decoded. */
static const float *build_pixels(Parser *P, const Imread *im, const MapSpec *s)
{
    size_t np = (size_t)im->width * (size_t)im->height;
    float *px = arena_alloc(&P->scene->arena, np * 5 * sizeof *px);
    if (!px)
        return NULL;
    double g = s->gamma;
    if (g == 0.0)
        g = im->gamma == IMREAD_GAMMA_POWER ? im->power : im->gamma == IMREAD_GAMMA_SRGB ? -1.0
                                                                                        : s->file_default;
    for (size_t i = 0; i < np; i++) {
        const float *in = im->rgba + 4 * i;
        float *o = px + 5 * i;
        double a = in[3];
        for (int c = 0; c < 3; c++) {
            double v = in[c];
            if (s->premult_given && s->premultiplied && a > 0.0)
                v /= a;
            o[c] = (float)(g < 0.0 ? srgb_decode(v) : pow(v, g));
        }
        /* The amounts add up (measured: an alpha .196 pixel under
         * `transmit all .3` has transmit 1.104). */
        double f = 0.0, t = im->has_alpha ? 1.0 - a : 0.0;
        if (im->index) {
            int k = im->index[i];
            if (s->filter_pal_given[k])
                f += s->filter_pal[k];
            if (s->transmit_pal_given[k])
                t += s->transmit_pal[k];
        }
        if (s->filter_all_given)
            f += s->filter_all;
        if (s->transmit_all_given)
            t += s->transmit_all;
        o[3] = (float)f;
        o[4] = (float)t;
    }
    return px;
}

/* Read the file the STRING token `at` named (path already resolved). */
static ImageMap *load(Parser *P, const Token *at, const char *name, const char *path, int type,
                      const MapSpec *s)
{
    Imread im;
    char msg[160];
    MapSpec sp = *s;
    /* A file that says nothing of its encoding: POV-Ray 3.7 decodes PNG,
     * GIF, TGA and JPEG as sRGB, PPM/PGM, TIFF, EXR and HDR as linear
     * (measured: an 8-level grey ramp in each format). */
    bool linear = type == TOK_PPM || type == TOK_PGM || type == TOK_TIFF || type == TOK_EXR ||
                  type == TOK_HDR;
    sp.file_default = linear ? 1.0 : -1.0;
    s = &sp;
    int rc;
    if (type == TOK_PPM || type == TOK_PGM)
        rc = imread_ppm(path, &im, msg, sizeof msg);
    else if (type == TOK_PNG || type == TOK_SYS)
        rc = imread_png(path, &im, msg, sizeof msg);
    else if (type == TOK_TGA)
        rc = imread_tga(path, &im, msg, sizeof msg);
    else if (type == TOK_GIF)
        rc = imread_gif(path, &im, msg, sizeof msg);
    else if (type == TOK_HDR)
        rc = imread_hdr(path, &im, msg, sizeof msg);
#ifdef PT_HAVE_LIBJPEG
    else if (type == TOK_JPEG)
        rc = imread_jpeg(path, &im, msg, sizeof msg);
#endif
    else
        rc = IMREAD_DEFER;
    if (rc == IMREAD_DEFER)
        rc = imread_oiio(path, &im, msg, sizeof msg);
    if (rc) {
        if (!strcmp(msg, "cannot open"))
            lang_error_at(P, at, PT_ERR_PARSE, "cannot open image '%s'", name);
        lang_error_at(P, at, PT_ERR_PARSE, "cannot read image '%s': %s", name, msg);
    }
    ImageMap *m = arena_alloc(&P->scene->arena, sizeof *m);
    const float *px = m ? build_pixels(P, &im, s) : NULL;
    int w = im.width, h = im.height;
    imread_free(&im);
    if (!px)
        lang_nomem(P);
    *m = (ImageMap){.width = w, .height = h, .px = px};
    return m;
}

void imagemap_parse(Parser *P, Pigment *p)
{
    Token kw = P->tok;
    lang_expect(P, TOK_IMAGE_MAP);
    Token open = P->tok;
    lang_expect(P, '{');
    int type = TOK_PNG; /* without a type: the output type, PNG here */
    switch (P->tok.kind) {
    case TOK_PNG: case TOK_PPM: case TOK_PGM: case TOK_SYS:
    case TOK_GIF: case TOK_TGA: case TOK_JPEG: case TOK_TIFF: case TOK_EXR: case TOK_HDR:
        type = P->tok.kind;
        lang_advance(P);
        break;
    case TOK_IFF:
        lang_error(P, "'%s' image files are not supported yet (png, ppm, pgm, gif, tga, jpeg, "
                      "tiff, exr and hdr are)",
                   lang_kind_name(P->tok.kind));
    default: break;
    }
    if (!str_starts(P))
        lang_error(P, "image file name (a string) expected in image_map");
    Token at = P->tok;
    const char *name = str_parse(P);
    MapSpec *s = lang_tmp_alloc(P, sizeof *s);
    memset(s, 0, sizeof *s);
    for (;;) {
        if (lang_accept(P, TOK_GAMMA)) {
            if (lang_accept(P, TOK_SRGB)) {
                s->gamma = -1.0;
            } else {
                Token gt = P->tok;
                s->gamma = expr_float(P);
                if (!(s->gamma > 0.0))
                    lang_error_at(P, &gt, PT_ERR_PARSE, "image gamma must be positive");
            }
        } else if (lang_accept(P, TOK_PREMULTIPLIED)) {
            s->premultiplied = expr_float(P) != 0.0;
            s->premult_given = true;
        } else {
            break;
        }
    }
    int map_type = 0, interp = 0;
    bool once = false;
    for (;;) {
        Token mt = P->tok;
        if (lang_accept(P, TOK_MAP_TYPE)) {
            Token vt = P->tok;
            double v = expr_float(P);
            if (v != 0.0 && v != 1.0 && v != 2.0 && v != 5.0)
                lang_error_at(P, &vt, PT_ERR_PARSE,
                              "map_type %g is not supported (0 planar, 1 spherical, 2 "
                              "cylindrical and 5 torus are)",
                              v);
            map_type = (int)v;
        } else if (lang_accept(P, TOK_ONCE)) {
            once = true;
        } else if (lang_accept(P, TOK_INTERPOLATE)) {
            Token vt = P->tok;
            double v = expr_float(P);
            if (v != 0.0 && v != 2.0 && v != 4.0)
                lang_error_at(P, &vt, PT_ERR_PARSE, "interpolate must be 0, 2 or 4");
            interp = (int)v;
        } else if (lang_accept(P, TOK_FILTER)) {
            parse_palette_mod(P, s, true);
        } else if (lang_accept(P, TOK_TRANSMIT)) {
            parse_palette_mod(P, s, false);
        } else if (P->tok.kind == TOK_GAMMA || P->tok.kind == TOK_PREMULTIPLIED) {
            lang_error_at(P, &mt, PT_ERR_PARSE, "'%s' must come right after the file name",
                          lang_kind_name(mt.kind));
        } else {
            break;
        }
    }
    lang_expect_close(P, '}', "image_map", &open);
    char path[4096];
    if (!lang_find_file(P, &at, name, path, sizeof path))
        lang_error_at(P, &at, PT_ERR_PARSE, "cannot open image '%s'", name);
    ImageMap *m = load(P, &at, name, path, type, s);
    m->map_type = map_type;
    m->interpolate = interp;
    m->once = once;
    (void)kw;
    p->kind = PIG_IMAGE;
    p->trans = NULL;
    p->image = m;
}
