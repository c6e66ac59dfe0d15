/* main.c — command-line stage: the povtrace program.  Parses the command
 * line (cli/options.h), parses and renders the scene through the public
 * API, writes the image, and prints diagnostics to stderr.  Exit status:
 * 0 success, 1 any error. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/options.h"
#include "cli/usage.h"
#include "povtrace.h"
#include "util/alloc.h"

static void print_error(const PtError *err)
{
    size_t len = strlen(err->text);
    if (len == 0)
        fputs("povtrace: error: unknown failure\n", stderr);
    else
        fprintf(stderr, "%s%s", err->text, err->text[len - 1] == '\n' ? "" : "\n");
}

/* Read all of standard input; returns a malloc'd buffer or NULL. */
static char *read_stdin(size_t *len)
{
    size_t cap = 65536, n = 0;
    char *buf = pt_malloc(cap);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n, stdin);
        n += got;
        if (got == 0)
            break;
        if (n == cap) {
            char *g = pt_realloc(buf, cap *= 2);
            if (!g)
                pt_free(buf);
            buf = g;
        }
    }
    if (buf && ferror(stdin)) {
        pt_free(buf);
        return NULL;
    }
    *len = n;
    return buf;
}

/* POV-Ray adds ".pov" to an input name that has no extension. */
static char *input_path(const char *in)
{
    struct stat st;
    const char *slash = strrchr(in, '/');
    size_t n = strlen(in);
    char *p = pt_malloc(n + 5);
    if (!p)
        return NULL;
    memcpy(p, in, n + 1);
    if (stat(in, &st) != 0 && !strchr(slash ? slash + 1 : in, '.'))
        memcpy(p + n, ".pov", 5);
    return p;
}

static void print_stats(const PtOptions *o, const PtStats *s,
                        const char *out)
{
    fprintf(stderr,
            "Render Statistics\n"
            "Image Resolution %d x %d\n"
            "Output           %s\n"
            "Rays             %llu\n"
            "Shadow rays      %llu\n"
            "Samples          %llu\n"
            "Intersection tests %llu\n",
            o->width, o->height, out ? out : "(none)", s->rays,
            s->shadow_rays, s->samples, s->intersection_tests);
    /* Per kind, as POV-Ray's "Ray->Shape Intersection" table. */
    fprintf(stderr, "%-24s %16s %16s %11s\n", "Ray->Shape Intersection", "Tests",
            "Succeeded", "Percentage");
    for (int k = 0; k < s->n_kinds; k++) {
        char name[32];
        snprintf(name, sizeof name, "%s", s->kinds[k].name);
        if (name[0] >= 'a' && name[0] <= 'z')
            name[0] = (char)(name[0] - 'a' + 'A');
        fprintf(stderr, "%-24s %16llu %16llu %11.2f\n", name, s->kinds[k].tests,
                s->kinds[k].hits,
                s->kinds[k].tests ? 100.0 * s->kinds[k].hits / s->kinds[k].tests : 0.0);
    }
    fprintf(stderr, "%-24s %16llu\n", "Bounding Box", s->bbox_tests);
    fprintf(stderr, "Shadow Cache Hits %llu\n", s->shadow_cache_hits);
    fprintf(stderr,
            "Parse Time       %.3f s\n"
            "Prepare Time     %.3f s\n"
            "Trace Time       %.3f s\n",
            s->parse_seconds, s->prepare_seconds, s->trace_seconds);
}

/* #debug and #warning text from the scene: to stderr, as POV-Ray prints
 * its message streams. */
static void print_message(void *ctx, int kind, const char *text)
{
    (void)ctx;
    (void)kind;
    fputs(text, stderr);
}

/* The directory part of a path ("." when it has none); caller frees. */
static char *dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return strdup(".");
    if (slash == path)
        return strdup("/");
    return strndup(path, (size_t)(slash - path));
}

/* Parse, render and write; returns the exit status. */
static int run(CliOptions *o)
{
    PtError err;
    PtScene *scene = NULL;
    PtStats stats;
    float *rgba = NULL;
    char *out = NULL, *in = NULL, *outdir = NULL;
    int rc;
    size_t npx;

    memset(&stats, 0, sizeof stats);
    memset(&err, 0, sizeof err);
    o->pt.progress = o->pt.verbose;
    if (o->output_to_file && !(out = cli_output_path(o)))
        goto nomem;
    o->pt.message = print_message;
    if (out && strcmp(out, "-") != 0 && !(outdir = dir_of(out)))
        goto nomem;
    o->pt.output_dir = outdir;
    if (strcmp(o->input, "-") == 0) {
        size_t len;
        char *text = read_stdin(&len);
        if (!text) {
            fprintf(stderr, "povtrace: error: cannot read standard input: %s\n",
                    strerror(errno));
            goto fail;
        }
        rc = pt_parse_string(text, len, "-", &o->pt, &scene, &err);
        pt_free(text);
    } else {
        if (!(in = input_path(o->input)))
            goto nomem;
        rc = pt_parse_file(in, &o->pt, &scene, &err);
    }
    if (rc != PT_OK) {
        print_error(&err);
        goto fail;
    }
    npx = (size_t)o->pt.width * (size_t)o->pt.height;
    rgba = npx <= SIZE_MAX / (4 * sizeof *rgba) ? pt_big_calloc(npx * 4 * sizeof *rgba) : NULL;
    if (!rgba)
        goto nomem;
    if (pt_render(scene, &o->pt, rgba, &stats, &err) != PT_OK) {
        print_error(&err);
        goto fail;
    }
    if (out && pt_image_write(out, rgba, o->pt.width, o->pt.height,
                              pt_scene_working_gamma(scene), &o->pt,
                              &err) != PT_OK) {
        print_error(&err);
        goto fail;
    }
    if (o->pt.verbose)
        print_stats(&o->pt, &stats, out);
    pt_big_free(rgba);
    pt_scene_free(scene);
    pt_free(out);
    pt_free(in);
    free(outdir);
    return 0;
nomem:
    fputs("povtrace: error: out of memory\n", stderr);
fail:
    pt_big_free(rgba);
    if (scene)
        pt_scene_free(scene);
    pt_free(out);
    pt_free(in);
    free(outdir);
    return 1;
}

int main(int argc, char **argv)
{
    CliOptions o;
    char err[CLI_ERR_MAX];
    int status;

    cli_options_init(&o);
    if (cli_parse_args(&o, argc, argv, err, sizeof err) ||
        cli_options_finish(&o, err, sizeof err)) {
        fprintf(stderr, "povtrace: error: %s\n", err);
        cli_options_free(&o);
        return 1;
    }
    if (o.show_version) {
        printf("povtrace %s\n", PT_VERSION_STRING);
        status = fflush(stdout) != 0;
    } else if (o.show_help) {
        cli_print_usage(stdout);
        status = fflush(stdout) != 0;
    } else {
        status = run(&o);
    }
    cli_options_free(&o);
    return status;
}
