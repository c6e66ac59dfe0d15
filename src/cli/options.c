/* options.c — command-line stage: one table of settings shared by POV-Ray
 * switches (+W640), INI keys (Width=640) and GNU long options (--width).
 * Every setter parses and checks its value; nothing here prints or exits. */
#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli/options.h"
#include "util/alloc.h"

/* Largest image side accepted (keeps width*height*4 floats addressable). */
#define CLI_MAX_SIDE 65536
#define CLI_MAX_THREADS 4096

typedef enum Key {
    K_WIDTH, K_HEIGHT, K_THREADS, K_AA, K_AA_THRESH, K_AA_DEPTH,
    K_AA_METHOD, K_AA_GAMMA, K_JITTER, K_JITTER_AMOUNT, K_INPUT, K_OUTPUT,
    K_OUT_TYPE, K_OUT_ALPHA, K_BITS, K_LIBPATH, K_DISPLAY, K_VERBOSE,
    K_PAUSE, K_QUALITY, K_CLOCK, K_FILE_GAMMA, K_DISPLAY_GAMMA,
    K_START_ROW, K_END_ROW, K_START_COL, K_END_COL, K_OUT_TO_FILE,
    K_VERSION, K_DECLARE, K_REMOVE_BOUNDS, K_SPLIT_UNIONS, K_BOUNDING, K_BOUNDING_THRESHOLD, K_IGNORE_BOOL, K_IGNORE_VALUE
} Key;

/* Language versions +MV / Version= accepts (POV-Ray's own range). */
#define CLI_VERSION_MIN 1.0
#define CLI_VERSION_MAX 3.71

static const struct {
    const char *name;
    Key key;
} INI_KEYS[] = {
    {"Width", K_WIDTH},
    {"Height", K_HEIGHT},
    {"Work_Threads", K_THREADS},
    {"Antialias", K_AA},
    {"Antialias_Threshold", K_AA_THRESH},
    {"Antialias_Depth", K_AA_DEPTH},
    {"Sampling_Method", K_AA_METHOD},
    {"Antialias_Gamma", K_AA_GAMMA},
    {"Jitter", K_JITTER},
    {"Jitter_Amount", K_JITTER_AMOUNT},
    {"Input_File_Name", K_INPUT},
    {"Output_File_Name", K_OUTPUT},
    {"Output_File_Type", K_OUT_TYPE},
    {"Output_Alpha", K_OUT_ALPHA},
    {"Bits_Per_Color", K_BITS},
    {"Library_Path", K_LIBPATH},
    {"Display", K_DISPLAY},
    {"Verbose", K_VERBOSE},
    {"Pause_When_Done", K_PAUSE},
    {"Quality", K_QUALITY},
    {"Clock", K_CLOCK},
    {"File_Gamma", K_FILE_GAMMA},
    {"Display_Gamma", K_DISPLAY_GAMMA},
    {"Start_Row", K_START_ROW},
    {"End_Row", K_END_ROW},
    {"Start_Column", K_START_COL},
    {"End_Column", K_END_COL},
    {"Output_To_File", K_OUT_TO_FILE},
    {"Version", K_VERSION},
    {"Declare", K_DECLARE},
    /* Accepted for compatibility, no effect in povtrace (doc/cli.md). */
    {"Warning_Level", K_IGNORE_VALUE},
    {"Render_Block_Size", K_IGNORE_VALUE},
    {"Render_Block_Step", K_IGNORE_VALUE},
    {"Render_Pattern", K_IGNORE_VALUE},
    {"Max_Image_Buffer_Memory", K_IGNORE_VALUE},
    {"Debug_File", K_IGNORE_VALUE},
    {"Fatal_File", K_IGNORE_VALUE},
    {"Render_File", K_IGNORE_VALUE},
    {"Statistic_File", K_IGNORE_VALUE},
    {"Warning_File", K_IGNORE_VALUE},
    {"All_File", K_IGNORE_VALUE},
    {"Test_Abort", K_IGNORE_BOOL},
    {"Test_Abort_Count", K_IGNORE_VALUE},
    {"All_Console", K_IGNORE_BOOL},
    {"Debug_Console", K_IGNORE_BOOL},
    {"Fatal_Console", K_IGNORE_BOOL},
    {"Render_Console", K_IGNORE_BOOL},
    {"Statistic_Console", K_IGNORE_BOOL},
    {"Warning_Console", K_IGNORE_BOOL},
    {"Buffer_Output", K_IGNORE_BOOL},
    {"Buffer_Size", K_IGNORE_VALUE},
    {"Draw_Vistas", K_IGNORE_BOOL},
    {"Preview_Start_Size", K_IGNORE_VALUE},
    {"Preview_End_Size", K_IGNORE_VALUE},
    {"Display_Gamma_Correction", K_IGNORE_BOOL},
    {"Palette", K_IGNORE_VALUE},
    {"Compression", K_IGNORE_VALUE},
    {"Dither", K_IGNORE_BOOL},
    {"Bounding", K_BOUNDING},
    {"Bounding_Threshold", K_BOUNDING_THRESHOLD},
    {"Bounding_Threshold", K_IGNORE_VALUE},
    {"Light_Buffer", K_IGNORE_BOOL},
    {"Vista_Buffer", K_IGNORE_BOOL},
    {"Remove_Bounds", K_REMOVE_BOUNDS},
    {"Split_Unions", K_SPLIT_UNIONS},
    {"Continue_Trace", K_IGNORE_BOOL},
    {"Create_Histogram", K_IGNORE_BOOL},
};

