/* parse.c — command-line stage: walking argv (switches, long options,
 * INI files, the scene name), reading INI text, and the final checks and
 * output naming.  Settings are applied in order, so later ones win. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "cli/options.h"
#include "image/image.h"
#include "util/alloc.h"

static int fail(char *err, size_t n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static int fail(char *err, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (err && n)
        vsnprintf(err, n, fmt, ap);
    va_end(ap);
    return 1;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcasecmp(s + a - b, suffix) == 0;
}

/* Trim spaces and tabs at both ends in place; returns the new start. */
static char *trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t')
        s++;
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
        *--e = '\0';
    return s;
}

/* Apply one INI line (already without newline).  Grammar:
 *   line    = [ setting | switches | section ] [ ';' comment ]
 *   setting = key '=' value          (value may be "double-quoted")
 *   switches= ( '+'|'-' ) word { space ( '+'|'-' ) word }
 *   section = '[' name ']'           (ignored)
 *   a bare word is a scene file name, as on the command line. */
static int ini_line(CliOptions *o, char *line, char *err, size_t n)
{
    char *semi, *eq, *s;
    int in_quote = 0;

    for (semi = line; *semi; semi++) {
        if (*semi == '"')
            in_quote = !in_quote;
        else if (*semi == ';' && !in_quote)
            break;
    }
    *semi = '\0';
    s = trim(line);
    if (!*s || s[0] == '[' || (s[0] == '/' && s[1] == '/'))
        return 0;
    eq = strchr(s, '=');
    if (eq && s[0] != '+' && s[0] != '-') {
        char *key, *val;
        *eq = '\0';
        key = trim(s);
        val = trim(eq + 1);
        if (val[0] == '"') {
            size_t len = strlen(val);
            if (len < 2 || val[len - 1] != '"')
                return fail(err, n, "unterminated quoted value for %s", key);
            val[len - 1] = '\0';
            val++;
        }
        return cli_apply_key(o, key, val, err, n);
    }
    while (*s) {
        char *end = s;
        while (*end && *end != ' ' && *end != '\t')
            end++;
        char save = *end;
        *end = '\0';
        int rc = (s[0] == '+' || s[0] == '-')
                     ? cli_apply_switch(o, s, err, n)
                     : cli_apply_key(o, "Input_File_Name", s, err, n);
        if (rc)
            return rc;
        *end = save;
        s = end;
        while (*s == ' ' || *s == '\t')
            s++;
    }
    return 0;
}

int cli_parse_ini_text(CliOptions *o, const char *text, const char *name,
                       char *err, size_t n)
{
    const char *p = text;
    int lineno = 0;
    char msg[CLI_ERR_MAX];

    while (*p) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        char *line = pt_malloc(len + 1);
        int rc;
        if (!line)
            return fail(err, n, "out of memory");
        memcpy(line, p, len);
        line[len] = '\0';
        lineno++;
        rc = ini_line(o, line, msg, sizeof msg);
        pt_free(line);
        if (rc)
            return fail(err, n, "%s:%d: %s", name, lineno, msg);
        p += len + (nl ? 1 : 0);
    }
    return 0;
}

int cli_parse_ini_file(CliOptions *o, const char *path, char *err, size_t n)
{
    FILE *fp;
    char *text = NULL;
    size_t len = 0, cap = 0;
    int rc;

    if (o->ini_depth >= CLI_INI_DEPTH_MAX)
        return fail(err, n, "%s: INI files nested too deeply", path);
    fp = fopen(path, "rb");
    if (!fp)
        return fail(err, n, "cannot read INI file '%s': %s", path,
                    strerror(errno));
    for (;;) {
        if (len + 4096 + 1 > cap) {
            char *g = pt_realloc(text, cap = (cap ? cap * 2 : 8192));
            if (!g) {
                pt_free(text);
                fclose(fp);
                return fail(err, n, "out of memory");
            }
            text = g;
        }
        size_t got = fread(text + len, 1, cap - len - 1, fp);
        len += got;
        if (got == 0)
            break;
    }
    rc = ferror(fp);
    fclose(fp);
    if (rc) {
        pt_free(text);
        return fail(err, n, "cannot read INI file '%s'", path);
    }
    text[len] = '\0';
    o->ini_depth++;
    rc = cli_parse_ini_text(o, text, path, err, n);
    o->ini_depth--;
    pt_free(text);
    return rc;
}

