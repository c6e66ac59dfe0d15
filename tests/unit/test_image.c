/* test_image.c — image output stage tests: gamma encoding and quantisation
 * against bytes written by POV-Ray 3.7.0.10, alpha handling, and PNG/PPM
 * round trips read back with libpng.
 *
 * Where the expected values come from: each table below was produced by
 * rendering a row of flat squares (orthographic camera, one pixel per box,
 * `pigment { rgb V } finish { ambient 1 diffuse 0 }`, `-A`) with
 *   povray -D -GA +W24 +H1 -A +Iscene.pov +Oout.png [options]
 * and decoding out.png's pixel bytes (python3 zlib/struct).  The alpha table
 * used boxes with `rgbt <c,c,c,t>` over `background { rgbt <0,0,1,0.5> }`;
 * the buffer values are the premultiplied composite of the two box faces
 * over that background, worked out by hand (P' = (1-t)c + tP,
 * A' = (1-t) + tA per face).
 */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image/image.h"
#include "povtrace.h"

static int failures, checks;

#define CHECK(cond, ...)                                                      \
    do {                                                                      \
        checks++;                                                             \
        if (!(cond)) {                                                        \
            failures++;                                                       \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);                       \
            printf(__VA_ARGS__);                                              \
            printf("\n");                                                     \
        }                                                                     \
    } while (0)

#define NV 24
static const float VALUES[NV] = {
    0, 0.0005f, 0.001f, 0.002f, 0.0031308f, 0.004f, 0.01f, 0.02f,
    0.05f, 0.1f, 0.18f, 0.2f, 0.25f, 0.3f, 0.4f, 0.5f,
    0.6f, 0.7f, 0.8f, 0.9f, 0.95f, 0.99f, 1, 1.5f};

/* povray ... (assumed_gamma 1.0, default File_Gamma = sRGB) */
static const unsigned SRGB8[NV] = {0,   2,   3,   7,   10,  13,  25,  39,
                                   63,  89,  118, 124, 137, 149, 170, 188,
                                   203, 218, 231, 243, 249, 254, 255, 255};
/* povray ... +FN16 */
static const unsigned SRGB16[NV] = {
    0,     423,   847,   1693,  2651,  3323,  6544,  9942,
    16240, 22884, 30235, 31754, 35199, 38261, 43593, 48192,
    52280, 55987, 59396, 62565, 64073, 65246, 65535, 65535};
/* povray ... File_Gamma=1.0 */
static const unsigned GAMMA1[NV] = {0,   0,   0,   1,   1,   1,   3,   5,
                                    13,  26,  46,  51,  64,  77,  102, 128,
                                    153, 179, 204, 230, 242, 252, 255, 255};
/* povray ... File_Gamma=2.2 */
static const unsigned GAMMA22[NV] = {0,   8,   11,  15,  19,  21,  31,  43,
                                     65,  90,  117, 123, 136, 148, 168, 186,
                                     202, 217, 230, 243, 249, 254, 255, 255};
/* povray ... with `assumed_gamma 2.2` in the scene, sRGB file */
static const unsigned WORK22[NV] = {0,   0,   0,   0,   0,   0,   0,   1,
                                    5,   19,  42,  48,  61,  75,  102, 128,
                                    154, 180, 205, 230, 243, 253, 255, 255};
/* povray ... +FN16 File_Gamma=1.8 */
static const unsigned GAMMA18_16[NV] = {
    0,     961,   1412,  2075,  2662,  3050,  5074,  7458,
    12407, 18236, 25278, 26801, 30339, 33573, 39391, 44590,
    49343, 53755, 57894, 61809, 63694, 65170, 65535, 65535};

#define NA 8
static const float ALPHA_BUF[NA][4] = {
    {0.5f, 0.5f, 0.5f, 1.0f},          {0.46875f, 0.46875f, 0.5f, 0.96875f},
    {0.375f, 0.375f, 0.5f, 0.875f},    {0.21875f, 0.21875f, 0.5f, 0.71875f},
    {0.0f, 0.0f, 0.5f, 0.5f},          {0.15f, 0.15f, 0.275f, 0.875f},
    {0.6f, 0.6f, 0.725f, 0.875f},      {0.75f, 0.75f, 0.875f, 0.875f}};