/* Switches, longest prefix first where one is a prefix of another. */
static const struct {
    const char *prefix;
    Key key;
} SWITCHES[] = {
    {"WT", K_THREADS}, {"WL", K_IGNORE_VALUE}, {"W", K_WIDTH}, {"H", K_HEIGHT},
    {"MV", K_VERSION},
    {"AM", K_AA_METHOD}, {"AG", K_AA_GAMMA}, {"A", K_AA},
    {"R", K_AA_DEPTH}, {"J", K_JITTER},     {"I", K_INPUT},
    {"O", K_OUTPUT},   {"F", K_OUT_TYPE},   {"UA", K_OUT_ALPHA},
    {"UL", K_IGNORE_BOOL}, {"UV", K_IGNORE_BOOL}, {"UR", K_REMOVE_BOUNDS},
    {"UO", K_IGNORE_BOOL}, {"UD", K_IGNORE_BOOL},
    {"L", K_LIBPATH},  {"D", K_DISPLAY},    {"V", K_VERBOSE},
    {"P", K_PAUSE},    {"X", K_IGNORE_VALUE}, {"Q", K_QUALITY},
    {"K", K_CLOCK},    {"SR", K_START_ROW}, {"ER", K_END_ROW},
    {"SC", K_START_COL}, {"EC", K_END_COL}, {"SP", K_IGNORE_VALUE}, {"SU", K_SPLIT_UNIONS},
    {"EP", K_IGNORE_VALUE}, {"MB", K_BOUNDING_THRESHOLD},
    {"C", K_IGNORE_BOOL}, {"B", K_IGNORE_VALUE},
};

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

void cli_options_init(CliOptions *o)
{
    memset(o, 0, sizeof *o);
    pt_options_default(&o->pt);
    o->output_to_file = 1;
    o->start_row = o->end_row = o->start_col = o->end_col = -1.0;
}

void cli_options_free(CliOptions *o)
{
    pt_free(o->input);
    pt_free(o->output);
    for (int i = 0; i < o->n_lib_paths; i++)
        pt_free(o->lib_paths[i]);
    pt_free(o->lib_paths);
    for (int i = 0; i < o->n_declares; i++)
        pt_free((char *)o->declares[i].name);
    pt_free(o->declares);
    o->input = o->output = NULL;
    o->lib_paths = NULL;
    o->n_lib_paths = 0;
    o->declares = NULL;
    o->n_declares = 0;
}

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = pt_malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static int set_string(char **slot, const char *v, char *err, size_t n)
{
    char *d = dup_str(v);
    if (!d)
        return fail(err, n, "out of memory");
    pt_free(*slot);
    *slot = d;
    return 0;
}

/* A whole-string integer in [lo,hi]. */
static int parse_int(const char *v, long lo, long hi, long *out)
{
    char *end;
    long x;
    errno = 0;
    x = strtol(v, &end, 10);
    if (end == v || *end || errno || x < lo || x > hi)
        return 0;
    *out = x;
    return 1;
}

/* A whole-string finite number (POV-Ray allows ".3"). */
static int parse_num(const char *v, double *out)
{
    char *end;
    double x;
    errno = 0;
    x = strtod(v, &end);
    if (end == v || *end || errno || !isfinite(x))
        return 0;
    *out = x;
    return 1;
}

