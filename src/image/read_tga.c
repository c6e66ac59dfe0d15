/* read_tga.c — image input stage: Truevision TGA files for image_map,
 * decoded here (no library).  Image types 1, 2, 3 (colour-mapped,
 * true-colour, grey) and their run-length forms 9, 10, 11.
 *
 * Samples as POV-Ray 3.7 reads them (measured with hand-made files):
 * - 8 bits: a grey level, or in types 1 and 9 an index into the colour
 *   map, which is kept for image_map's `filter N` / `transmit N`;
 * - 15 and 16 bits: 5 bits a channel (x-r-g-b), each taken as the 8-bit
 *   value v << 3 (31 reads as 248/255, not 1); at 16 bits the top bit is
 *   alpha (0 transparent), whatever the descriptor says; grey files of 16
 *   bits are read the same way;
 * - 24 bits B, G, R; 32 bits B, G, R, A (straight alpha);
 * - descriptor bit 5 set: the first row is the top one, else the bottom
 *   one; bit 4 (right-to-left) is ignored, as POV-Ray ignores it.
 * Colour-map entries (15, 16, 24 or 32 bits) are decoded like pixels. */
#include <stdio.h>
#include <string.h>

#include "image/imread.h"
#include "util/alloc.h"

#define TGA_HEADER 18
/* Most pixels one byte of run-length data can stand for: a run packet
 * of 128 pixels takes two bytes at least (header and one grey pixel). */
#define TGA_RLE_PER_BYTE 64

/* One TGA pixel or colour-map entry p of `bits` bits as RGBA in o. */
static void tga_decode(const unsigned char *p, int bits, float *o)
{
    switch (bits) {
    case 8:
        o[0] = o[1] = o[2] = p[0] / 255.0f;
        o[3] = 1.0f;
        break;
    case 15:
    case 16: {
        unsigned v = (unsigned)p[0] | (unsigned)p[1] << 8;
        o[0] = (float)(((v >> 10) & 31) << 3) / 255.0f;
        o[1] = (float)(((v >> 5) & 31) << 3) / 255.0f;
        o[2] = (float)((v & 31) << 3) / 255.0f;
        o[3] = bits == 16 && !(v & 0x8000) ? 0.0f : 1.0f;
        break;
    }
    default: /* 24, 32 */
        o[0] = p[2] / 255.0f;
        o[1] = p[1] / 255.0f;
        o[2] = p[0] / 255.0f;
        o[3] = bits == 32 ? p[3] / 255.0f : 1.0f;
        break;
    }
}

static unsigned get16(const unsigned char *p)
{
    return (unsigned)p[0] | (unsigned)p[1] << 8;
}

/* The decoding state: the file, the colour map as RGBA, the output. */
typedef struct TgaCtx {
    const unsigned char *d;
    size_t len, at;
    int type, bits, bpp; /* image type, bits and bytes per pixel */
    const float *map;    /* colour map entries (types 1, 9) */
    long map_first, map_len;
    Imread *im;
    bool top_first;
} TgaCtx;

/* Stores pixel number i (in file order) from the bytes at p.  0, or -1
 * with a message for an index outside the colour map. */
static int tga_store(TgaCtx *c, long i, const unsigned char *p, char *msg, size_t n)
{
    int w = c->im->width, h = c->im->height;
    long row = i / w, x = i % w;
    long y = c->top_first ? row : h - 1 - row;
    size_t at = (size_t)y * (size_t)w + (size_t)x;
    float *o = c->im->rgba + 4 * at;
    if (c->map) {
        long k = (long)p[0] - c->map_first;
        if (k < 0 || k >= c->map_len) {
            snprintf(msg, n, "colour-map index %d out of range", p[0]);
            return -1;
        }
        memcpy(o, c->map + 4 * k, 4 * sizeof *o);
        c->im->index[at] = (unsigned char)k;
        return 0;
    }
    tga_decode(p, c->bits, o);
    return 0;
}

/* The pixels, raw or run-length coded, from c->at on. */
static int tga_pixels(TgaCtx *c, char *msg, size_t n)
{
    long np = (long)c->im->width * c->im->height;
    size_t bpp = (size_t)c->bpp;
    if (c->type < 9) {
        if (c->len - c->at < (size_t)np * bpp) {
            snprintf(msg, n, "truncated TGA file");
            return -1;
        }
        for (long i = 0; i < np; i++)
            if (tga_store(c, i, c->d + c->at + (size_t)i * bpp, msg, n))
                return -1;
        return 0;
    }
    long i = 0;
    while (i < np) {
        if (c->at >= c->len) {
            snprintf(msg, n, "truncated TGA file");
            return -1;
        }
        unsigned head = c->d[c->at++];
        long count = (long)(head & 0x7f) + 1;
        if (count > np - i)
            count = np - i; /* a packet running past the image: the rest unused */
        bool run = head & 0x80;
        size_t need = run ? bpp : (size_t)count * bpp;
        if (c->len - c->at < need) {
            snprintf(msg, n, "truncated TGA file");
            return -1;
        }
        for (long k = 0; k < count; k++)
            if (tga_store(c, i + k, c->d + c->at + (run ? 0 : (size_t)k * bpp), msg, n))
                return -1;
        c->at += need;
        i += count;
    }
    return 0;
}

