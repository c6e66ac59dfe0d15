/* test_imagemap.c — unit tests of image_map: the pixel lookup and its
 * interpolations (src/render/imagemap.c) on a hand-made 2x2 image, with the
 * expected values worked out by hand from the conventions measured on
 * POV-Ray (scene.h ImageMap), and the file readers (src/image/read_png.c,
 * read_ppm.c) on the committed scenes/image_map_palette.png, whose content
 * is known (palette index (x + y) mod 4), and on files written here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "image/imread.h"
#include "render/pattern.h"

#include "check.h"

static void expect_rgb(Colour c, double r, double g, double b, const char *what)
{
    char m[200];
    snprintf(m, sizeof m, "%s: got %.6f %.6f %.6f, expected %.6f %.6f %.6f", what, c.r, c.g, c.b,
             r, g, b);
    check(fabs(c.r - r) < 1e-6 && fabs(c.g - g) < 1e-6 && fabs(c.b - b) < 1e-6, m);
}

int main(void)
{
    /* 2x2: top row red (1,0,0) green (0,1,0), bottom row blue (0,0,1), white. */
    static const float px[4 * 5] = {1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 1, 1, 0.5f, 0.25f};
    ImageMap im = {.width = 2, .height = 2, .px = px};
    /* Nearest: quadrants of the unit square, top row at y > .5. */
    expect_rgb(pattern_image_colour(&im, v3(0.2, 0.8, 0)), 1, 0, 0, "nearest top left");
    expect_rgb(pattern_image_colour(&im, v3(0.7, 0.8, 0)), 0, 1, 0, "nearest top right");
    expect_rgb(pattern_image_colour(&im, v3(0.2, 0.3, 0)), 0, 0, 1, "nearest bottom left");
    Colour w = pattern_image_colour(&im, v3(0.7, 0.3, 0));
    expect_rgb(w, 1, 1, 1, "nearest bottom right");
    check(fabs(w.f - 0.5) < 1e-7 && fabs(w.t - 0.25) < 1e-7, "filter and transmit carried");
    /* Repeats with period 1, also for negative coordinates; z is ignored. */
    expect_rgb(pattern_image_colour(&im, v3(-0.8, 2.8, 5)), 1, 0, 0, "repeat");
    /* once: transparent outside the unit square. */
    im.once = true;
    Colour o = pattern_image_colour(&im, v3(1.2, 0.5, 0));
    check(o.t == 1.0 && o.f == 0.0, "once: outside is transmit 1");
    expect_rgb(pattern_image_colour(&im, v3(0.2, 0.8, 0)), 1, 0, 0, "once: inside unchanged");
    im.once = false;
    /* Bilinear between pixel centres (.25, .75) ...: at the image centre
     * the mean of all four; at a pixel centre that pixel. */
    im.interpolate = 2;
    expect_rgb(pattern_image_colour(&im, v3(0.5, 0.5, 0)), 0.5, 0.5, 0.5, "bilinear centre");
    expect_rgb(pattern_image_colour(&im, v3(0.25, 0.75, 0)), 1, 0, 0, "bilinear at a centre");
    /* Halfway between the top centres: red and green halves. */
    expect_rgb(pattern_image_colour(&im, v3(0.5, 0.75, 0)), 0.5, 0.5, 0, "bilinear top edge mid");
    /* Across the repeat seam x = 0: between the right column and the left. */
    expect_rgb(pattern_image_colour(&im, v3(0.0, 0.75, 0)), 0.5, 0.5, 0, "bilinear wraps");
    /* Normalised distance: at (.375, .75) (a quarter pixel right of the red
     * centre) the four centres are at squared distances .0625, .5625
     * (green), 1.0625 (blue), 1.5625 (white). */
    im.interpolate = 4;
    {
        double d[4] = {0.0625, 0.5625, 1.0625, 1.5625}, s = 0;
        for (int k = 0; k < 4; k++)
            s += 1.0 / d[k];
        double wr = 1 / d[0] / s, wg = 1 / d[1] / s, wb = 1 / d[2] / s, ww = 1 / d[3] / s;
        expect_rgb(pattern_image_colour(&im, v3(0.375, 0.75, 0)), wr + ww, wg + ww, wb + ww,
                   "normalised distance weights");
    }
    expect_rgb(pattern_image_colour(&im, v3(0.75, 0.25, 0)), 1, 1, 1, "norm dist at a centre");

    /* map_type 1, 2, 5 (measured on POV-Ray 3.7, see imagemap.c): a 4x2
     * image whose pixels are told apart by their red (column) and green
     * (row 0 top: 0, row 1: 1). */
    {
        float mp[8 * 5];
        for (int j = 0; j < 2; j++)
            for (int i = 0; i < 4; i++) {
                float *q = mp + 5 * (j * 4 + i);
                q[0] = (float)i;
                q[1] = (float)j;
                q[2] = q[3] = q[4] = 0.0f;
            }
        ImageMap m = {.width = 4, .height = 2, .px = mp, .map_type = IMAGE_MAP_SPHERICAL};
        static const struct {
            int type;
            double x, y, z;
            int col, row;
            const char *what;
        } pts[] = {
            {IMAGE_MAP_SPHERICAL, 1, 0.1, 0, 0, 0, "spherical: column 0 starts on +x, north half"},
            {IMAGE_MAP_SPHERICAL, -0.01, 0.1, 1, 1, 0, "spherical: +z is a quarter turn on"},
            {IMAGE_MAP_SPHERICAL, -1, -0.1, 0.01, 1, 1, "spherical: -x, south half"},
            {IMAGE_MAP_SPHERICAL, -1, -0.1, -0.01, 2, 1, "spherical: past -x"},
            {IMAGE_MAP_SPHERICAL, 0.01, 0.1, -1, 3, 0, "spherical: -z, last column"},
            {IMAGE_MAP_SPHERICAL, 0.2, 5, 0.1, 0, 0, "spherical: near the north pole, row 0"},
            {IMAGE_MAP_CYLINDRICAL, 3, 0.75, 0.1, 0, 0, "cylindrical: y .75, row 0"},
            {IMAGE_MAP_CYLINDRICAL, 3, 1.25, 0.1, 0, 1, "cylindrical: y repeats with period 1"},
            {IMAGE_MAP_CYLINDRICAL, -2, -0.25, -0.1, 2, 0, "cylindrical: y -.25 is .75"},
            {IMAGE_MAP_TORUS, 1.3, 0.1, 0.01, 0, 0, "torus: outer rim, above"},
            {IMAGE_MAP_TORUS, 1.3, -0.1, 0.01, 0, 1, "torus: outer rim, below"},
            {IMAGE_MAP_TORUS, -0.01, 0.01, 0.7, 1, 0, "torus: inner rim, just above: row 0"},
            {IMAGE_MAP_TORUS, -0.01, -0.01, 0.7, 1, 1, "torus: inner rim, just below: row 1"},
        };
        for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
            m.map_type = pts[k].type;
            expect_rgb(pattern_image_colour(&m, v3(pts[k].x, pts[k].y, pts[k].z)), pts[k].col,
                       pts[k].row, 0, pts[k].what);
        }
        m.map_type = IMAGE_MAP_CYLINDRICAL;
        m.once = true;
        Colour c = pattern_image_colour(&m, v3(1, 1.5, 0));
        check(c.t == 1.0, "cylindrical once: nothing above y = 1");
        expect_rgb(pattern_image_colour(&m, v3(1, 0.4, 0.01)), 0, 1, 0, "cylindrical once: inside");
    }

    /* The committed palette PNG: 4x4, index (x + y) % 4, palette red, green,
     * blue, yellow as the scene describes. */
    const char *srcdir = getenv("srcdir");
    char path[1024];
    snprintf(path, sizeof path, "%s/scenes/image_map_palette.png", srcdir ? srcdir : ".");
    Imread r;
    char msg[160];
    int rc = imread_png(path, &r, msg, sizeof msg);
    check(rc == 0, "read image_map_palette.png");
    if (rc == 0) {
        check(r.width == 4 && r.height == 4 && r.index && r.n_palette == 4, "palette header");
        int ok = 1;
        for (int y = 0; y < 4; y++)
            for (int x = 0; x < 4; x++)
                ok &= r.index[y * 4 + x] == (x + y) % 4;
        check(ok, "palette indices");
        check(fabs(r.rgba[0] - 1.0) < 1e-6 && fabs(r.rgba[1] - 40 / 255.0) < 1e-6,
              "palette colour of pixel (0, 0)");
        check(r.gamma == IMREAD_GAMMA_NONE && !r.has_alpha, "no gamma chunk, no alpha");
        imread_free(&r);
    }
    check(imread_png("/nonexistent/x.png", &r, msg, sizeof msg) != 0, "missing file fails");
    /* A PPM written here: 2x1, 16-bit samples. */
    const char *ppm = "test_imagemap.ppm";
    FILE *f = fopen(ppm, "wb");
    if (f) {
        fputs("P6\n# comment\n2 1\n65535\n", f);
        unsigned char d[12] = {0xff, 0xff, 0, 0, 0x80, 0, 0, 0, 0, 0, 0x40, 0};
        fwrite(d, 1, 12, f);
        fclose(f);
        rc = imread_ppm(ppm, &r, msg, sizeof msg);
        check(rc == 0 && r.width == 2 && r.height == 1, "read PPM");
        if (rc == 0) {
            check(fabs(r.rgba[0] - 1.0) < 1e-6 && r.rgba[1] == 0.0 &&
                      fabs(r.rgba[2] - 32768 / 65535.0) < 1e-6 &&
                      fabs(r.rgba[6] - 16384 / 65535.0) < 1e-6,
                  "PPM samples");
            imread_free(&r);
        }
        remove(ppm);
    }
    printf("test_imagemap: %d checks, %d failures\n", checks, failures);
    return failures != 0;
}