/* INI booleans: true/yes/on/1 and false/no/off/0. */
static int parse_bool(const char *v, int *out)
{
    static const char *const YES[] = {"on", "true", "yes", "1"};
    static const char *const NO[] = {"off", "false", "no", "0"};
    for (int i = 0; i < 4; i++) {
        if (strcasecmp(v, YES[i]) == 0)
            return *out = 1, 1;
        if (strcasecmp(v, NO[i]) == 0)
            return *out = 0, 1;
    }
    return 0;
}

/* +F letters: N P T C E H J B S (system = TGA on Unix, as POV-Ray). */
static int set_format(CliOptions *o, const char *v, char *err, size_t n)
{
    PtFormat f;
    int rle = 0;
    switch (toupper((unsigned char)v[0])) {
    case 'N': f = PT_FMT_PNG; break;
    case 'P': f = PT_FMT_PPM; break;
    case 'T': f = PT_FMT_TGA; break;
    case 'S': f = PT_FMT_TGA; break;
    case 'C': f = PT_FMT_TGA; rle = 1; break;
    case 'E': f = PT_FMT_EXR; break;
    case 'H': f = PT_FMT_HDR; break;
    case 'J': f = PT_FMT_JPEG; break;
    case 'B': f = PT_FMT_BMP; break;
    default:
        return fail(err, n,
                    "unknown output file type '%s' (use N, P, T, C, E, H, J "
                    "or B)",
                    v);
    }
    if (v[1]) {
        long bits;
        if ((f != PT_FMT_PNG && f != PT_FMT_PPM) ||
            !parse_int(v + 1, 5, 16, &bits))
            return fail(err, n,
                        "bad output file type '%s' (a bit depth 5..16 is "
                        "allowed after N or P only)",
                        v);
        o->pt.bits_per_channel = (int)bits;
    }
    o->pt.format = f;
    o->pt.tga_rle = rle;
    o->format_given = 1;
    return 0;
}

static int add_lib_path(CliOptions *o, const char *v, char *err, size_t n)
{
    char **grown, *d;
    if (!*v)
        return fail(err, n, "empty library path");
    d = dup_str(v);
    grown = d ? pt_realloc(o->lib_paths,
                           sizeof *grown * (size_t)(o->n_lib_paths + 1))
              : NULL;
    if (!grown) {
        pt_free(d);
        return fail(err, n, "out of memory");
    }
    o->lib_paths = grown;
    o->lib_paths[o->n_lib_paths++] = d;
    return 0;
}

/* Contract: record Declare=NAME=VALUE (v is "NAME=VALUE").  As in POV-Ray
 * 3.7 (measured): without '=' or with nothing after it nothing is
 * declared; the first setting of a name wins over later ones; the value
 * is a float (hexadecimal, inf and nan as strtod reads them) and a quoted
 * string is refused.  POV-Ray reads only the number at the start of the
 * value ("1+2" is 1, "abc" is 0); povtrace refuses such a value instead
 * of guessing.  Returns 0 or 1 with err filled. */
static int add_declare(CliOptions *o, const char *v, char *err, size_t n)
{
    const char *eq = strchr(v, '=');
    if (!eq || !eq[1])
        return 0;
    size_t len = (size_t)(eq - v);
    bool ident = len > 0 && (isalpha((unsigned char)v[0]) || v[0] == '_');
    for (size_t k = 1; ident && k < len; k++)
        ident = isalnum((unsigned char)v[k]) || v[k] == '_';
    if (!ident)
        return fail(err, n, "Declare=%s: '%.*s' is not an identifier", v, (int)len, v);
    const char *val = eq + 1;
    if (val[0] == '"')
        return fail(err, n, "Declare=%s: only a float can be declared", v);
    char *end;
    double d = strtod(val, &end);
    while (*end == ' ' || *end == '\t')
        end++;
    if (end == val || *end)
        return fail(err, n, "bad value '%s' for Declare=%.*s (a float is needed)", val,
                    (int)len, v);
    for (int i = 0; i < o->n_declares; i++)
        if (strlen(o->declares[i].name) == len && strncmp(o->declares[i].name, v, len) == 0)
            return 0;
    char *name = pt_malloc(len + 1);
    PtDeclare *grown = name ? pt_realloc(o->declares, sizeof *grown * (size_t)(o->n_declares + 1))
                            : NULL;
    if (!grown) {
        pt_free(name);
        return fail(err, n, "out of memory");
    }
    memcpy(name, v, len);
    name[len] = '\0';
    o->declares = grown;
    o->declares[o->n_declares++] = (PtDeclare){.name = name, .value = d};
    return 0;
}

/* Contract: apply `key` with `value`.  `sign` is +1/-1 for a switch (the
 * boolean it sets; value is what follows the letters, maybe ""), 0 for an
 * INI setting (value is the text after '=').  `what` names the setting in
 * messages.  Returns 0 or 1 with err filled. */