/* Reads the colour map of n_map entries of ebits bits at c->at into a
 * pt_malloc'd RGBA table (*map). */
static int tga_colour_map(TgaCtx *c, int ebits, float **map, char *msg, size_t n)
{
    size_t ebytes = (size_t)(ebits + 7) / 8;
    size_t need = (size_t)c->map_len * ebytes;
    if (c->len - c->at < need) {
        snprintf(msg, n, "truncated TGA file");
        return -1;
    }
    *map = pt_malloc((size_t)(c->map_len > 0 ? c->map_len : 1) * 4 * sizeof **map);
    if (!*map) {
        snprintf(msg, n, "out of memory");
        return -1;
    }
    for (long k = 0; k < c->map_len; k++)
        tga_decode(c->d + c->at + (size_t)k * ebytes, ebits, *map + 4 * k);
    c->at += need;
    return 0;
}

/* After the file is in memory: the header, the colour map, the pixels. */
static int tga_parse(TgaCtx *c, Imread *out, char *msg, size_t n)
{
    const unsigned char *d = c->d;
    if (c->len < TGA_HEADER) {
        snprintf(msg, n, "truncated TGA file");
        return -1;
    }
    int id_len = d[0], map_type = d[1], type = d[2];
    c->map_first = (long)get16(d + 3);
    c->map_len = (long)get16(d + 5);
    int ebits = d[7];
    long w = (long)get16(d + 12), h = (long)get16(d + 14);
    int bits = d[16], desc = d[17];
    if (type != 1 && type != 2 && type != 3 && type != 9 && type != 10 && type != 11) {
        snprintf(msg, n,
                 "not a TGA file this reader knows (image type %d; 1, 2, 3, 9, 10 and "
                 "11 are read)",
                 type);
        return -1;
    }
    bool mapped = type == 1 || type == 9;
    if (map_type > 1 || (mapped && map_type != 1)) {
        snprintf(msg, n, "bad TGA header (colour-map type %d for image type %d)", map_type, type);
        return -1;
    }
    if (mapped ? bits != 8 : (bits != 8 && bits != 15 && bits != 16 && bits != 24 && bits != 32)) {
        snprintf(msg, n, "%d-bit pixels in a TGA file of image type %d are not supported", bits,
                 type);
        return -1;
    }
    if (map_type == 1 && ebits != 15 && ebits != 16 && ebits != 24 && ebits != 32) {
        snprintf(msg, n, "TGA colour-map entries of %d bits are not supported", ebits);
        return -1;
    }
    c->type = type;
    c->bits = bits;
    c->bpp = (bits + 7) / 8;
    c->top_first = desc & 0x20;
    c->at = TGA_HEADER + (size_t)id_len;
    if (c->at > c->len) {
        snprintf(msg, n, "truncated TGA file");
        return -1;
    }
    float *map = NULL;
    if (map_type == 1 && tga_colour_map(c, ebits, &map, msg, n))
        return -1;
    if (!mapped) {
        pt_free(map); /* a map a true-colour file carries is not used */
        map = NULL;
    }
    c->map = map;
    size_t avail = c->len - c->at;
    unsigned per_byte = type >= 9 ? TGA_RLE_PER_BYTE : 1;
    if (imread_alloc_pixels(out, w, h, avail, per_byte, mapped, msg, n)) {
        pt_free(map);
        return -1;
    }
    c->im = out;
    int rc = tga_pixels(c, msg, n);
    if (mapped) {
        out->n_palette = (int)(c->map_len < 256 ? c->map_len : 256);
        out->has_alpha = ebits == 16 || ebits == 32;
    } else {
        out->has_alpha = bits == 16 || bits == 32;
    }
    pt_free(map);
    if (rc)
        imread_free(out);
    return rc;
}

int imread_tga_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n)
{
    memset(out, 0, sizeof *out);
    TgaCtx c;
    memset(&c, 0, sizeof c);
    c.d = d;
    c.len = len;
    return tga_parse(&c, out, msg, n);
}

int imread_tga(const char *path, Imread *out, char *msg, size_t n)
{
    return imread_file_with(path, imread_tga_bytes, out, msg, n);
}