/* povray ... +UA File_Gamma=1.0 (straight alpha) */
static const unsigned ALPHA_G1[NA][4] = {
    {128, 128, 128, 255}, {123, 123, 132, 247}, {109, 109, 146, 223},
    {78, 78, 177, 183},   {0, 0, 255, 128},     {44, 44, 80, 223},
    {175, 175, 211, 223}, {219, 219, 255, 223}};
/* povray ... +UA (sRGB) */
static const unsigned ALPHA_SRGB[NA][4] = {
    {188, 188, 188, 255}, {185, 185, 190, 247}, {175, 175, 199, 223},
    {150, 150, 217, 183}, {0, 0, 255, 128},     {115, 115, 152, 223},
    {216, 216, 235, 223}, {238, 238, 255, 223}};
/* povray ... -UA File_Gamma=1.0 (colour composited over black) */
static const unsigned NOALPHA_G1[NA][3] = {
    {128, 128, 128}, {120, 120, 128}, {96, 96, 128},    {56, 56, 128},
    {0, 0, 128},     {38, 38, 70},    {153, 153, 185}, {191, 191, 223}};

static void grey(float px[4], float v)
{
    px[0] = px[1] = px[2] = v;
    px[3] = 1.0f;
}

static void check_table(const char *name, double wg, double fg, int bits,
                        const unsigned *expect)
{
    PtOptions o;
    ImageEncoder enc;
    pt_options_default(&o);
    o.file_gamma = fg;
    o.bits_per_channel = bits;
    image_encoder_init(&enc, wg, &o);
    int bad = 0;
    for (int i = 0; i < NV; i++) {
        float px[4];
        unsigned s[4];
        grey(px, VALUES[i]);
        image_encode_pixel(&enc, px, s);
        CHECK(s[0] == expect[i] && s[1] == expect[i] && s[2] == expect[i],
              "%s: value %g -> %u, POV-Ray wrote %u", name, VALUES[i], s[0],
              expect[i]);
        bad += s[0] != expect[i];
    }
    printf("%s: %d/%d values equal to POV-Ray's bytes\n", name, NV - bad, NV);
}

static void check_alpha(void)
{
    PtOptions o;
    ImageEncoder enc;
    unsigned s[4];
    int bad = 0;

    pt_options_default(&o);
    o.output_alpha = 1;
    o.file_gamma = 1.0;
    image_encoder_init(&enc, 1.0, &o);
    for (int i = 0; i < NA; i++) {
        image_encode_pixel(&enc, ALPHA_BUF[i], s);
        for (int c = 0; c < 4; c++) {
            CHECK(s[c] == ALPHA_G1[i][c], "alpha gamma1 px %d ch %d: %u != %u",
                  i, c, s[c], ALPHA_G1[i][c]);
            bad += s[c] != ALPHA_G1[i][c];
        }
    }
    o.file_gamma = 0.0;
    image_encoder_init(&enc, 1.0, &o);
    for (int i = 0; i < NA; i++) {
        image_encode_pixel(&enc, ALPHA_BUF[i], s);
        for (int c = 0; c < 4; c++) {
            CHECK(s[c] == ALPHA_SRGB[i][c], "alpha sRGB px %d ch %d: %u != %u",
                  i, c, s[c], ALPHA_SRGB[i][c]);
            bad += s[c] != ALPHA_SRGB[i][c];
        }
    }
    o.output_alpha = 0;
    o.file_gamma = 1.0;
    image_encoder_init(&enc, 1.0, &o);
    for (int i = 0; i < NA; i++) {
        image_encode_pixel(&enc, ALPHA_BUF[i], s);
        for (int c = 0; c < 3; c++) {
            CHECK(s[c] == NOALPHA_G1[i][c], "-UA px %d ch %d: %u != %u", i, c,
                  s[c], NOALPHA_G1[i][c]);
            bad += s[c] != NOALPHA_G1[i][c];
        }
    }
    /* Fully transparent: colour 0, alpha 0 (POV-Ray writes 0,0,0,0). */
    {
        const float clear[4] = {0.3f, 0.3f, 0.3f, 0.0f};
        o.output_alpha = 1;
        image_encoder_init(&enc, 1.0, &o);
        image_encode_pixel(&enc, clear, s);
        CHECK(s[0] == 0 && s[3] == 0, "alpha 0 gives %u,%u", s[0], s[3]);
    }
    printf("alpha: %d samples, %d differ from POV-Ray's\n", NA * 11, bad);
}

