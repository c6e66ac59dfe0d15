/* test_imgfmt.c — unit tests of the built-in image_map decoders
 * (src/image/read_tga.c, read_gif.c, read_hdr.c, and read_jpeg.c when
 * built with libjpeg): tiny files written
 * here with values worked out by hand from the conventions measured on
 * POV-Ray 3.7 (see each reader's head comment); the exact error messages
 * for truncated, corrupt and unsupported files; every file of
 * tests/imgfmt/corpus/ (made by make-corpus.sh with netpbm and
 * OpenImageIO) and the scenes' image_map_card files cut at many lengths
 * and with bytes flipped at random (a clean error or an image, never a
 * crash); and, when the OpenImageIO module is built, every pixel of each
 * of those files against the module's decode. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image/imread.h"

#include "check.h"

typedef int (*ReadFn)(const char *, Imread *, char *, size_t);

static int near(double a, double b)
{
    return fabs(a - b) < 1e-6;
}

/* Pixel (x, y) of im against r, g, b, a (8-bit values / 255 unless the
 * caller divides). */
static void expect_px(const Imread *im, int x, int y, double r, double g, double b, double a,
                      const char *what)
{
    const float *p = im->rgba + 4 * ((size_t)y * (size_t)im->width + (size_t)x);
    char m[240];
    snprintf(m, sizeof m, "%s: pixel (%d, %d) is %.6f %.6f %.6f %.6f, expected %.6f %.6f %.6f %.6f",
             what, x, y, p[0], p[1], p[2], p[3], r, g, b, a);
    check(near(p[0], r) && near(p[1], g) && near(p[2], b) && near(p[3], a), m);
}

/* Decodes d[0..n) with fn: the return code, the message in msg. */
static int read_bytes(ImreadBytesFn fn, const void *d, size_t n, Imread *im, char *msg, size_t mn)
{
    msg[0] = '\0';
    return fn(d, n, im, msg, mn);
}

/* fn must refuse d[0..n) with exactly the message want. */
static void expect_error(ImreadBytesFn fn, const void *d, size_t n, const char *want,
                         const char *what)
{
    Imread im;
    char msg[160], m[400];
    int rc = read_bytes(fn, d, n, &im, msg, sizeof msg);
    if (rc == 0)
        imread_free(&im);
    snprintf(m, sizeof m, "%s: got %s '%s', expected the error '%s'", what,
             rc ? "error" : "success", msg, want);
    check(rc != 0 && !strcmp(msg, want), m);
}

/* An 18-byte TGA header. */
static size_t tga_head(unsigned char *h, int map_type, int type, int map_first, int map_len,
                       int map_bits, int w, int ht, int bits, int desc)
{
    memset(h, 0, 18);
    h[1] = (unsigned char)map_type;
    h[2] = (unsigned char)type;
    h[3] = (unsigned char)map_first;
    h[4] = (unsigned char)(map_first >> 8);
    h[5] = (unsigned char)map_len;
    h[6] = (unsigned char)(map_len >> 8);
    h[7] = (unsigned char)map_bits;
    h[12] = (unsigned char)w;
    h[13] = (unsigned char)(w >> 8);
    h[14] = (unsigned char)ht;
    h[15] = (unsigned char)(ht >> 8);
    h[16] = (unsigned char)bits;
    h[17] = (unsigned char)desc;
    return 18;
}

