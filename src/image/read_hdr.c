/* read_hdr.c — image input stage: Radiance RGBE files (.hdr, .pic) for
 * image_map, decoded here (no library).
 *
 * Format (G. Ward, "Real Pixels", Graphics Gems II, 1991, and Radiance's
 * color.c): a text header from "#?" to an empty line, a resolution line,
 * then scanlines of 4-byte pixels R, G, B mantissas and a shared
 * exponent E.  A scanline is flat, flat with the old run-length form (a
 * pixel 1, 1, 1, k repeats the one before k times, k << 8 for a second
 * repeat in a row, and so on), or, when it starts with 2, 2 and its width
 * (8 to 32767 pixels), four run-length coded component planes.
 *
 * As POV-Ray 3.7 reads it (measured): only the -Y N +X M orientation
 * (rows top to bottom, left to right; others are refused here); EXPOSURE
 * lines are ignored; a channel is (mantissa + 1/2) 2^(E - 136), also when
 * the mantissas are not normalised, and a pixel with E = 0 is black.
 * XYZE files (FORMAT=32-bit_rle_xyze) are refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/imread.h"
#include "util/alloc.h"

/* Most pixels one byte of data can stand for; beyond any real file (the
 * new run-length form gives 16 at most, the old one 64 without a
 * repeated repeat), so a short file cannot ask for a large image. */
#define HDR_PER_BYTE 256
/* New-style run-length scanlines have widths in this range. */
#define HDR_RLE_MIN 8
#define HDR_RLE_MAX 0x7fff

typedef struct HdrIn {
    const unsigned char *d;
    size_t len, at;
} HdrIn;

/* The next header line (without its newline) in line[0..cap); false at
 * the end of the file.  A longer line is cut to fit. */
static bool next_line(HdrIn *h, char *line, size_t cap)
{
    if (h->at >= h->len)
        return false;
    size_t k = 0;
    while (h->at < h->len && h->d[h->at] != '\n') {
        if (k + 1 < cap)
            line[k++] = (char)h->d[h->at];
        h->at++;
    }
    line[k] = '\0';
    if (h->at >= h->len)
        return false; /* no newline: the header never ends */
    h->at++;
    return true;
}

/* One scanline of w RGBE pixels into rgbe[0..4w).  0, or -1 with a
 * message. */
static int read_scanline(HdrIn *h, unsigned char *rgbe, long w, char *msg, size_t n)
{
    static const char *trunc = "truncated HDR file";
    if (h->len - h->at < 4) {
        snprintf(msg, n, "%s", trunc);
        return -1;
    }
    const unsigned char *p = h->d + h->at;
    if (w >= HDR_RLE_MIN && w <= HDR_RLE_MAX && p[0] == 2 && p[1] == 2 && !(p[2] & 0x80)) {
        long sw = (long)p[2] << 8 | p[3];
        if (sw != w) {
            snprintf(msg, n, "corrupt HDR scanline (width %ld in an image %ld wide)", sw, w);
            return -1;
        }
        h->at += 4;
        for (int c = 0; c < 4; c++) {
            long x = 0;
            while (x < w) {
                if (h->at >= h->len) {
                    snprintf(msg, n, "%s", trunc);
                    return -1;
                }
                unsigned k = h->d[h->at++];
                bool run = k > 128;
                long count = run ? (long)k - 128 : (long)k;
                if (count == 0 || count > w - x) {
                    snprintf(msg, n, "corrupt HDR scanline (run of %ld at pixel %ld of %ld)", count,
                             x, w);
                    return -1;
                }
                size_t need = run ? 1 : (size_t)count;
                if (h->len - h->at < need) {
                    snprintf(msg, n, "%s", trunc);
                    return -1;
                }
                for (long i = 0; i < count; i++)
                    rgbe[4 * (x + i) + c] = h->d[h->at + (run ? 0 : (size_t)i)];
                h->at += need;
                x += count;
            }
        }
        return 0;
    }
    /* Flat, with the old run-length form. */
    long x = 0;
    unsigned shift = 0;
    while (x < w) {
        if (h->len - h->at < 4) {
            snprintf(msg, n, "%s", trunc);
            return -1;
        }
        p = h->d + h->at;
        h->at += 4;
        if (p[0] == 1 && p[1] == 1 && p[2] == 1) {
            if (x == 0 || shift > 16) {
                snprintf(msg, n, "corrupt HDR scanline (repeat %s)",
                         x == 0 ? "with no pixel before it" : "too long");
                return -1;
            }
            long count = (long)p[3] << shift;
            if (count > w - x) {
                snprintf(msg, n, "corrupt HDR scanline (repeat of %ld at pixel %ld of %ld)", count,
                         x, w);
                return -1;
            }
            for (long i = 0; i < count; i++, x++)
                memcpy(rgbe + 4 * x, rgbe + 4 * (x - 1), 4);
            shift += 8;
            continue;
        }
        memcpy(rgbe + 4 * x, p, 4);
        x++;
        shift = 0;
    }
    return 0;
}