/* image_encoder_tabulate's table must give the computed encoding's samples
 * exactly: at the floats around every threshold, and at seeded random
 * values (with straight alpha, which makes the buffer values doubles).
 * Once, over every float in [0, 1] (10^9 values, 25 s a configuration),
 * no sample differed for sRGB with assumed_gamma 1 and 2.2, File_Gamma
 * 2.2, assumed_gamma 2.2 with File_Gamma 1, a legacy scene, and 5 bits. */
static void check_lut_config(const char *name, double wg, double fg, int bits, int alpha)
{
    PtOptions o;
    ImageEncoder plain, lut;
    pt_options_default(&o);
    o.file_gamma = fg;
    o.bits_per_channel = bits;
    o.output_alpha = alpha;
    image_encoder_init(&plain, wg, &o);
    image_encoder_init(&lut, wg, &o);
    image_encoder_tabulate(&lut, 1u << 20);
    CHECK(lut.lut_maxval == lut.maxval, "%s: no table made", name);
    int bad = 0, n = 0;
    /* The floats around each threshold (a buffer without alpha holds
     * floats): the two below it and the two above. */
    ImageEncoder nolut = plain, tab = lut;
    nolut.alpha = tab.alpha = 0;
    for (unsigned b = 0; b < lut.lut_maxval; b++) {
        float f = nextafterf(nextafterf((float)lut.lut[b], 0.0f), 0.0f);
        for (int k = 0; k < 5; k++, f = nextafterf(f, 2.0f)) {
            float px[4] = {f, f, f, 1.0f};
            unsigned s1[4], s2[4];
            image_encode_pixel(&nolut, px, s1);
            image_encode_pixel(&tab, px, s2);
            bad += s1[0] != s2[0];
            n++;
        }
    }
    /* Doubles reach the table through straight alpha: colour / alpha. */
    unsigned long long x = 0x9e3779b97f4a7c15ull;
    for (int i = 0; i < 100000; i++) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        float a = (float)((x >> 40) + 1) / (float)(1u << 24);
        float c = (float)(x >> 16 & 0xffff) / 52428.0f * a; /* up to 1.25 a */
        float px[4] = {c, c * 0.5f, c * 0.25f, alpha ? a : 1.0f};
        unsigned s1[4], s2[4];
        image_encode_pixel(&plain, px, s1);
        image_encode_pixel(&lut, px, s2);
        for (int ch = 0; ch < (alpha ? 4 : 3); ch++)
            bad += s1[ch] != s2[ch];
        n++;
    }
    CHECK(bad == 0, "%s: %d of %d samples differ through the table", name, bad, n);
}

static void check_lut(void)
{
    check_lut_config("table sRGB", 1.0, 0.0, 8, 0);
    check_lut_config("table sRGB alpha", 1.0, 0.0, 8, 1);
    check_lut_config("table assumed_gamma 2.2", 2.2, 0.0, 8, 1);
    check_lut_config("table File_Gamma 2.2", 1.0, 2.2, 8, 0);
    check_lut_config("table File_Gamma 1.0", 1.0, 1.0, 8, 1);
    check_lut_config("table legacy", 0.0, 0.0, 8, 0);
    check_lut_config("table 5 bits", 1.0, 0.0, 5, 0);
    /* Too deep or too small: no table. */
    PtOptions o;
    ImageEncoder e;
    pt_options_default(&o);
    o.bits_per_channel = 16;
    image_encoder_init(&e, 1.0, &o);
    image_encoder_tabulate(&e, 1u << 20);
    CHECK(e.lut_maxval == 0, "16 bits tabulated");
    o.bits_per_channel = 8;
    image_encoder_init(&e, 1.0, &o);
    image_encoder_tabulate(&e, 16);
    CHECK(e.lut_maxval == 0, "a 4x4 image tabulated");
}

