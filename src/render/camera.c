/* camera.c — render stage: camera rays.  The Camera in the scene already
 * holds POV-Ray's final location/direction/up/right vectors; the ray through
 * screen position (sx, sy) is direction + sx*right + sy*up (perspective) or
 * starts at location + sx*right + sy*up along direction (orthographic). */
#include "render/render.h"

Ray render_camera_ray(const Camera *cam, double sx, double sy)
{
    Ray r;
    Vec3 off = v3_add(v3_scale(cam->right, sx), v3_scale(cam->up, sy));
    if (cam->kind == CAM_ORTHOGRAPHIC) {
        r.o = v3_add(cam->location, off);
        r.d = v3_norm(cam->direction);
    } else {
        r.o = cam->location;
        r.d = v3_norm(v3_add(cam->direction, off));
    }
    return r;
}

/* Image position (px, py) in pixels, y down, to screen coordinates: the
 * image spans [-0.5, 0.5] in both, so pixel (i, j)'s centre is
 * ((i + 0.5)/W - 0.5, 0.5 - (j + 0.5)/H), as measured against POV-Ray 3.7
 * (a box edge placed either side of a pixel centre). */
Sample render_sample_at(const RenderCtx *ctx, RenderCounters *cnt, double px, double py)
{
    double sx = px / ctx->width - 0.5;
    double sy = 0.5 - py / ctx->height;
    Ray r = render_camera_ray(&ctx->scene->camera, sx, sy);
    double trans = 0.0;
    cnt->samples++;
    /* A perspective camera's rays share their origin, so their start. */
    double tmin = isnan(ctx->camera_tmin) ? render_ray_tmin(r.o, 0.0) : ctx->camera_tmin;
    Rgb c = render_trace(ctx, cnt, &r, tmin, 1, 1.0, &ctx->camera_media, OBJ_NO_IMAGE, &trans);
    Sample s = {c.r, c.g, c.b, 1.0 - trans};
    return s;
}