static int apply(CliOptions *o, Key key, int sign, const char *value,
                 const char *what, char *err, size_t n)
{
    long i;
    double d;
    int b = sign > 0;
    int is_switch = sign != 0;
    PtOptions *p = &o->pt;

#define BAD() return fail(err, n, "bad value '%s' for %s", value, what)
#define NEED() \
    do { if (!*value) return fail(err, n, "%s needs a value", what); } while (0)
#define BOOL_ONLY()                                                         \
    do {                                                                    \
        if (is_switch) { if (*value) BAD(); }                               \
        else if (!parse_bool(value, &b)) BAD();                             \
    } while (0)

    switch (key) {
    case K_WIDTH:
    case K_HEIGHT:
        /* POV-Ray truncates a fractional size: ASE's
         * Height=239.99999999999997 renders 239 rows (measured). */
        NEED();
        if (!parse_num(value, &d) || d < 1.0 || d >= CLI_MAX_SIDE + 1.0)
            BAD();
        *(key == K_WIDTH ? &p->width : &p->height) = (int)d;
        return 0;
    case K_VERSION:
        NEED();
        if (!parse_num(value, &d) || d < CLI_VERSION_MIN || d > CLI_VERSION_MAX)
            BAD();
        p->language_version = d;
        return 0;
    case K_THREADS:
        NEED();
        if (!parse_int(value, 0, CLI_MAX_THREADS, &i))
            BAD();
        p->threads = (int)i;
        return 0;
    case K_AA:
    case K_JITTER:
        if (is_switch) {
            if (*value) {
                if (!parse_num(value, &d) || d < 0.0)
                    BAD();
                *(key == K_AA ? &p->aa_threshold : &p->jitter_amount) = d;
            }
        } else if (!parse_bool(value, &b)) {
            BAD();
        }
        *(key == K_AA ? &p->antialias : &p->jitter) = b;
        return 0;
    case K_AA_THRESH:
    case K_JITTER_AMOUNT:
    case K_AA_GAMMA:
    case K_CLOCK:
    case K_DISPLAY_GAMMA:
        NEED();
        if (key == K_DISPLAY_GAMMA && strcasecmp(value, "srgb") == 0) {
            p->display_gamma = 2.2; /* display only: ignored anyway */
            return 0;
        }
        if (!parse_num(value, &d))
            BAD();
        if (key != K_CLOCK && d < 0.0)
            BAD();
        if (key == K_AA_GAMMA && d == 0.0)
            BAD();
        if (key == K_DISPLAY_GAMMA && d == 0.0)
            BAD();
        *(key == K_AA_THRESH       ? &p->aa_threshold
          : key == K_JITTER_AMOUNT ? &p->jitter_amount
          : key == K_AA_GAMMA      ? &p->aa_gamma
          : key == K_CLOCK         ? &p->clock
                                   : &p->display_gamma) = d;
        return 0;
    case K_FILE_GAMMA:
        NEED();
        if (strcasecmp(value, "srgb") == 0) {
            p->file_gamma = 0.0;
            return 0;
        }
        if (!parse_num(value, &d) || d <= 0.0)
            BAD();
        p->file_gamma = d;
        return 0;
    case K_AA_DEPTH:
        NEED();
        if (!parse_int(value, 1, 9, &i))
            BAD();
        p->aa_depth = (int)i;
        return 0;
    case K_AA_METHOD:
        NEED();
        if (!parse_int(value, 1, 2, &i))
            BAD();
        p->aa_method = (int)i;
        return 0;
    case K_QUALITY:
        NEED();
        if (!parse_int(value, 0, 11, &i))
            BAD();
        p->quality = (int)i;
        return 0;
    case K_BITS:
        NEED();
        if (!parse_int(value, 5, 16, &i))
            BAD();
        p->bits_per_channel = (int)i;
        return 0;
    case K_INPUT:
        NEED();
        return set_string(&o->input, value, err, n);
    case K_OUTPUT:
        NEED();
        return set_string(&o->output, value, err, n);
    case K_OUT_TYPE:
        if (is_switch && !*value) { /* +F / -F: Output_To_File */
            o->output_to_file = b;
            return 0;
        }
        NEED();
        if (is_switch && sign < 0) {
            /* -FN etc.: POV-Ray sets the type and turns file output off. */
            if (set_format(o, value, err, n))
                return 1;
            o->output_to_file = 0;
            return 0;
        }
        return set_format(o, value, err, n);
    case K_OUT_TO_FILE:
        BOOL_ONLY();
        o->output_to_file = b;
        return 0;
    case K_OUT_ALPHA:
        BOOL_ONLY();
        p->output_alpha = b;
        return 0;
    case K_LIBPATH:
        NEED();
        return add_lib_path(o, value, err, n);
    case K_DISPLAY:
        /* +D may carry display letters (+D0, +DG...): accepted. */
        if (!is_switch && !parse_bool(value, &b))
            BAD();
        o->display = b;
        return 0;
    case K_VERBOSE:
        BOOL_ONLY();
        p->verbose = b;
        return 0;
    case K_PAUSE:
        BOOL_ONLY();
        o->pause_when_done = b;
        return 0;
    case K_REMOVE_BOUNDS:
        BOOL_ONLY();
        p->keep_bounds = !b;
        return 0;
    case K_SPLIT_UNIONS:
        BOOL_ONLY();
        p->split_unions = b;
        return 0;
    case K_BOUNDING:
        BOOL_ONLY();
        p->bounding_off = !b;
        return 0;
    case K_BOUNDING_THRESHOLD:
        /* +MBn / -MBn set the threshold and turn bounding on / off; a bare
         * +MB only turns it on. */
        if (is_switch)
            p->bounding_off = !b;
        if (!is_switch || *value) {
            NEED();
            if (!parse_int(value, 0, INT_MAX, &i))
                BAD();
            p->bounding_threshold = (int)i;
        }
        return 0;
    case K_START_ROW:
    case K_END_ROW:
    case K_START_COL:
    case K_END_COL:
        NEED();
        if (!parse_num(value, &d) || d < 0.0)
            BAD();
        /* A decimal point with a value <= 1 means a fraction; mark whole
         * pixel numbers by adding nothing, fractions by storing as is and
         * letting finish() tell them apart by the text. */
        if (strchr(value, '.') && d <= 1.0)
            d = -2.0 - d; /* fraction f stored as -2 - f */
        else if (d < 1.0)
            BAD();
        *(key == K_START_ROW   ? &o->start_row
          : key == K_END_ROW   ? &o->end_row
          : key == K_START_COL ? &o->start_col
                               : &o->end_col) = d;
        return 0;
    case K_DECLARE:
        return add_declare(o, value, err, n);
    case K_IGNORE_BOOL:
        if (!is_switch && !parse_bool(value, &b))
            BAD();
        return 0;
    case K_IGNORE_VALUE:
        return 0;
    }
#undef BAD
#undef NEED
#undef BOOL_ONLY
    return fail(err, n, "internal error: unhandled setting %s", what);
}