/* A decimal number of 1 to 9 digits at *s, which moves past it. */
static bool number(const char **s, long *v)
{
    const char *p = *s;
    long k = 0;
    int digits = 0;
    while (*p >= '0' && *p <= '9' && digits < 10) {
        k = k * 10 + (*p++ - '0');
        digits++;
    }
    if (digits == 0 || digits > 9)
        return false;
    *v = k;
    *s = p;
    return true;
}

/* The resolution line "-Y N +X M" (single spaces, as Radiance writes it;
 * trailing spaces allowed): N rows, M columns. */
static bool resolution(const char *line, long *rows, long *cols)
{
    const char *p = line;
    if (strncmp(p, "-Y ", 3))
        return false;
    p += 3;
    if (!number(&p, rows) || strncmp(p, " +X ", 4))
        return false;
    p += 4;
    if (!number(&p, cols))
        return false;
    while (*p == ' ')
        p++;
    return *p == '\0';
}

/* After the file is in memory: header, resolution, scanlines. */
static int hdr_parse(HdrIn *h, Imread *out, char *msg, size_t n)
{
    char line[256];
    if (h->len < 2 || h->d[0] != '#' || h->d[1] != '?') {
        snprintf(msg, n, "not a Radiance HDR file");
        return -1;
    }
    for (;;) {
        if (!next_line(h, line, sizeof line)) {
            snprintf(msg, n, "truncated HDR file");
            return -1;
        }
        if (line[0] == '\0')
            break;
        if (!strncmp(line, "FORMAT=", 7) && strcmp(line + 7, "32-bit_rle_rgbe")) {
            snprintf(msg, n, "HDR format '%.40s' is not supported (32-bit_rle_rgbe is)", line + 7);
            return -1;
        }
    }
    if (!next_line(h, line, sizeof line)) {
        snprintf(msg, n, "truncated HDR file");
        return -1;
    }
    long w = 0, ht = 0;
    if (!resolution(line, &ht, &w)) {
        snprintf(msg, n, "HDR orientation '%.40s' is not supported (-Y N +X M is)", line);
        return -1;
    }
    if (imread_alloc_pixels(out, w, ht, h->len - h->at, HDR_PER_BYTE, false, msg, n))
        return -1;
    unsigned char *rgbe = pt_malloc((size_t)w * 4);
    if (!rgbe) {
        imread_free(out);
        snprintf(msg, n, "out of memory");
        return -1;
    }
    for (long y = 0; y < ht; y++) {
        if (read_scanline(h, rgbe, w, msg, n)) {
            pt_free(rgbe);
            imread_free(out);
            return -1;
        }
        float *o = out->rgba + (size_t)y * (size_t)w * 4;
        for (long x = 0; x < w; x++, o += 4) {
            const unsigned char *p = rgbe + 4 * x;
            for (int c = 0; c < 3; c++)
                o[c] = p[3] ? (float)ldexp(p[c] + 0.5, p[3] - 136) : 0.0f;
            o[3] = 1.0f;
        }
    }
    pt_free(rgbe);
    return 0;
}

int imread_hdr_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n)
{
    memset(out, 0, sizeof *out);
    HdrIn h = {d, len, 0};
    return hdr_parse(&h, out, msg, n);
}

int imread_hdr(const char *path, Imread *out, char *msg, size_t n)
{
    return imread_file_with(path, imread_hdr_bytes, out, msg, n);
}
