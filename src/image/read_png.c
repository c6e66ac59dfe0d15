/* read_png.c — image input stage: PNG files for image_map, through libpng.
 * Every PNG colour type and depth: grey, grey+alpha, RGB, RGBA at 8 or 16
 * bits, palettes at 1 to 8 bits (kept as indices as well, for image_map's
 * `filter N` and `transmit N`), tRNS transparency. */
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include "image/imread.h"
#include "util/alloc.h"

typedef struct ReadCtx {
    char *msg;
    size_t n;
} ReadCtx;

static void read_fail(png_structp png, png_const_charp m)
{
    ReadCtx *c = png_get_error_ptr(png);
    snprintf(c->msg, c->n, "%s", m);
    png_longjmp(png, 1);
}

static void read_warn(png_structp png, png_const_charp m)
{
    (void)png;
    (void)m;
}

void imread_free(Imread *im)
{
    pt_free(im->rgba);
    pt_free(im->index);
    im->rgba = NULL;
    im->index = NULL;
}

/* The rows, once the header is read; libpng errors longjmp past this
 * frame to the setjmp in imread_png (no local here is live across it). */
static __attribute__((noinline)) int read_rows(png_structp png, png_infop info, Imread *im,
                                               unsigned char *row, char *msg, size_t n)
{
    int w = im->width, h = im->height;
    int ct = png_get_color_type(png, info);
    int bits = png_get_bit_depth(png, info);
    int ch = png_get_channels(png, info);
    png_colorp pal = NULL;
    int npal = 0;
    png_bytep trans = NULL;
    int ntrans = 0;
    if (ct == PNG_COLOR_TYPE_PALETTE) {
        png_get_PLTE(png, info, &pal, &npal);
        if (png_get_valid(png, info, PNG_INFO_tRNS))
            png_get_tRNS(png, info, &trans, &ntrans, NULL);
        im->n_palette = npal;
    }
    double maxv = bits == 16 ? 65535.0 : 255.0;
    for (int y = 0; y < h; y++) {
        png_read_row(png, row, NULL);
        float *o = im->rgba + (size_t)y * (size_t)w * 4;
        for (int x = 0; x < w; x++, o += 4) {
            if (ct == PNG_COLOR_TYPE_PALETTE) {
                int k = row[x];
                if (k >= npal) {
                    snprintf(msg, n, "palette index %d out of range", k);
                    return -1;
                }
                im->index[(size_t)y * (size_t)w + (size_t)x] = (unsigned char)k;
                o[0] = pal[k].red / 255.0f;
                o[1] = pal[k].green / 255.0f;
                o[2] = pal[k].blue / 255.0f;
                o[3] = k < ntrans ? trans[k] / 255.0f : 1.0f;
                continue;
            }
            double s[4] = {0, 0, 0, 1};
            for (int c = 0; c < ch && c < 4; c++) {
                size_t at = (size_t)(x * ch + c);
                unsigned v = bits == 16 ? (unsigned)(row[2 * at] << 8 | row[2 * at + 1]) : row[at];
                s[c] = v / maxv;
            }
            o[0] = (float)s[0];
            o[1] = (float)s[1];
            o[2] = (float)s[2];
            o[3] = ch == 4 ? (float)s[3] : 1.0f;
        }
    }
    return 0;
}

int imread_png(const char *path, Imread *out, char *msg, size_t n)
{
    memset(out, 0, sizeof *out);
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        snprintf(msg, n, "cannot open");
        return -1;
    }
    unsigned char sig[8];
    if (fread(sig, 1, 8, fp) != 8 || png_sig_cmp(sig, 0, 8)) {
        fclose(fp);
        snprintf(msg, n, "not a PNG file");
        return -1;
    }
    ReadCtx ctx = {msg, n};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, read_fail, read_warn);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        if (png)
            png_destroy_read_struct(&png, NULL, NULL);
        fclose(fp);
        snprintf(msg, n, "out of memory");
        return -1;
    }
    unsigned char *volatile row = NULL;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(fp);
        pt_free(row);
        imread_free(out);
        return -1;
    }
    png_init_io(png, fp);
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    int ct = png_get_color_type(png, info);
    if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) {
        png_error(png, "interlaced PNG files are not supported");
    }
    if (ct == PNG_COLOR_TYPE_PALETTE) {
        png_set_packing(png); /* one index per byte */
    } else {
        png_set_expand_gray_1_2_4_to_8(png);
        if (png_get_valid(png, info, PNG_INFO_tRNS))
            png_set_tRNS_to_alpha(png);
        png_set_gray_to_rgb(png);
    }
    out->has_alpha = (ct & PNG_COLOR_MASK_ALPHA) || png_get_valid(png, info, PNG_INFO_tRNS);
    if (png_get_valid(png, info, PNG_INFO_sRGB)) {
        out->gamma = IMREAD_GAMMA_SRGB;
    } else if (png_get_valid(png, info, PNG_INFO_gAMA)) {
        double g = 0;
        png_get_gAMA(png, info, &g);
        if (g > 0) {
            out->gamma = IMREAD_GAMMA_POWER;
            out->power = 1.0 / g;
        }
    }
    png_read_update_info(png, info);
    out->width = (int)png_get_image_width(png, info);
    out->height = (int)png_get_image_height(png, info);
    size_t np = (size_t)out->width * (size_t)out->height;
    out->rgba = pt_malloc(np * 4 * sizeof *out->rgba);
    if (ct == PNG_COLOR_TYPE_PALETTE)
        out->index = pt_malloc(np ? np : 1);
    row = pt_malloc(png_get_rowbytes(png, info) + 1);
    if (!out->rgba || !row || (ct == PNG_COLOR_TYPE_PALETTE && !out->index)) {
        png_error(png, "out of memory");
    }
    int rc = read_rows(png, info, out, row, msg, n);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(fp);
    pt_free(row);
    if (rc)
        imread_free(out);
    return rc;
}