/* GNU long options: name, INI key, and whether the value is optional. */
static const struct {
    const char *name;
    const char *key; /* NULL: handled specially */
    int takes_value; /* 0 none, 1 required, 2 optional (=value only) */
} LONG_OPTS[] = {
    {"width", "Width", 1},          {"height", "Height", 1},
    {"output", "Output_File_Name", 1}, {"input", "Input_File_Name", 1},
    {"antialias", "Antialias", 2},  {"threads", "Work_Threads", 1},
    {"library-path", "Library_Path", 1}, {"verbose", "Verbose", 0},
    {"alpha", "Output_Alpha", 0},   {"quality", "Quality", 1},
    {"help", NULL, 0},              {"version", NULL, 0},
};

/* Contract: apply argv[*i] (a "--name[=value]" option), consuming the
 * next argument for a required value.  Returns 0 or 1. */
static int long_option(CliOptions *o, int argc, char *const *argv, int *i,
                       char *err, size_t n)
{
    const char *arg = argv[*i] + 2;
    const char *eq = strchr(arg, '=');
    size_t nlen = eq ? (size_t)(eq - arg) : strlen(arg);

    for (size_t k = 0; k < sizeof LONG_OPTS / sizeof LONG_OPTS[0]; k++) {
        const char *val;
        if (strlen(LONG_OPTS[k].name) != nlen ||
            strncmp(arg, LONG_OPTS[k].name, nlen) != 0)
            continue;
        if (LONG_OPTS[k].takes_value == 0 && eq)
            return fail(err, n, "option '--%s' takes no value",
                        LONG_OPTS[k].name);
        if (!LONG_OPTS[k].key) {
            if (strcmp(LONG_OPTS[k].name, "help") == 0)
                o->show_help = 1;
            else
                o->show_version = 1;
            return 0;
        }
        if (LONG_OPTS[k].takes_value == 1) {
            if (eq) {
                val = eq + 1;
            } else if (*i + 1 < argc) {
                val = argv[++*i];
            } else {
                return fail(err, n, "option '--%s' needs a value",
                            LONG_OPTS[k].name);
            }
        } else if (LONG_OPTS[k].takes_value == 2 && eq) {
            /* --antialias=0.2: on, with that threshold */
            if (cli_apply_key(o, "Antialias_Threshold", eq + 1, err, n))
                return 1;
            val = "on";
        } else {
            val = "on";
        }
        char msg[CLI_ERR_MAX];
        if (cli_apply_key(o, LONG_OPTS[k].key, val, msg, sizeof msg))
            return fail(err, n, "option '--%s': %s", LONG_OPTS[k].name, msg);
        return 0;
    }
    return fail(err, n, "unknown option '%s'", argv[*i]);
}

/* "Key=Value" given as a command-line argument, as POV-Ray allows. */
static int key_value_arg(CliOptions *o, const char *a, char *err, size_t n)
{
    const char *eq = strchr(a, '=');
    size_t klen = (size_t)(eq - a);
    char *key = pt_malloc(klen + 1);
    int rc;
    if (!key)
        return fail(err, n, "out of memory");
    memcpy(key, a, klen);
    key[klen] = '\0';
    rc = cli_apply_key(o, key, eq + 1, err, n);
    pt_free(key);
    return rc;
}

int cli_parse_args(CliOptions *o, int argc, char *const *argv, char *err,
                   size_t n)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int rc;
        if (a[0] == '-' && a[1] == '-' && a[2])
            rc = long_option(o, argc, argv, &i, err, n);
        else if ((a[0] == '+' || a[0] == '-') && a[1])
            rc = cli_apply_switch(o, a, err, n);
        else if (strchr(a, '=') && a[0] != '=')
            rc = key_value_arg(o, a, err, n);
        else if (ends_with(a, ".ini"))
            rc = cli_parse_ini_file(o, a, err, n);
        else if (!*a)
            rc = fail(err, n, "empty argument");
        else
            rc = cli_apply_key(o, "Input_File_Name", a, err, n);
        if (rc)
            return rc;
    }
    return 0;
}

/* Resolve one window bound: < -1 encodes a fraction (see options.c), a
 * value >= 1 a 1-based pixel number; returns a 0-based pixel index. */
static int window_bound(double v, int size, int is_end)
{
    if (v < -1.5) {
        double f = -2.0 - v;
        int px = (int)(f * size + 0.5);
        return px < 0 ? 0 : px > size ? size : px;
    }
    int px = (int)v - (is_end ? 0 : 1);
    return px < 0 ? 0 : px > size ? size : px;
}