static void test_tga(void)
{
    unsigned char f[256];
    Imread im;
    char msg[160];
    /* 2x2 true colour, bottom row first (descriptor bit 5 clear): B, G, R. */
    size_t k = tga_head(f, 0, 2, 0, 0, 0, 2, 2, 24, 0);
    static const unsigned char bu[12] = {0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255};
    memcpy(f + k, bu, sizeof bu);
    if (read_bytes(imread_tga_bytes, f, k + sizeof bu, &im, msg, sizeof msg) == 0) {
        check(im.width == 2 && im.height == 2 && !im.has_alpha && !im.index, "24-bit header");
        expect_px(&im, 0, 1, 1, 0, 0, 1, "24-bit bottom-up: red bottom left");
        expect_px(&im, 1, 1, 0, 1, 0, 1, "24-bit bottom-up: green bottom right");
        expect_px(&im, 0, 0, 0, 0, 1, 1, "24-bit bottom-up: blue top left");
        expect_px(&im, 1, 0, 1, 1, 1, 1, "24-bit bottom-up: white top right");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* The same as type 10: a run of 3 red crossing the row, then a raw white
     * one; right-to-left (bit 4) is ignored as POV-Ray ignores it. */
    k = tga_head(f, 0, 10, 0, 0, 0, 2, 2, 24, 0x30);
    static const unsigned char rle[] = {0x82, 0, 0, 255, 0x00, 255, 255, 255};
    memcpy(f + k, rle, sizeof rle);
    if (read_bytes(imread_tga_bytes, f, k + sizeof rle, &im, msg, sizeof msg) == 0) {
        expect_px(&im, 0, 0, 1, 0, 0, 1, "RLE top-down: run");
        expect_px(&im, 1, 0, 1, 0, 0, 1, "RLE top-down: run");
        expect_px(&im, 0, 1, 1, 0, 0, 1, "RLE: run crosses rows");
        expect_px(&im, 1, 1, 1, 1, 1, 1, "RLE: raw packet");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* 32 bits: straight alpha. */
    k = tga_head(f, 0, 2, 0, 0, 0, 2, 1, 32, 0x28);
    static const unsigned char a32[] = {0, 0, 255, 128, 10, 20, 30, 0};
    memcpy(f + k, a32, sizeof a32);
    if (read_bytes(imread_tga_bytes, f, k + sizeof a32, &im, msg, sizeof msg) == 0) {
        check(im.has_alpha, "32-bit: alpha");
        expect_px(&im, 0, 0, 1, 0, 0, 128 / 255.0, "32-bit: red, alpha 128, not premultiplied");
        expect_px(&im, 1, 0, 30 / 255.0, 20 / 255.0, 10 / 255.0, 0, "32-bit: alpha 0");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* 16 bits: x-r-g-b 5 bits each, v << 3; the top bit is alpha.  15 bits:
     * the same without alpha. */
    for (int bits = 15; bits <= 16; bits++) {
        k = tga_head(f, 0, 2, 0, 0, 0, 2, 1, bits, 0x20);
        unsigned v0 = 0x8000u | 31u << 10 | 16u, v1 = 10u << 5;
        unsigned char d[4] = {(unsigned char)v0, (unsigned char)(v0 >> 8), (unsigned char)v1,
                              (unsigned char)(v1 >> 8)};
        memcpy(f + k, d, 4);
        if (read_bytes(imread_tga_bytes, f, k + 4, &im, msg, sizeof msg) == 0) {
            check(im.has_alpha == (bits == 16), "15/16 bits: alpha only at 16");
            expect_px(&im, 0, 0, 248 / 255.0, 0, 128 / 255.0, 1, "15/16 bits: 31 is 248");
            expect_px(&im, 1, 0, 0, 80 / 255.0, 0, bits == 16 ? 0 : 1, "15/16 bits: alpha bit");
            imread_free(&im);
        } else {
            check(0, msg);
        }
    }
    /* Colour-mapped, the map starting at entry 2 (index 2 is its first
     * entry), 24-bit entries; raw (type 1) and RLE (type 9). */
    for (int type = 1; type <= 9; type += 8) {
        k = tga_head(f, 1, type, 2, 3, 24, 3, 1, 8, 0x20);
        static const unsigned char map[9] = {255, 0, 0, 0, 255, 0, 0, 0, 255}; /* blue green red */
        memcpy(f + k, map, 9);
        k += 9;
        if (type == 1) {
            f[k++] = 4;
            f[k++] = 2;
            f[k++] = 3;
        } else {
            f[k++] = 0x80; /* a run of one */
            f[k++] = 4;
            f[k++] = 0x01; /* two raw */
            f[k++] = 2;
            f[k++] = 3;
        }
        if (read_bytes(imread_tga_bytes, f, k, &im, msg, sizeof msg) == 0) {
            check(im.index && im.n_palette == 3 && !im.has_alpha, "colour map header");
            check(im.index && im.index[0] == 2 && im.index[1] == 0 && im.index[2] == 1,
                  "colour map: entries kept as indices");
            expect_px(&im, 0, 0, 1, 0, 0, 1, "colour map: index 4 is the third entry");
            expect_px(&im, 1, 0, 0, 0, 1, 1, "colour map: index 2 the first");
            imread_free(&im);
        } else {
            check(0, msg);
        }
    }
    /* Grey, raw and RLE, with an image ID to skip. */
    k = tga_head(f, 0, 11, 0, 0, 0, 3, 1, 8, 0x20);
    f[0] = 3;
    memcpy(f + k, "abc", 3);
    k += 3;
    f[k++] = 0x81;
    f[k++] = 51;
    f[k++] = 0x00;
    f[k++] = 255;
    if (read_bytes(imread_tga_bytes, f, k, &im, msg, sizeof msg) == 0) {
        expect_px(&im, 0, 0, 0.2, 0.2, 0.2, 1, "RLE grey with an ID: run");
        expect_px(&im, 1, 0, 0.2, 0.2, 0.2, 1, "RLE grey: run");
        expect_px(&im, 2, 0, 1, 1, 1, 1, "RLE grey: raw");
        imread_free(&im);
    } else {
        check(0, msg);
    }

    /* Errors. */
    k = tga_head(f, 0, 2, 0, 0, 0, 2, 2, 24, 0);
    expect_error(imread_tga_bytes, f, 10, "truncated TGA file", "TGA: short header");
    expect_error(imread_tga_bytes, f, k + 11, "truncated TGA file", "TGA: one byte short");
    f[2] = 10;
    f[k] = 0x83;
    expect_error(imread_tga_bytes, f, k + 3, "truncated TGA file", "TGA: RLE run short");
    f[2] = 32;
    expect_error(imread_tga_bytes, f, k + 12,
                 "not a TGA file this reader knows (image type 32; 1, 2, 3, 9, 10 and 11 are read)",
                 "TGA: type 32");
    f[2] = 2;
    f[16] = 12;
    expect_error(imread_tga_bytes, f, k + 12,
                 "12-bit pixels in a TGA file of image type 2 are not supported", "TGA: 12 bits");
    k = tga_head(f, 0, 2, 0, 0, 0, 0, 2, 24, 0);
    expect_error(imread_tga_bytes, f, k + 12, "empty image (0 x 2)", "TGA: width 0");
    k = tga_head(f, 0, 10, 0, 0, 0, 65535, 65535, 24, 0);
    expect_error(imread_tga_bytes, f, k + 12, "image too large (65535 x 65535)", "TGA: huge");
    k = tga_head(f, 0, 10, 0, 0, 0, 4000, 4000, 24, 0);
    expect_error(imread_tga_bytes, f, k + 12,
                 "truncated file (4000 x 4000 pixels in 12 bytes of data)",
                 "TGA: more pixels than the data can hold");
    k = tga_head(f, 1, 1, 0, 2, 24, 2, 1, 8, 0);
    memset(f + k, 0, 6);
    f[k + 6] = 1;
    f[k + 7] = 2;
    expect_error(imread_tga_bytes, f, k + 8, "colour-map index 2 out of range",
                 "TGA: index past the map");
    k = tga_head(f, 0, 1, 0, 2, 24, 2, 1, 8, 0);
    expect_error(imread_tga_bytes, f, k + 8, "bad TGA header (colour-map type 0 for image type 1)",
                 "TGA: colour-mapped without a map");
    k = tga_head(f, 1, 1, 0, 2, 8, 2, 1, 8, 0);
    expect_error(imread_tga_bytes, f, k + 8, "TGA colour-map entries of 8 bits are not supported",
                 "TGA: 8-bit map entries");
}

/* A 2x1 GIF89a: palette red, green; red transparent (netpbm's ppmtogif). */
static const unsigned char GIF_2X1[] = {
    0x47, 0x49, 0x46, 0x38, 0x39, 0x61, 0x02, 0x00, 0x01, 0x00, 0x80, 0x00, 0x00, 0xff, 0x00,
    0x00, 0x00, 0xff, 0x00, 0x21, 0xf9, 0x04, 0x01, 0x00, 0x00, 0x00, 0x00, 0x2c, 0x00, 0x00,
    0x00, 0x00, 0x02, 0x00, 0x01, 0x00, 0x00, 0x02, 0x02, 0x44, 0x0a, 0x00, 0x3b};

/* Appends the sub-blocks of an LZW stream that holds the literals px[0..n)
 * with min code size 2, a clear code before every second literal so that
 * the codes stay 3 bits wide ("uncompressed" GIF data). */
static size_t gif_literals(unsigned char *o, const unsigned char *px, size_t n)
{
    unsigned long acc = 0;
    unsigned nb = 0;
    unsigned char data[256];
    size_t dn = 0;
    for (size_t i = 0; i <= n; i++) {
        unsigned codes[2];
        int nc = 0;
        if (i == n) {
            codes[nc++] = 5; /* end */
        } else {
            if (i % 2 == 0)
                codes[nc++] = 4; /* clear */
            codes[nc++] = px[i];
        }
        for (int c = 0; c < nc; c++) {
            acc |= (unsigned long)codes[c] << nb;
            nb += 3;
            while (nb >= 8) {
                data[dn++] = (unsigned char)acc;
                acc >>= 8;
                nb -= 8;
            }
        }
    }
    if (nb)
        data[dn++] = (unsigned char)acc;
    size_t k = 0;
    o[k++] = 2; /* minimum code size */
    o[k++] = (unsigned char)dn;
    memcpy(o + k, data, dn);
    k += dn;
    o[k++] = 0;
    return k;
}

static void test_gif(void)
{
    Imread im;
    char msg[160];
    if (read_bytes(imread_gif_bytes, GIF_2X1, sizeof GIF_2X1, &im, msg, sizeof msg) == 0) {
        check(im.width == 2 && im.height == 1 && im.has_alpha && im.index && im.n_palette == 2,
              "GIF 2x1: header, transparent index, palette");
        expect_px(&im, 0, 0, 1, 0, 0, 0, "GIF: transparent red");
        expect_px(&im, 1, 0, 0, 1, 0, 1, "GIF: green");
        check(im.index[0] == 0 && im.index[1] == 1, "GIF: indices");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* 87a, 1x5, interlaced, 4-colour local palette (no global one), two
     * extension blocks to skip; rows in file order 0, 4, 2, 1, 3 hold
     * indices 0, 1, 2, 3, 0. */
    unsigned char f[256];
    size_t k = 0;
    memcpy(f, "GIF87a\x01\x00\x05\x00\x00\x00\x00", 13);
    k = 13;
    memcpy(f + k,
           "\x21\xfe\x03"
           "abc\x00",
           7); /* a comment */
    k += 7;
    memcpy(f + k, "\x21\x01\x02xy\x01z\x00", 8); /* plain text, two sub-blocks */
    k += 8;
    static const unsigned char desc[10] = {0x2c, 0, 0, 0, 0, 1, 0, 5, 0, 0xc1};
    memcpy(f + k, desc, 10);
    k += 10;
    static const unsigned char pal[12] = {0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255};
    memcpy(f + k, pal, 12);
    k += 12;
    static const unsigned char lit[5] = {0, 1, 2, 3, 0};
    k += gif_literals(f + k, lit, 5);
    f[k++] = 0x3b;
    if (read_bytes(imread_gif_bytes, f, k, &im, msg, sizeof msg) == 0) {
        check(im.width == 1 && im.height == 5 && !im.has_alpha && im.n_palette == 4,
              "interlaced GIF header");
        static const int rowidx[5] = {0, 3, 2, 0, 1}; /* row y holds this index */
        int ok = 1;
        for (int y = 0; y < 5; y++)
            ok &= im.index[y] == rowidx[y];
        check(ok, "interlaced GIF: rows in pass order");
        expect_px(&im, 0, 4, 1, 0, 0, 1, "interlaced GIF: row 4 is the second stored");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* Errors. */
    expect_error(imread_gif_bytes, "GIF88a", 6, "not a GIF file", "GIF: signature");
    expect_error(imread_gif_bytes, GIF_2X1, 30, "truncated GIF file", "GIF: cut in the descriptor");
    expect_error(imread_gif_bytes, GIF_2X1, 41, "truncated GIF file", "GIF: cut in the data");
    unsigned char g[sizeof GIF_2X1];
    memcpy(g, GIF_2X1, sizeof g);
    g[19] = 0x3b;
    expect_error(imread_gif_bytes, g, 20, "GIF file has no image", "GIF: trailer first");
    g[19] = 0x99;
    expect_error(imread_gif_bytes, g, sizeof g, "corrupt GIF file (block type 0x99)",
                 "GIF: bad block");
    memcpy(g, GIF_2X1, sizeof g);
    g[37] = 9;
    expect_error(imread_gif_bytes, g, sizeof g, "corrupt GIF data (LZW minimum code size 9)",
                 "GIF: code size");
    memcpy(g, GIF_2X1, sizeof g);
    g[39] = 0x07; /* first code 7: not a literal nor clear */
    expect_error(imread_gif_bytes, g, sizeof g, "corrupt GIF data (LZW code 7 before any literal)",
                 "GIF: first code");
    memcpy(g, GIF_2X1, sizeof g);
    g[10] = 0; /* no global palette: the image has none */
    memmove(g + 13, g + 19, sizeof g - 19);
    expect_error(imread_gif_bytes, g, sizeof g - 6, "GIF image without a palette",
                 "GIF: no palette");
    /* Index 3 in a 2-colour palette. */
    memcpy(f, GIF_2X1, 13);
    memcpy(f + 13, GIF_2X1 + 13, 6);
    k = 19;
    memcpy(f + k, "\x2c\0\0\0\0\x02\0\x01\0\0", 10);
    k += 10;
    static const unsigned char bad[2] = {1, 3};
    k += gif_literals(f + k, bad, 2);
    f[k++] = 0x3b;
    expect_error(imread_gif_bytes, f, k, "palette index 3 out of range (2 colours)", "GIF: index");
    /* The end code after 1 of 2 pixels. */
    k = 29;
    k += gif_literals(f + k, bad, 1);
    f[k++] = 0x3b;
    expect_error(imread_gif_bytes, f, k, "GIF image data ends early (1 of 2 pixels)",
                 "GIF: short data");
}

/* The Radiance header and resolution line of a w x h file. */
static size_t hdr_head(unsigned char *f, const char *res)
{
    int k = snprintf((char *)f, 200, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=4\n\n%s\n", res);
    return (size_t)k;
}

static void test_hdr(void)
{
    unsigned char f[400];
    Imread im;
    char msg[160];
    /* Flat 2x1: (128, 64, 0, 129) and (200, 100, 50, 127).  A channel is
     * (m + 1/2) 2^(e - 136); EXPOSURE is ignored. */
    size_t k = hdr_head(f, "-Y 1 +X 2");
    static const unsigned char px[8] = {128, 64, 0, 129, 200, 100, 50, 127};
    memcpy(f + k, px, 8);
    if (read_bytes(imread_hdr_bytes, f, k + 8, &im, msg, sizeof msg) == 0) {
        check(!im.has_alpha && !im.index && im.gamma == IMREAD_GAMMA_NONE, "HDR: no alpha");
        expect_px(&im, 0, 0, 128.5 / 128, 64.5 / 128, 0.5 / 128, 1, "HDR flat: e 129");
        expect_px(&im, 1, 0, 200.5 / 512, 100.5 / 512, 50.5 / 512, 1, "HDR flat: e 127");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* 8x2 new-style: row 0 runs, row 1 literals; the old form in row 2
     * would not be allowed (8 wide: new form needed only when marked). */
    k = hdr_head(f, "-Y 2 +X 8");
    static const unsigned char rows[] = {
        2,    2,   0, 8,                                           /* row 0 */
        0x88, 100,                                                 /* R: a run of 8 */
        0x84, 50,  4, 1, 2, 3, 4,                                  /* G: a run of 4, 4 literals */
        0x88, 0,                                                   /* B */
        0x88, 128,                                                 /* E */
        2,    2,   0, 8,                                           /* row 1 */
        8,    1,   2, 3, 4, 5, 6, 7, 8, 0x88, 0, 0x88, 0, 0x88, 0, /* E 0: black */
    };
    memcpy(f + k, rows, sizeof rows);
    if (read_bytes(imread_hdr_bytes, f, k + sizeof rows, &im, msg, sizeof msg) == 0) {
        check(im.width == 8 && im.height == 2, "HDR RLE: size");
        expect_px(&im, 0, 0, 100.5 / 256, 50.5 / 256, 0.5 / 256, 1, "HDR RLE: run");
        expect_px(&im, 6, 0, 100.5 / 256, 3.5 / 256, 0.5 / 256, 1, "HDR RLE: literal");
        expect_px(&im, 5, 1, 0, 0, 0, 1, "HDR RLE: e 0 is black");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* Old-style repeats: a pixel, repeat 2, then 1 << 8 would be too long. */
    k = hdr_head(f, "-Y 1 +X 4");
    static const unsigned char old[] = {10, 20, 30, 130, 1, 1, 1, 2, 40, 50, 60, 128};
    memcpy(f + k, old, sizeof old);
    if (read_bytes(imread_hdr_bytes, f, k + sizeof old, &im, msg, sizeof msg) == 0) {
        expect_px(&im, 2, 0, 10.5 / 64, 20.5 / 64, 30.5 / 64, 1, "HDR old RLE: repeat");
        expect_px(&im, 3, 0, 40.5 / 256, 50.5 / 256, 60.5 / 256, 1, "HDR old RLE: after");
        imread_free(&im);
    } else {
        check(0, msg);
    }
    /* Errors. */
    expect_error(imread_hdr_bytes, "P6\n", 3, "not a Radiance HDR file", "HDR: signature");
    k = hdr_head(f, "-Y 1 +X 2");
    expect_error(imread_hdr_bytes, f, 20, "truncated HDR file", "HDR: header cut");
    expect_error(imread_hdr_bytes, f, k + 7, "truncated HDR file", "HDR: pixels cut");
    k = hdr_head(f, "+Y 1 +X 2");
    expect_error(imread_hdr_bytes, f, k + 8,
                 "HDR orientation '+Y 1 +X 2' is not supported (-Y N +X M is)", "HDR: +Y");
    k = hdr_head(f, "-Y 1 +X 2 junk");
    expect_error(imread_hdr_bytes, f, k + 8,
                 "HDR orientation '-Y 1 +X 2 junk' is not supported (-Y N +X M is)",
                 "HDR: trailing junk");
    k = hdr_head(f, "-Y 1 +X 12345678901");
    expect_error(imread_hdr_bytes, f, k + 8,
                 "HDR orientation '-Y 1 +X 12345678901' is not supported (-Y N +X M is)",
                 "HDR: 11 digits");
    k = (size_t)snprintf((char *)f, 200, "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 2\n");
    expect_error(imread_hdr_bytes, f, k + 8,
                 "HDR format '32-bit_rle_xyze' is not supported (32-bit_rle_rgbe is)", "HDR: XYZE");
    k = hdr_head(f, "-Y 1 +X 8");
    static const unsigned char badrun[] = {2, 2, 0, 8, 0x89, 1};
    memcpy(f + k, badrun, sizeof badrun);
    expect_error(imread_hdr_bytes, f, k + sizeof badrun,
                 "corrupt HDR scanline (run of 9 at pixel 0 of 8)", "HDR: run too long");
    static const unsigned char badw[] = {2, 2, 0, 9};
    memcpy(f + k, badw, sizeof badw);
    expect_error(imread_hdr_bytes, f, k + sizeof badw,
                 "corrupt HDR scanline (width 9 in an image 8 wide)", "HDR: scanline width");
    k = hdr_head(f, "-Y 1 +X 2");
    static const unsigned char rep0[] = {1, 1, 1, 1, 1, 1, 1, 1};
    memcpy(f + k, rep0, sizeof rep0);
    expect_error(imread_hdr_bytes, f, k + 8,
                 "corrupt HDR scanline (repeat with no pixel before it)", "HDR: repeat first");
    k = hdr_head(f, "-Y 100000 +X 100000");
    expect_error(imread_hdr_bytes, f, k + 8, "image too large (100000 x 100000)", "HDR: huge");
}

/* The corpus: file name (under tests/imgfmt/corpus/ unless it starts with
 * "scenes/") and its reader. */
static const struct {
    const char *name;
    ReadFn fn;
    char kind; /* 't' TGA, 'g' GIF, 'h' HDR, 'j' JPEG */
    ImreadBytesFn bytes;
} CORPUS[] = {
    {"card.gif", imread_gif, 'g', imread_gif_bytes},
    {"card_interlaced.gif", imread_gif, 'g', imread_gif_bytes},
    {"card_oiio.gif", imread_gif, 'g', imread_gif_bytes},
    {"card_transparent.gif", imread_gif, 'g', imread_gif_bytes},
    {"noise.gif", imread_gif, 'g', imread_gif_bytes},
    {"noise_interlaced.gif", imread_gif, 'g', imread_gif_bytes},
    {"card_oiio.tga", imread_tga, 't', imread_tga_bytes},
    {"card_raw24.tga", imread_tga, 't', imread_tga_bytes},
    {"card_rle24.tga", imread_tga, 't', imread_tga_bytes},
    {"card_raw_cmap.tga", imread_tga, 't', imread_tga_bytes},
    {"card_rle_cmap.tga", imread_tga, 't', imread_tga_bytes},
    {"card_raw_grey.tga", imread_tga, 't', imread_tga_bytes},
    {"card_rle_grey.tga", imread_tga, 't', imread_tga_bytes},
    {"noise_rle24.tga", imread_tga, 't', imread_tga_bytes},
    {"noise_oiio_rle.tga", imread_tga, 't', imread_tga_bytes},
    {"card.hdr", imread_hdr, 'h', imread_hdr_bytes},
    {"noise.hdr", imread_hdr, 'h', imread_hdr_bytes},
    {"flat.hdr", imread_hdr, 'h', imread_hdr_bytes},
    {"oldrle.hdr", imread_hdr, 'h', imread_hdr_bytes},
    {"scenes/image_map_card.gif", imread_gif, 'g', imread_gif_bytes},
    {"scenes/image_map_card.tga", imread_tga, 't', imread_tga_bytes},
    {"scenes/image_map_card.hdr", imread_hdr, 'h', imread_hdr_bytes},
#ifdef PT_HAVE_LIBJPEG
    {"card.jpg", imread_jpeg, 'j', imread_jpeg_bytes},
    {"card_grey.jpg", imread_jpeg, 'j', imread_jpeg_bytes},
    {"noise444.jpg", imread_jpeg, 'j', imread_jpeg_bytes},
    {"noise_progressive.jpg", imread_jpeg, 'j', imread_jpeg_bytes},
    {"scenes/image_map_card.jpg", imread_jpeg, 'j', imread_jpeg_bytes},
#endif
};

static void corpus_path(char *p, size_t n, const char *name)
{
    const char *srcdir = getenv("srcdir");
    if (!strncmp(name, "scenes/", 7))
        snprintf(p, n, "%s/%s", srcdir ? srcdir : ".", name);
    else
        snprintf(p, n, "%s/tests/imgfmt/corpus/%s", srcdir ? srcdir : ".", name);
}

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *d = len > 0 ? malloc((size_t)len) : NULL;
    if (d && fread(d, 1, (size_t)len, f) != (size_t)len) {
        free(d);
        d = NULL;
    }
    fclose(f);
    *n = d ? (size_t)len : 0;
    return d;
}

/* A decode that succeeded must describe a whole image. */
static int sane(const Imread *im)
{
    if (im->width <= 0 || im->height <= 0 || !im->rgba)
        return 0;
    size_t np = (size_t)im->width * (size_t)im->height;
    for (size_t i = 0; i < 4 * np; i++)
        if (!isfinite(im->rgba[i]) || im->rgba[i] < 0)
            return 0;
    if (im->index)
        for (size_t i = 0; i < np; i++)
            if (im->index[i] >= im->n_palette)
                return 0;
    return 1;
}

/* Every corpus file read whole from its file, then cut short (every
 * length for files up to 4000 bytes, ~4000 lengths for larger ones) and with random bytes changed:
 * each decode ends in an error with a message or in a sane image. */
static void test_damage(void)
{
    unsigned long seed = 20261223;
    int bad = 0, decodes = 0;
    for (size_t c = 0; c < sizeof CORPUS / sizeof CORPUS[0]; c++) {
        char path[1024];
        corpus_path(path, sizeof path, CORPUS[c].name);
        size_t n;
        unsigned char *d = slurp(path, &n);
        if (!d) {
            char m[1100];
            snprintf(m, sizeof m, "cannot read %s", path);
            check(0, m);
            continue;
        }
        Imread whole;
        char wmsg[160], m[1300];
        int wrc = CORPUS[c].fn(path, &whole, wmsg, sizeof wmsg);
        snprintf(m, sizeof m, "%s: %s", CORPUS[c].name, wrc ? wmsg : "read");
        check(wrc == 0 && sane(&whole), m);
        if (wrc == 0)
            imread_free(&whole);
        size_t step = n / 4000 + 1;
        for (size_t cut = 0; cut < n; cut += step) {
            Imread im;
            char msg[160];
            int rc = read_bytes(CORPUS[c].bytes, d, cut, &im, msg, sizeof msg);
            decodes++;
            if (rc == 0) {
                bad += !sane(&im);
                imread_free(&im);
            } else {
                bad += msg[0] == '\0';
            }
        }
        unsigned char *e = malloc(n);
        for (int trial = 0; e && trial < 300; trial++) {
            memcpy(e, d, n);
            int flips = 1 + trial % 4;
            for (int k = 0; k < flips; k++) {
                seed = seed * 6364136223846793005ul + 1442695040888963407ul;
                size_t at = (size_t)(seed >> 33) % n;
                /* Mostly in the first 64 bytes, where the headers are. */
                if (trial % 2 == 0 && n > 64)
                    at %= 64;
                e[at] ^= (unsigned char)(1u << ((seed >> 20) & 7));
            }
            Imread im;
            char msg[160];
            int rc = read_bytes(CORPUS[c].bytes, e, n, &im, msg, sizeof msg);
            decodes++;
            if (rc == 0) {
                bad += !sane(&im);
                imread_free(&im);
            } else {
                bad += msg[0] == '\0';
            }
        }
        free(e);
        free(d);
    }
    char m[120];
    snprintf(m, sizeof m, "damaged files: %d of %d decodes neither a clean error nor sane", bad,
             decodes);
    check(bad == 0, m);
}

/* HDR: the module decodes mantissa * 2^(e - 136); ours adds half a step,
 * the same for the three channels of a pixel: d a power of two with
 * ours / d - 1/2 a whole mantissa (black pixels: both 0). */
static int hdr_matches(const float *ours, const float *theirs)
{
    double d = ours[0] - theirs[0];
    if (d == 0.0)
        return ours[0] == 0 && ours[1] == 0 && ours[2] == 0 && theirs[1] == 0 && theirs[2] == 0;
    int e;
    if (frexp(d, &e) != 0.5)
        return 0;
    for (int c = 0; c < 3; c++) {
        if ((double)ours[c] - theirs[c] != d)
            return 0;
        double m = ours[c] / d * 0.5 - 0.5; /* d is half a step: m = ours / (2 d) - 1/2 */
        if (m != floor(m) || m < 0 || m > 255)
            return 0;
    }
    return 1;
}

/* a and b equal or neighbouring floats: OpenImageIO turns an 8-bit v
 * into v * (1/255.f), rounded twice; the built-in readers (like the PNG
 * one) into v / 255.f, rounded once, which can be one float step away. */
static int ulp1(float a, float b)
{
    return a == b || nextafterf(a, b) == b;
}

/* Each corpus file against the OpenImageIO module's decode: every
 * channel equal to a float step (GIF: the transparent pixels' alpha,
 * their colour unspecified; HDR: see hdr_matches).  oldrle.hdr is left
 * out: OpenImageIO 2.4 reads no old-style run-length scanlines (POV-Ray
 * does, and decodes that file as test_hdr's hand-made one says). */
static void test_against_oiio(void)
{
    if (access("povtrace_oiio.so", R_OK) != 0) {
        printf("SKIP: no povtrace_oiio.so here: the decodes are not compared with OpenImageIO's\n");
        return;
    }
    setenv("POVTRACE_OIIO_MODULE", "./povtrace_oiio.so", 1);
    for (size_t c = 0; c < sizeof CORPUS / sizeof CORPUS[0]; c++) {
        char path[1024], msg[160], m[1400];
        if (!strcmp(CORPUS[c].name, "oldrle.hdr"))
            continue;
        corpus_path(path, sizeof path, CORPUS[c].name);
        Imread a, b;
        int ra = CORPUS[c].fn(path, &a, msg, sizeof msg);
        if (ra) {
            snprintf(m, sizeof m, "%s: %s", CORPUS[c].name, msg);
            check(0, m);
            continue;
        }
        int rb = imread_oiio(path, &b, msg, sizeof msg);
        if (rb) {
            snprintf(m, sizeof m, "%s through OpenImageIO: %s", CORPUS[c].name, msg);
            check(0, m);
            imread_free(&a);
            continue;
        }
        size_t np = (size_t)a.width * (size_t)a.height, off = 0;
        int same_size = a.width == b.width && a.height == b.height;
        for (size_t i = 0; same_size && i < np; i++) {
            const float *p = a.rgba + 4 * i, *q = b.rgba + 4 * i;
            int ok;
            if (CORPUS[c].kind == 'h')
                ok = hdr_matches(p, q) && p[3] == 1 && q[3] == 1;
            else if (CORPUS[c].kind == 'g' && q[3] == 0)
                ok = p[3] == 0;
            else
                ok = ulp1(p[0], q[0]) && ulp1(p[1], q[1]) && ulp1(p[2], q[2]) && ulp1(p[3], q[3]);
            off += !ok;
        }
        snprintf(m, sizeof m, "%s: %d x %d, %zu of %zu pixels differ from OpenImageIO's decode",
                 CORPUS[c].name, a.width, a.height, same_size ? off : np, np);
        check(same_size && off == 0, m);
        imread_free(&a);
        imread_free(&b);
    }
}

#ifdef PT_HAVE_LIBJPEG
/* JPEG through libjpeg: the messages for a file that is not one and for
 * one cut in its data (libjpeg pads it with grey and warns; we refuse). */
static void test_jpeg(void)
{
    char path[1024];
    corpus_path(path, sizeof path, "card.jpg");
    size_t n;
    unsigned char *d = slurp(path, &n);
    if (!d) {
        check(0, "cannot read card.jpg");
        return;
    }
    expect_error(imread_jpeg_bytes, "\xff\xd9", 2, "not a JPEG file", "JPEG: signature");
    expect_error(imread_jpeg_bytes, d, n - 300, "truncated JPEG file", "JPEG: data cut");
    expect_error(imread_jpeg_bytes, d, 100, "JPEG datastream contains no image",
                 "JPEG: header cut (libjpeg's message)");
    free(d);
}
#endif

int main(void)
{
    test_tga();
    test_gif();
    test_hdr();
#ifdef PT_HAVE_LIBJPEG
    test_jpeg();
#else
    printf("SKIP: povtrace built without libjpeg: JPEG goes through the OpenImageIO module\n");
#endif
    test_damage();
    {
        Imread im;
        char msg[160];
        int rc = imread_tga("/nonexistent/x.tga", &im, msg, sizeof msg);
        check(rc != 0 && !strcmp(msg, "cannot open"), "a missing file: 'cannot open'");
    }
    test_against_oiio();
    printf("test_imgfmt: %d checks, %d failures\n", checks, failures);
    return failures != 0;
}