/* Read a PNG back with libpng; returns malloc'd 16-bit samples. */
static unsigned *read_png(const char *path, int *w, int *h, int *nch,
                          int *depth, double *gamma, int *srgb)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    png_structp png =
        png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    unsigned *out = NULL;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(fp);
        free(out);
        return NULL;
    }
    png_init_io(png, fp);
    png_read_info(png, info);
    *w = (int)png_get_image_width(png, info);
    *h = (int)png_get_image_height(png, info);
    *depth = png_get_bit_depth(png, info);
    *nch = png_get_channels(png, info);
    *gamma = 0;
    png_get_gAMA(png, info, gamma);
    int intent;
    *srgb = png_get_sRGB(png, info, &intent) != 0;
    size_t rb = png_get_rowbytes(png, info);
    unsigned char *row = malloc(rb);
    out = malloc(sizeof(unsigned) * (size_t)(*w) * (size_t)(*h) * (size_t)(*nch));
    for (int y = 0; y < *h; y++) {
        png_read_row(png, row, NULL);
        for (int i = 0; i < *w * *nch; i++)
            out[(size_t)y * (size_t)(*w * *nch) + (size_t)i] =
                *depth == 16 ? (unsigned)(row[2 * i] << 8 | row[2 * i + 1])
                             : row[i];
    }
    free(row);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(fp);
    return out;
}

static void check_png_roundtrip(const char *dir)
{
    char path[512];
    float buf[NV * 2 * 4];
    PtOptions o;
    PtError err;
    int w, h, nch, depth, srgb;
    double gamma;
    unsigned *px;

    for (int y = 0; y < 2; y++)
        for (int i = 0; i < NV; i++)
            grey(buf + (y * NV + i) * 4, VALUES[i]);

    /* 8-bit sRGB RGB */
    pt_options_default(&o);
    snprintf(path, sizeof path, "%s/rt8.png", dir);
    CHECK(pt_image_write(path, buf, NV, 2, 1.0, &o, &err) == PT_OK,
          "write %s: %s", path, err.text);
    px = read_png(path, &w, &h, &nch, &depth, &gamma, &srgb);
    CHECK(px != NULL, "read back %s", path);
    if (px) {
        CHECK(w == NV && h == 2 && nch == 3 && depth == 8,
              "8-bit header %dx%d ch %d depth %d", w, h, nch, depth);
        CHECK(srgb && gamma > 0.45454 && gamma < 0.45456,
              "sRGB chunk %d and gAMA %g (POV-Ray: sRGB + 45455)", srgb, gamma);
        int bad = 0;
        for (int i = 0; i < NV * 2; i++)
            bad += px[i * 3] != SRGB8[i % NV] || px[i * 3 + 2] != SRGB8[i % NV];
        CHECK(bad == 0, "8-bit round trip: %d pixels differ", bad);
        printf("png 8-bit round trip: %d pixels, %d differ\n", NV * 2, bad);
        free(px);
    }
    /* 16-bit, File_Gamma 1.8, alpha on (opaque) */
    o.bits_per_channel = 16;
    o.file_gamma = 1.8;
    o.output_alpha = 1;
    snprintf(path, sizeof path, "%s/rt16.png", dir);
    CHECK(pt_image_write(path, buf, NV, 2, 1.0, &o, &err) == PT_OK,
          "write %s: %s", path, err.text);
    px = read_png(path, &w, &h, &nch, &depth, &gamma, &srgb);
    CHECK(px != NULL, "read back %s", path);
    if (px) {
        CHECK(nch == 4 && depth == 16, "16-bit RGBA header ch %d depth %d",
              nch, depth);
        CHECK(!srgb && gamma > 0.5555 && gamma < 0.5556,
              "no sRGB chunk (%d), gAMA %g = 1/1.8", srgb, gamma);
        int bad = 0;
        for (int i = 0; i < NV * 2; i++)
            bad += px[i * 4] != GAMMA18_16[i % NV] || px[i * 4 + 3] != 65535;
        CHECK(bad == 0, "16-bit round trip: %d pixels differ", bad);
        printf("png 16-bit RGBA round trip: %d pixels, %d differ\n", NV * 2,
               bad);
        free(px);
    }
    unlink(path);
    snprintf(path, sizeof path, "%s/rt8.png", dir);
    unlink(path);
}

