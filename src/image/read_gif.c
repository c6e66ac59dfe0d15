/* read_gif.c — image input stage: GIF files (87a and 89a) for image_map,
 * decoded here (no library).  As POV-Ray 3.7 uses them (measured): the
 * first image of the file only, at its own size; its local palette, else
 * the global one; the palette index of each pixel kept for image_map's
 * `filter N` / `transmit N`; the transparent index of an 89a graphic
 * control extension before the image gives alpha 0.
 *
 * The image data is variable-length-code LZW (Welch, "A Technique for
 * High-Performance Data Compression", IEEE Computer 17(6), 1984), in the
 * GIF form: codes of 3 to 12 bits packed from the low bit up, a clear code
 * and an end code after the literals, the code width growing by one when
 * the table fills its width (GIF89a specification, CompuServe 1990,
 * appendix F). */
#include <stdio.h>
#include <string.h>

#include "image/imread.h"
#include "util/alloc.h"

#define GIF_MAX_CODES 4096 /* 12-bit codes */
/* Most pixels one byte of LZW data can stand for: codes are at least 2
 * bits wide and stand for at most GIF_MAX_CODES pixels each. */
#define GIF_LZW_PER_BYTE (4 * GIF_MAX_CODES)

static unsigned get16(const unsigned char *p)
{
    return (unsigned)p[0] | (unsigned)p[1] << 8;
}

/* The file and a read position. */
typedef struct GifIn {
    const unsigned char *d;
    size_t len, at;
} GifIn;

static int need(const GifIn *g, size_t k)
{
    return g->len - g->at >= k;
}

/* Skips a chain of data sub-blocks (each a length byte and that many
 * bytes, ended by a 0 length).  0, or -1 at the end of the file. */
static int skip_blocks(GifIn *g)
{
    for (;;) {
        if (!need(g, 1))
            return -1;
        size_t k = g->d[g->at++];
        if (k == 0)
            return 0;
        if (!need(g, k))
            return -1;
        g->at += k;
    }
}

/* The LZW decoder's state. */
typedef struct Lzw {
    unsigned short prefix[GIF_MAX_CODES];
    unsigned char suffix[GIF_MAX_CODES], first[GIF_MAX_CODES];
    unsigned char stack[GIF_MAX_CODES];
} Lzw;

/* Decodes the image data of np pixels (its sub-blocks at g->at, the
 * minimum code size already read) into idx[0..np).  0, or -1 with a
 * message for a truncated or corrupt stream. */
static int lzw_decode(GifIn *g, int min_size, unsigned char *idx, size_t np, char *msg, size_t n)
{
    static const char *trunc = "truncated GIF file";
    Lzw *z = pt_malloc(sizeof *z);
    if (!z) {
        snprintf(msg, n, "out of memory");
        return -1;
    }
    const unsigned clear = 1u << min_size, end = clear + 1;
    unsigned size = (unsigned)min_size + 1, next = end + 1;
    int prev = -1;
    unsigned long bitbuf = 0;
    unsigned nbits = 0;
    size_t block = 0;   /* bytes left in the current sub-block */
    bool ended = false; /* the 0-length block seen */
    size_t out = 0;
    int rc = -1;
    for (unsigned c = 0; c < clear; c++) {
        z->suffix[c] = z->first[c] = (unsigned char)c;
        z->prefix[c] = 0;
    }
    for (;;) {
        while (nbits < size) {
            if (block == 0) {
                if (ended || !need(g, 1)) {
                    if (out == np) { /* every pixel there, only the end code missing */
                        rc = 0;
                        goto done;
                    }
                    snprintf(msg, n, "%s", ended ? "GIF image data ends early" : trunc);
                    goto done;
                }
                block = g->d[g->at++];
                if (block == 0) {
                    ended = true;
                    continue;
                }
                if (!need(g, block)) {
                    snprintf(msg, n, "%s", trunc);
                    goto done;
                }
            }
            bitbuf |= (unsigned long)g->d[g->at++] << nbits;
            nbits += 8;
            block--;
        }
        unsigned code = (unsigned)(bitbuf & ((1ul << size) - 1));
        bitbuf >>= size;
        nbits -= size;
        if (code == clear) {
            size = (unsigned)min_size + 1;
            next = end + 1;
            prev = -1;
            continue;
        }
        if (code == end)
            break;
        unsigned cur = code;
        size_t sp = 0;
        if (prev < 0) {
            if (code >= clear) {
                snprintf(msg, n, "corrupt GIF data (LZW code %u before any literal)", code);
                goto done;
            }
        } else if (code > next || (code == next && next >= GIF_MAX_CODES)) {
            snprintf(msg, n, "corrupt GIF data (LZW code %u out of range)", code);
            goto done;
        } else {
            if (code == next) { /* the string just being defined: prev + its first */
                z->stack[sp++] = z->first[prev];
                cur = (unsigned)prev;
            }
            if (next < GIF_MAX_CODES) {
                z->prefix[next] = (unsigned short)prev;
                z->first[next] = z->first[prev];
                z->suffix[next] = z->first[cur];
                next++;
                if (next == (1u << size) && size < 12)
                    size++;
            }
        }
        /* The string of cur, last byte first; entries point to lower ones. */
        while (cur >= clear) {
            z->stack[sp++] = z->suffix[cur];
            cur = z->prefix[cur];
        }
        z->stack[sp++] = (unsigned char)cur;
        while (sp > 0) {
            unsigned char v = z->stack[--sp];
            if (out < np)
                idx[out++] = v;
        }
        prev = (int)code;
    }
    if (out < np) {
        snprintf(msg, n, "GIF image data ends early (%zu of %zu pixels)", out, np);
        goto done;
    }
    /* The rest of the image's sub-blocks. */
    if (!ended) {
        g->at += block;
        if (skip_blocks(g)) {
            snprintf(msg, n, "%s", trunc);
            goto done;
        }
    }
    rc = 0;
done:
    pt_free(z);
    return rc;
}

