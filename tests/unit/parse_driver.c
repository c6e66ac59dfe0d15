/* parse_driver.c — lang tests: parse one scene with libpovtrace.
 * Usage: parse_driver [-L dir]... [--dump] [--messages-stdout] file.pov
 * #debug/#warning text goes to stderr (stdout with --messages-stdout).
 * On error prints the PtError text (and a newline) to stderr and exits 1;
 * with --dump prints a summary of the scene (counts, camera, lights,
 * objects, gamma) to stdout for the tests to check. */
#include <stdio.h>
#include <string.h>

#include "povtrace.h"
#include "scene/ptscene.h"

static void dump(const PtScene *ps)
{
    const Scene *s = ps->scene;
    const Camera *c = &s->camera;
    printf("objects %d\nlights %d\n", s->n_objects, s->n_lights);
    printf("version %.4g\nworking_gamma %.4g\n", s->globals.version, pt_scene_working_gamma(ps));
    printf("camera %d loc %.6f %.6f %.6f\n", (int)c->kind, c->location.x, c->location.y,
           c->location.z);
    printf("camera dir %.6f %.6f %.6f\n", c->direction.x, c->direction.y, c->direction.z);
    printf("camera up %.6f %.6f %.6f\n", c->up.x, c->up.y, c->up.z);
    printf("camera right %.6f %.6f %.6f\n", c->right.x, c->right.y, c->right.z);
    printf("background %.6g %.6g %.6g %.6g %.6g\n", s->background.r, s->background.g,
           s->background.b, s->background.f, s->background.t);
    for (int i = 0; i < s->n_lights; i++)
        printf("light %.6g %.6g %.6g colour %.6g %.6g %.6g\n", s->lights[i].pos.x,
               s->lights[i].pos.y, s->lights[i].pos.z, s->lights[i].colour.r,
               s->lights[i].colour.g, s->lights[i].colour.b);
    for (int i = 0; i < s->n_objects; i++) {
        const Object *o = s->objects[i];
        printf("object %s flags %u", o->cls->name, o->flags);
        if (o->texture && texture_is_rgb(o->texture)) { /* compact: a solid rgb */
            const Rgb *c = &o->texture->rgb;
            printf(" solid %.6g %.6g %.6g %.6g %.6g", c->r, c->g, c->b, 0.0, 0.0);
        } else if (o->texture && o->texture->pigment) {
            const Pigment *p = o->texture->pigment;
            if (p->kind == PIG_SOLID)
                printf(" solid %.6g %.6g %.6g %.6g %.6g", p->colour.r, p->colour.g, p->colour.b,
                       p->colour.f, p->colour.t);
            else
                printf(" checker");
        }
        if (o->texture) {
            const Finish *f = texture_finish(o->texture);
            printf(" phong %.6g reflection %.6g", f->phong, f->reflection.r);
        }
        printf("\n");
    }
}

static void on_message(void *ctx, int kind, const char *text)
{
    (void)kind;
    fputs(text, (FILE *)ctx);
}

int main(int argc, char **argv)
{
    FILE *msg = stderr;
    const char *libs[16];
    int nlibs = 0, want_dump = 0;
    const char *file = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-L") == 0 && i + 1 < argc && nlibs < 16)
            libs[nlibs++] = argv[++i];
        else if (strcmp(argv[i], "--dump") == 0)
            want_dump = 1;
        else if (strcmp(argv[i], "--messages-stdout") == 0)
            msg = stdout;
        else
            file = argv[i];
    }
    if (!file) {
        fprintf(stderr, "usage: parse_driver [-L dir] [--dump] file.pov\n");
        return 2;
    }
    PtOptions opt;
    pt_options_default(&opt);
    opt.library_paths = libs;
    opt.n_library_paths = nlibs;
    opt.message = on_message;
    opt.message_ctx = msg;
    PtScene *scene = NULL;
    PtError err;
    if (pt_parse_file(file, &opt, &scene, &err) != PT_OK) {
        fprintf(stderr, "%s\n", err.text);
        return 1;
    }
    if (want_dump)
        dump(scene);
    pt_scene_free(scene);
    return 0;
}