static void check_ppm_and_errors(const char *dir)
{
    char path[512];
    float buf[NV * 4];
    PtOptions o;
    PtError err;
    for (int i = 0; i < NV; i++)
        grey(buf + i * 4, VALUES[i]);
    pt_options_default(&o);
    o.format = PT_FMT_PPM;
    snprintf(path, sizeof path, "%s/rt.ppm", dir);
    CHECK(pt_image_write(path, buf, NV, 1, 1.0, &o, &err) == PT_OK,
          "write ppm: %s", err.text);
    FILE *fp = fopen(path, "rb");
    unsigned char data[128];
    size_t n = fp ? fread(data, 1, sizeof data, fp) : 0;
    if (fp)
        fclose(fp);
    const char *hdr = "P6\n24 1\n255\n";
    size_t hl = strlen(hdr);
    CHECK(n == hl + NV * 3 && memcmp(data, hdr, hl) == 0,
          "ppm size %zu and header", n);
    int bad = 0;
    for (int i = 0; i < NV && n == hl + NV * 3; i++)
        bad += data[hl + i * 3] != SRGB8[i];
    CHECK(bad == 0, "ppm: %d values differ", bad);
    printf("ppm: header and %d values checked\n", NV);
    unlink(path);

    pt_options_default(&o);
    CHECK(pt_image_write("/nonexistent-dir/x.png", buf, NV, 1, 1.0, &o,
                         &err) == PT_ERR_IO &&
              strstr(err.text, "cannot write '/nonexistent-dir/x.png'"),
          "unwritable path gives PT_ERR_IO with the path: '%s'", err.text);
    CHECK(pt_image_write("x.png", buf, 0, 1, 1.0, &o, &err) == PT_ERR_OPTION,
          "zero width rejected");
    CHECK(image_format_from_name("a/b.EXR") == PT_FMT_EXR &&
              image_format_from_name("x.tiff") == PT_FMT_TIFF &&
              image_format_from_name("dir.v1/x") == PT_FMT_AUTO &&
              image_format_from_name("x.jpeg") == PT_FMT_JPEG &&
              image_format_from_name("x") == PT_FMT_AUTO,
          "format from extension");
}

int main(void)
{
    char dir[] = "/tmp/pt-test-image-XXXXXX";
    check_table("sRGB 8-bit", 1.0, 0.0, 8, SRGB8);
    check_table("sRGB 16-bit", 1.0, 0.0, 16, SRGB16);
    check_table("File_Gamma 1.0", 1.0, 1.0, 8, GAMMA1);
    check_table("File_Gamma 2.2", 1.0, 2.2, 8, GAMMA22);
    check_table("assumed_gamma 2.2, sRGB", 2.2, 0.0, 8, WORK22);
    check_table("File_Gamma 1.8 16-bit", 1.0, 1.8, 16, GAMMA18_16);
    check_alpha();
    check_lut();
    if (!mkdtemp(dir)) {
        printf("FAIL: mkdtemp\n");
        return 1;
    }
    check_png_roundtrip(dir);
    check_ppm_and_errors(dir);
    rmdir(dir);
    printf("%d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