/* After the file is in memory: the screen descriptor, the blocks up to
 * the first image, and that image. */
static int gif_parse(GifIn *g, Imread *out, char *msg, size_t n)
{
    static const char *trunc = "truncated GIF file";
    const unsigned char *d = g->d;
    if (g->len < 6 || (memcmp(d, "GIF87a", 6) && memcmp(d, "GIF89a", 6))) {
        snprintf(msg, n, "not a GIF file");
        return -1;
    }
    g->at = 6;
    if (!need(g, 7)) {
        snprintf(msg, n, "%s", trunc);
        return -1;
    }
    unsigned flags = d[10];
    g->at = 13;
    const unsigned char *pal = NULL;
    int npal = 0;
    if (flags & 0x80) {
        npal = 2 << (flags & 7);
        if (!need(g, (size_t)npal * 3)) {
            snprintf(msg, n, "%s", trunc);
            return -1;
        }
        pal = d + g->at;
        g->at += (size_t)npal * 3;
    }
    int transparent = -1;
    for (;;) {
        if (!need(g, 1)) {
            snprintf(msg, n, "%s", trunc);
            return -1;
        }
        unsigned b = d[g->at++];
        if (b == 0x2c)
            break;
        if (b == 0x3b) {
            snprintf(msg, n, "GIF file has no image");
            return -1;
        }
        if (b != 0x21) {
            snprintf(msg, n, "corrupt GIF file (block type 0x%02x)", b);
            return -1;
        }
        if (!need(g, 1)) {
            snprintf(msg, n, "%s", trunc);
            return -1;
        }
        unsigned label = d[g->at++];
        if (label == 0xf9 && need(g, 5) && d[g->at] == 4)
            transparent = (d[g->at + 1] & 1) ? d[g->at + 4] : -1;
        if (skip_blocks(g)) {
            snprintf(msg, n, "%s", trunc);
            return -1;
        }
    }
    /* Image descriptor: left, top, width, height, flags. */
    if (!need(g, 9)) {
        snprintf(msg, n, "%s", trunc);
        return -1;
    }
    long w = (long)get16(d + g->at + 4), h = (long)get16(d + g->at + 6);
    unsigned iflags = d[g->at + 8];
    g->at += 9;
    if (iflags & 0x80) {
        npal = 2 << (iflags & 7);
        if (!need(g, (size_t)npal * 3)) {
            snprintf(msg, n, "%s", trunc);
            return -1;
        }
        pal = d + g->at;
        g->at += (size_t)npal * 3;
    }
    if (!pal) {
        snprintf(msg, n, "GIF image without a palette");
        return -1;
    }
    if (!need(g, 1)) {
        snprintf(msg, n, "%s", trunc);
        return -1;
    }
    int min_size = d[g->at++];
    if (min_size < 1 || min_size > 8) {
        snprintf(msg, n, "corrupt GIF data (LZW minimum code size %d)", min_size);
        return -1;
    }
    if (imread_alloc_pixels(out, w, h, g->len - g->at, GIF_LZW_PER_BYTE, true, msg, n))
        return -1;
    size_t np = (size_t)w * (size_t)h;
    /* Decoded in file order into rgba's memory, then spread over rows. */
    unsigned char *seq = (unsigned char *)out->rgba;
    if (lzw_decode(g, min_size, seq, np, msg, n)) {
        imread_free(out);
        return -1;
    }
    /* Row of each file-order row: interlaced files store every 8th row
     * from 0, every 8th from 4, every 4th from 2, every 2nd from 1. */
    static const int start[4] = {0, 4, 2, 1}, step[4] = {8, 8, 4, 2};
    size_t r = 0;
    for (int pass = 0; pass < ((iflags & 0x40) ? 4 : 1); pass++) {
        int s0 = (iflags & 0x40) ? start[pass] : 0, st = (iflags & 0x40) ? step[pass] : 1;
        for (long y = s0; y < h; y += st, r++)
            memcpy(out->index + (size_t)y * (size_t)w, seq + r * (size_t)w, (size_t)w);
    }
    for (size_t i = np; i-- > 0;) {
        int k = out->index[i];
        if (k >= npal) {
            snprintf(msg, n, "palette index %d out of range (%d colours)", k, npal);
            imread_free(out);
            return -1;
        }
        float *o = out->rgba + 4 * i;
        o[0] = pal[3 * k] / 255.0f;
        o[1] = pal[3 * k + 1] / 255.0f;
        o[2] = pal[3 * k + 2] / 255.0f;
        o[3] = k == transparent ? 0.0f : 1.0f;
    }
    out->n_palette = npal;
    out->has_alpha = transparent >= 0;
    return 0;
}

int imread_gif_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n)
{
    memset(out, 0, sizeof *out);
    GifIn g = {d, len, 0};
    return gif_parse(&g, out, msg, n);
}

int imread_gif(const char *path, Imread *out, char *msg, size_t n)
{
    return imread_file_with(path, imread_gif_bytes, out, msg, n);
}