int cli_apply_switch(CliOptions *o, const char *sw, char *err, size_t n)
{
    int sign;
    if (sw[0] != '+' && sw[0] != '-')
        return fail(err, n, "unknown switch '%s'", sw);
    sign = sw[0] == '+' ? 1 : -1;
    /* Animation (+KFI, +KFF, +KI, +KF, +KC) is not implemented: say so
     * rather than misread it as +K (clock). */
    if (strncasecmp(sw + 1, "KF", 2) == 0 || strncasecmp(sw + 1, "KI", 2) == 0 ||
        strncasecmp(sw + 1, "KC", 2) == 0)
        return fail(err, n, "unsupported switch '%s' (no animation loop)", sw);
    /* +GA, +GD, +GF...: POV-Ray's text streams, accepted and ignored. */
    if (toupper((unsigned char)sw[1]) == 'G' && sw[2] &&
        strchr("ADFRSWIP", toupper((unsigned char)sw[2])))
        return 0;
    for (size_t k = 0; k < sizeof SWITCHES / sizeof SWITCHES[0]; k++) {
        size_t len = strlen(SWITCHES[k].prefix);
        if (strncasecmp(sw + 1, SWITCHES[k].prefix, len) != 0)
            continue;
        return apply(o, SWITCHES[k].key, sign, sw + 1 + len, sw, err, n);
    }
    return fail(err, n, "unknown switch '%s'", sw);
}

int cli_apply_key(CliOptions *o, const char *key, const char *value,
                  char *err, size_t n)
{
    for (size_t k = 0; k < sizeof INI_KEYS / sizeof INI_KEYS[0]; k++)
        if (strcasecmp(key, INI_KEYS[k].name) == 0)
            return apply(o, INI_KEYS[k].key, 0, value, INI_KEYS[k].name, err,
                         n);
    return fail(err, n, "unknown option '%s'", key);
}
