/* read_ppm.c — image input stage: PPM and PGM files for image_map (binary
 * P5/P6 and ASCII P2/P3, maxval up to 65535).  They carry no gamma
 * information (IMREAD_GAMMA_NONE). */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "image/imread.h"
#include "util/alloc.h"

/* The next header number, skipping white space and # comments; -1 at a
 * malformed header. */
static long header_number(FILE *fp)
{
    int c;
    for (;;) {
        c = getc(fp);
        if (c == '#')
            while (c != '\n' && c != EOF)
                c = getc(fp);
        else if (!isspace(c))
            break;
    }
    if (!isdigit(c))
        return -1;
    long v = 0;
    while (isdigit(c)) {
        v = v * 10 + (c - '0');
        if (v > 1000000000L)
            return -1;
        c = getc(fp);
    }
    return v; /* the single white space after the number is consumed */
}

int imread_ppm(const char *path, Imread *out, char *msg, size_t n)
{
    memset(out, 0, sizeof *out);
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        snprintf(msg, n, "cannot open");
        return -1;
    }
    int kind = 0;
    if (getc(fp) != 'P' || (kind = getc(fp)) < '2' || kind > '6' || kind == '4') {
        fclose(fp);
        snprintf(msg, n, "not a PPM or PGM file");
        return -1;
    }
    long w = header_number(fp), h = header_number(fp), maxv = header_number(fp);
    if (w <= 0 || h <= 0 || maxv <= 0 || maxv > 65535 || w > 100000 || h > 100000) {
        fclose(fp);
        snprintf(msg, n, "bad PPM header");
        return -1;
    }
    int ch = (kind == '3' || kind == '6') ? 3 : 1;
    bool ascii = kind == '2' || kind == '3';
    out->width = (int)w;
    out->height = (int)h;
    out->rgba = pt_malloc((size_t)w * (size_t)h * 4 * sizeof *out->rgba);
    if (!out->rgba) {
        fclose(fp);
        snprintf(msg, n, "out of memory");
        return -1;
    }
    for (long i = 0; i < w * h; i++) {
        double s[3];
        for (int c = 0; c < ch; c++) {
            long v;
            if (ascii) {
                v = header_number(fp);
            } else if (maxv > 255) {
                int hi = getc(fp), lo = getc(fp);
                v = (hi == EOF || lo == EOF) ? -1 : (hi << 8 | lo);
            } else {
                int b = getc(fp);
                v = b == EOF ? -1 : b;
            }
            if (v < 0 || v > maxv) {
                fclose(fp);
                imread_free(out);
                snprintf(msg, n, "truncated or bad PPM data");
                return -1;
            }
            s[c] = (double)v / (double)maxv;
        }
        float *o = out->rgba + 4 * i;
        o[0] = (float)s[0];
        o[1] = (float)s[ch == 3 ? 1 : 0];
        o[2] = (float)s[ch == 3 ? 2 : 0];
        o[3] = 1.0f;
    }
    fclose(fp);
    return 0;
}
