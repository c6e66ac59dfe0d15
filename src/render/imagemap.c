/* imagemap.c — render stage: the colour of an image_map pigment at a
 * point (scene.h ImageMap).  POV-Ray 3.7's conventions, measured on 16-bit
 * linear renders of a 4x3 PNG on the plane z = 0:
 *  - the image covers [0, 1]^2 of x, y; column floor(x w), row
 *    floor((1 - y) h) (row 0 at y near 1), the pattern repeating with
 *    period 1 both ways; with `once` nothing outside it (transmit 1: the
 *    surface behind shows unchanged);
 *  - interpolate 2: bilinear between pixel centres ((i + .5)/w), across the
 *    repeat seam too, on the decoded (linear) values (18 points agree to
 *    1e-4);
 *  - interpolate 4: the four pixel centres around the point weighted by
 *    1 / squared distance (18 points agree to 2e-3, rounding of the
 *    16-bit file).
 * Filter and transmit are blended with the colour.
 *
 * map_type 1, 2, 5 wrap the image around the origin (measured with 16-bit
 * renders of a 256x128 image whose pixels code their own column and row,
 * the hit point read back from gradient x/y/z renders of the same views;
 * every sampled pixel agrees except where a point lies within 1/100 of a
 * pixel of a column or row boundary):
 *  - 1, spherical: x = atan2(z, x) / 2pi in [0, 1) (column 0 starts on +x
 *    and the image runs toward +z), y = asin(y / |p|) / pi + 1/2 (row 0 at
 *    the north pole, +y);
 *  - 2, cylindrical: x as spherical, y = the point's y, repeating with
 *    period 1 (or, with `once`, nothing outside [0, 1));
 *  - 5, torus: x as spherical, y = atan2(y, sqrt(x^2 + z^2) - 1) / 2pi
 *    + 1/2 (the angle around a tube of major radius 1: the outer equator at
 *    the image's middle row, the top of the tube above it);
 * the planar lookup then runs on (x, y). */
#include <math.h>

#include "render/pattern.h"

/* A point closer than this (in pixels, squared) to a pixel centre takes
 * that pixel alone under interpolate 4 (guards the 1/d^2 weight). */
#define IMAGE_NORM_DIST_EPS2 1e-20

/* An image coordinate this close to an integer, relative to its size, is
 * taken to be on it: the side faces of a box whose edge lies on the image's
 * edge (x = 0 or 1 up to rounding) then show the image's first column and
 * row, as POV-Ray shows them, not the last. */
#define IMAGE_SNAP_REL 1e-9

static double snap(double v)
{
    double r = pattern_round(v), a = fabs(v);
    return fabs(v - r) <= IMAGE_SNAP_REL * (a > 1.0 ? a : 1.0) ? r : v;
}

static int wrap_index(int i, int n)
{
    if (i >= 0 && i < n)
        return i; /* the usual case: no division */
    i %= n;
    return i < 0 ? i + n : i;
}

static const float *pixel(const ImageMap *im, int i, int j)
{
    i = wrap_index(i, im->width);
    j = wrap_index(j, im->height);
    return im->px + 5 * ((size_t)j * (size_t)im->width + (size_t)i);
}

static void add_pixel(double acc[5], const float *p, double w)
{
    for (int k = 0; k < 5; k++)
        acc[k] += w * p[k];
}

/* The planar image coordinates of point p under the image's map_type. */
static void map_coords(const ImageMap *im, Vec3 p, double *x, double *y)
{
    if (im->map_type == IMAGE_MAP_PLANAR) {
        *x = p.x;
        *y = p.y;
        return;
    }
    double u = (p.x == 0.0 && p.z == 0.0) ? 0.0 : atan2(p.z, p.x) / (2.0 * M_PI);
    *x = u - pattern_floor(u);
    if (im->map_type == IMAGE_MAP_SPHERICAL) {
        double r = v3_len(p);
        *y = r > 0.0 ? asin(pt_fmax(-1.0, pt_fmin(1.0, p.y / r))) / M_PI + 0.5 : 0.5;
    } else if (im->map_type == IMAGE_MAP_CYLINDRICAL) {
        *y = p.y;
    } else { /* IMAGE_MAP_TORUS */
        double rr = sqrt(p.x * p.x + p.z * p.z) - 1.0;
        *y = (rr == 0.0 && p.y == 0.0) ? 0.5 : atan2(p.y, rr) / (2.0 * M_PI) + 0.5;
    }
}

Colour pattern_image_colour(const ImageMap *im, Vec3 p)
{
    double mx, my;
    map_coords(im, p, &mx, &my);
    double x = snap(mx), y = snap(my);
    if (im->once && (x < 0.0 || x >= 1.0 || y < 0.0 || y >= 1.0))
        return colour(0, 0, 0, 0, 1);
    x -= pattern_floor(x);
    y -= pattern_floor(y);
    double fx = x * im->width, fy = (1.0 - y) * im->height; /* in pixels */
    double acc[5] = {0, 0, 0, 0, 0};
    if (im->interpolate == 2 || im->interpolate == 4) {
        double cx = fx - 0.5, cy = fy - 0.5; /* relative to pixel centres */
        int i0 = (int)pattern_floor(cx), j0 = (int)pattern_floor(cy);
        double a = cx - i0, b = cy - j0;
        if (im->interpolate == 2) {
            add_pixel(acc, pixel(im, i0, j0), (1 - a) * (1 - b));
            add_pixel(acc, pixel(im, i0 + 1, j0), a * (1 - b));
            add_pixel(acc, pixel(im, i0, j0 + 1), (1 - a) * b);
            add_pixel(acc, pixel(im, i0 + 1, j0 + 1), a * b);
        } else {
            double wsum = 0.0;
            for (int k = 0; k < 4; k++) {
                int di = k & 1, dj = k >> 1;
                double dx = a - di, dy = b - dj, d2 = dx * dx + dy * dy;
                if (d2 < IMAGE_NORM_DIST_EPS2) {
                    const float *q = pixel(im, i0 + di, j0 + dj);
                    return colour(q[0], q[1], q[2], q[3], q[4]);
                }
                add_pixel(acc, pixel(im, i0 + di, j0 + dj), 1.0 / d2);
                wsum += 1.0 / d2;
            }
            for (int k = 0; k < 5; k++)
                acc[k] /= wsum;
        }
    } else {
        int i = (int)fx, j = (int)fy;
        if (i >= im->width)
            i = im->width - 1;
        if (j >= im->height)
            j = im->height - 1;
        add_pixel(acc, pixel(im, i, j), 1.0);
    }
    return colour(acc[0], acc[1], acc[2], acc[3], acc[4]);
}