int cli_options_finish(CliOptions *o, char *err, size_t n)
{
    PtOptions *p = &o->pt;
    p->library_paths = (const char *const *)o->lib_paths;
    p->n_library_paths = o->n_lib_paths;
    p->declares = o->declares;
    p->n_declares = o->n_declares;
    if (o->show_help || o->show_version)
        return 0;
    if (!o->input)
        return fail(err, n, "no input file (give +Iscene.pov or scene.pov; "
                            "--help lists the options)");
    p->start_row = o->start_row >= 0.0 || o->start_row < -1.5
                       ? window_bound(o->start_row, p->height, 0)
                       : 0;
    p->end_row = o->end_row >= 0.0 || o->end_row < -1.5
                     ? window_bound(o->end_row, p->height, 1)
                     : p->height;
    p->start_col = o->start_col >= 0.0 || o->start_col < -1.5
                       ? window_bound(o->start_col, p->width, 0)
                       : 0;
    p->end_col = o->end_col >= 0.0 || o->end_col < -1.5
                     ? window_bound(o->end_col, p->width, 1)
                     : p->width;
    if (p->start_row >= p->end_row || p->start_col >= p->end_col)
        return fail(err, n, "empty render window (rows %d..%d, columns "
                            "%d..%d of %dx%d)",
                    p->start_row + 1, p->end_row, p->start_col + 1,
                    p->end_col, p->width, p->height);
    if (p->start_row == 0 && p->end_row == p->height && p->start_col == 0 &&
        p->end_col == p->width)
        p->start_row = p->end_row = p->start_col = p->end_col = 0;
    return 0;
}

/* The scene name: the input's base name without its extension. */
static void scene_name(const char *input, const char **base, size_t *len)
{
    const char *slash = strrchr(input, '/');
    const char *b = slash ? slash + 1 : input;
    const char *dot = strrchr(b, '.');
    if (strcmp(input, "-") == 0) {
        b = "stdin";
        dot = NULL;
    }
    *base = b;
    *len = dot && dot != b ? (size_t)(dot - b) : strlen(b);
}

static char *join3(const char *a, size_t alen, const char *b, size_t blen,
                   const char *c)
{
    size_t clen = strlen(c);
    char *s = pt_malloc(alen + blen + clen + 1);
    if (!s)
        return NULL;
    memcpy(s, a, alen);
    memcpy(s + alen, b, blen);
    memcpy(s + alen + blen, c, clen + 1);
    return s;
}

/* Contract: see options.h.  Rules, as POV-Ray 3.7.0 does (measured):
 *   no +O: <input's directory>/<scene name><format's extension>;
 *   +O-: standard output; +O<dir>/ or an existing directory: that
 *   directory/<scene name><ext>;
 *   +O<name> with +F: the extension appended unless name already ends
 *   with it (POV-Ray writes x.png.ppm for +FP +Ox.png);
 *   +O<name> without +F (povtrace): a known image extension picks the
 *   format, otherwise PNG with ".png" appended unless present. */
char *cli_output_path(CliOptions *o)
{
    const char *in = o->input ? o->input : "object.pov";
    const char *base, *ext;
    size_t blen;
    struct stat st;

    scene_name(in, &base, &blen);
    if (o->output && strcmp(o->output, "-") == 0) {
        if (o->pt.format == PT_FMT_AUTO)
            o->pt.format = PT_FMT_PNG;
        return join3("-", 1, "", 0, "");
    }
    if (!o->output || ends_with(o->output, "/") ||
        (stat(o->output, &st) == 0 && S_ISDIR(st.st_mode))) {
        const char *dir;
        size_t dlen;
        char *path;
        if (o->pt.format == PT_FMT_AUTO)
            o->pt.format = PT_FMT_PNG;
        ext = image_format_extension(o->pt.format);
        if (o->output) {
            dir = o->output;
            dlen = strlen(dir);
            if (!ends_with(dir, "/")) {
                char *d = join3(dir, dlen, "/", 1, "");
                if (!d)
                    return NULL;
                path = join3(d, strlen(d), base, blen, ext);
                pt_free(d);
                return path;
            }
        } else {
            dir = in;
            dlen = strcmp(in, "-") == 0 ? 0 : (size_t)(base - in);
        }
        return join3(dir, dlen, base, blen, ext);
    }
    if (o->pt.format == PT_FMT_AUTO) {
        PtFormat f = image_format_from_name(o->output);
        o->pt.format = f == PT_FMT_AUTO ? PT_FMT_PNG : f;
        if (f != PT_FMT_AUTO)
            return join3(o->output, strlen(o->output), "", 0, "");
    }
    ext = image_format_extension(o->pt.format);
    if (image_format_from_name(o->output) == o->pt.format)
        ext = "";
    return join3(o->output, strlen(o->output), "", 0, ext);
}
