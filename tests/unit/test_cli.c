/* test_cli.c — command-line stage tests: each switch, INI syntax and
 * booleans, long options, precedence of later settings, errors for
 * unknown switches and bad values, the render window and output naming.
 * Expected values follow POV-Ray 3.7's documented options (manual section
 * 3.2) and its measured output naming (see cli_output_path). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/options.h"
#include "util/alloc.h"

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

static char err[CLI_ERR_MAX];

/* Parse a NULL-terminated argument list (argv[0] added). */
static int parse(CliOptions *o, const char *const *args)
{
    char *argv[64];
    int argc = 1;
    argv[0] = (char *)"povtrace";
    for (; *args && argc < 63; args++)
        argv[argc++] = (char *)*args;
    argv[argc] = NULL;
    cli_options_init(o);
    err[0] = '\0';
    return cli_parse_args(o, argc, argv, err, sizeof err);
}

#define ARGS(...) ((const char *const[]){__VA_ARGS__, NULL})

static void test_switches(void)
{
    CliOptions o;
    CHECK(parse(&o, ARGS("+W640", "+H480", "+A0.1", "+AM2", "+R4", "+J0.5",
                         "+WT3", "+UA", "+FN16", "+Q5", "+K0.25",
                         "+Lone", "-Ltwo", "+Iscene.pov", "+Oout.png", "-D",
                         "+V", "+P", "+X", "-GA", "+GD", "+D0")) == 0,
          "full switch set accepted: %s", err);
    CHECK(o.pt.width == 640 && o.pt.height == 480, "+W +H");
    CHECK(o.pt.antialias == 1 && o.pt.aa_threshold == 0.1, "+A0.1");
    CHECK(o.pt.aa_method == 2 && o.pt.aa_depth == 4, "+AM2 +R4");
    CHECK(o.pt.jitter == 1 && o.pt.jitter_amount == 0.5, "+J0.5");
    CHECK(o.pt.threads == 3, "+WT3 (not read as +W)");
    CHECK(o.pt.output_alpha == 1, "+UA");
    CHECK(o.pt.format == PT_FMT_PNG && o.pt.bits_per_channel == 16 &&
              o.format_given,
          "+FN16");
    CHECK(o.pt.quality == 5 && o.pt.clock == 0.25, "+Q5 +K0.25");
    CHECK(o.n_lib_paths == 2 && strcmp(o.lib_paths[0], "one") == 0 &&
              strcmp(o.lib_paths[1], "two") == 0,
          "+L repeatable, in order");
    CHECK(strcmp(o.input, "scene.pov") == 0 && strcmp(o.output, "out.png") == 0,
          "+I +O");
    CHECK(o.pt.verbose == 1 && o.pause_when_done == 1, "+V +P");
    cli_options_free(&o);

    CHECK(parse(&o, ARGS("+A", "-A", "-J", "-UA", "-V")) == 0, "%s", err);
    CHECK(o.pt.antialias == 0 && o.pt.aa_threshold == 0.3 && o.pt.jitter == 0 &&
              o.pt.output_alpha == 0 && o.pt.verbose == 0,
          "minus switches turn off; default threshold kept");
    cli_options_free(&o);

    /* Format letters */
    static const struct {
        const char *sw;
        PtFormat f;
        int rle;
    } F[] = {{"+FN", PT_FMT_PNG, 0}, {"+FP", PT_FMT_PPM, 0},
             {"+FT", PT_FMT_TGA, 0}, {"+FC", PT_FMT_TGA, 1},
             {"+FE", PT_FMT_EXR, 0}, {"+FH", PT_FMT_HDR, 0},
             {"+FJ", PT_FMT_JPEG, 0}, {"+FB", PT_FMT_BMP, 0},
             {"+fn", PT_FMT_PNG, 0}};
    for (size_t i = 0; i < sizeof F / sizeof F[0]; i++) {
        CHECK(parse(&o, ARGS(F[i].sw)) == 0 && o.pt.format == F[i].f &&
                  o.pt.tga_rle == F[i].rle,
              "%s gives format %d", F[i].sw, F[i].f);
        cli_options_free(&o);
    }
    CHECK(parse(&o, ARGS("+FP8")) == 0 && o.pt.bits_per_channel == 8, "+FP8");
    cli_options_free(&o);
    CHECK(parse(&o, ARGS("-F")) == 0 && o.output_to_file == 0, "-F: no file");
    cli_options_free(&o);

    /* Render window: pixels (1-based, inclusive) and fractions. */
    CHECK(parse(&o, ARGS("+W100", "+H50", "+SR11", "+ER20", "+SC0.5",
                         "+EC1.0", "x.pov")) == 0 &&
              cli_options_finish(&o, err, sizeof err) == 0,
          "window: %s", err);
    CHECK(o.pt.start_row == 10 && o.pt.end_row == 20 && o.pt.start_col == 50 &&
              o.pt.end_col == 100,
          "window rows %d..%d cols %d..%d", o.pt.start_row, o.pt.end_row,
          o.pt.start_col, o.pt.end_col);
    cli_options_free(&o);
    CHECK(parse(&o, ARGS("x.pov")) == 0 &&
              cli_options_finish(&o, err, sizeof err) == 0 &&
              o.pt.start_row == 0 && o.pt.end_row == 0,
          "no window: whole image (0,0)");
    cli_options_free(&o);
}

static void test_errors(void)
{
    CliOptions o;
    static const struct {
        const char *arg, *msg;
    } E[] = {
        {"+Zq", "unknown switch '+Zq'"},
        {"+W0", "bad value '0' for +W0"},
        {"+Wabc", "bad value 'abc' for +Wabc"},
        {"+W", "+W needs a value"},
        {"+H-5", "bad value '-5' for +H-5"},
        {"+AM3", "bad value '3' for +AM3"},
        {"+Ax", "bad value 'x' for +Ax"},
        {"+FX", "unknown output file type 'X'"},
        {"+FT16", "bad output file type 'T16'"},
        {"+FN4", "bad output file type 'N4'"},
        {"+UAx", "bad value 'x' for +UAx"},
        {"+KFF10", "unsupported switch '+KFF10'"},
        {"--frobnicate", "unknown option '--frobnicate'"},
        {"--width=abc", "option '--width': bad value 'abc' for Width"},
        {"--version=2", "option '--version' takes no value"},
        {"Widht=3", "unknown option 'Widht'"},
        {"Antialias=maybe", "bad value 'maybe' for Antialias"},
        {"File_Gamma=-1", "bad value '-1' for File_Gamma"},
    };
    for (size_t i = 0; i < sizeof E / sizeof E[0]; i++) {
        int rc = parse(&o, ARGS(E[i].arg));
        CHECK(rc == 1 && strncmp(err, E[i].msg, strlen(E[i].msg)) == 0,
              "%s: rc %d, message '%s', want '%s'", E[i].arg, rc, err,
              E[i].msg);
        cli_options_free(&o);
    }
    CHECK(parse(&o, ARGS("--width")) == 1 &&
              strcmp(err, "option '--width' needs a value") == 0,
          "--width without value: '%s'", err);
    cli_options_free(&o);
    CHECK(parse(&o, ARGS("+W10")) == 0 &&
              cli_options_finish(&o, err, sizeof err) == 1 &&
              strstr(err, "no input file"),
          "no input: '%s'", err);
    cli_options_free(&o);
    printf("errors: %zu bad arguments rejected with their messages\n",
           sizeof E / sizeof E[0] + 2);
}

static void test_ini_and_long(void)
{
    CliOptions o;
    const char *ini =
        "; a comment\n"
        "[Section ignored]\n"
        "Width = 200 ; trailing comment\n"
        "height=100\n"
        "Antialias=yes\n"
        "Antialias_Threshold=0.05\n"
        "Antialias_Depth=2\n"
        "Sampling_Method=2\n"
        "Jitter=on\n"
        "Jitter_Amount=0.25\n"
        "Output_Alpha=true\n"
        "Bits_Per_Color=12\n"
        "Output_File_Type=P\n"
        "Library_Path=\"/a dir\"\n"
        "Library_Path=/b\n"
        "Work_Threads=2\n"
        "Display=off\n"
        "Verbose=1\n"
        "Pause_When_Done=no\n"
        "Quality=7\n"
        "Clock=1.5\n"
        "File_Gamma=2.2\n"
        "Display_Gamma=sRGB\n"
        "Antialias_Gamma=1.8\n"
        "Input_File_Name=ini.pov\n"
        "Output_File_Name=ini_out\n"
        "+W300 -UA\n";
    cli_options_init(&o);
    CHECK(cli_parse_ini_text(&o, ini, "t.ini", err, sizeof err) == 0, "ini: %s",
          err);
    CHECK(o.pt.width == 300 && o.pt.height == 100,
          "Width then +W300 on a later line: %d", o.pt.width);
    CHECK(o.pt.antialias && o.pt.aa_threshold == 0.05 && o.pt.aa_depth == 2 &&
              o.pt.aa_method == 2,
          "antialias keys");
    CHECK(o.pt.jitter && o.pt.jitter_amount == 0.25, "jitter keys");
    CHECK(o.pt.output_alpha == 0, "Output_Alpha=true then -UA");
    CHECK(o.pt.bits_per_channel == 12 && o.pt.format == PT_FMT_PPM,
          "Bits_Per_Color, Output_File_Type");
    CHECK(o.n_lib_paths == 2 && strcmp(o.lib_paths[0], "/a dir") == 0,
          "quoted Library_Path");
    CHECK(o.pt.threads == 2 && o.pt.verbose && !o.pause_when_done &&
              o.pt.quality == 7 && o.pt.clock == 1.5,
          "threads verbose pause quality clock");
    CHECK(o.pt.file_gamma == 2.2 && o.pt.aa_gamma == 1.8, "gammas");
    CHECK(strcmp(o.input, "ini.pov") == 0 && strcmp(o.output, "ini_out") == 0,
          "file names");
    cli_options_free(&o);

    /* Booleans, all spellings, case-insensitive. */
    const char *yes[] = {"on", "true", "yes", "1", "ON", "True"};
    const char *no[] = {"off", "false", "no", "0", "OFF", "No"};
    for (int i = 0; i < 6; i++) {
        cli_options_init(&o);
        CHECK(cli_apply_key(&o, "antialias", yes[i], err, sizeof err) == 0 &&
                  o.pt.antialias == 1,
              "Antialias=%s", yes[i]);
        CHECK(cli_apply_key(&o, "Antialias", no[i], err, sizeof err) == 0 &&
                  o.pt.antialias == 0,
              "Antialias=%s", no[i]);
        cli_options_free(&o);
    }
    cli_options_init(&o);
    CHECK(cli_parse_ini_text(&o, "Width=10\nWidth=x\n", "bad.ini", err,
                             sizeof err) == 1 &&
              strcmp(err, "bad.ini:2: bad value 'x' for Width") == 0,
          "INI error names file and line: '%s'", err);
    cli_options_free(&o);

    /* Exporters' INI files (ASE, Jmol): a fractional size is truncated as
     * POV-Ray 3.7 does (measured: Width=12.5 Height=9.999 gave 12x9,
     * +W10.9 +H7.99 gave 10x7); Warning_Level is accepted; Version= and
     * +MV set the language version. */
    cli_options_init(&o);
    CHECK(cli_parse_ini_text(&o,
                             "Width=320\nHeight=239.99999999999997\nWarning_Level=5\n"
                             "Output_to_File=True\nVersion=3.1\n",
                             "ase.ini", err, sizeof err) == 0 &&
              o.pt.width == 320 && o.pt.height == 239 && o.pt.language_version == 3.1,
          "ASE/Jmol INI: %s (%dx%d, version %g)", err, o.pt.width, o.pt.height,
          o.pt.language_version);
    CHECK(cli_apply_switch(&o, "+W10.9", err, sizeof err) == 0 && o.pt.width == 10 &&
              cli_apply_switch(&o, "+H7.99", err, sizeof err) == 0 && o.pt.height == 7,
          "+W10.9 +H7.99: %dx%d", o.pt.width, o.pt.height);
    CHECK(cli_apply_switch(&o, "+MV3.6", err, sizeof err) == 0 &&
              o.pt.language_version == 3.6 &&
              cli_apply_switch(&o, "+WL2", err, sizeof err) == 0,
          "+MV3.6 +WL2: %s", err);
    CHECK(cli_apply_switch(&o, "+H0.5", err, sizeof err) == 1 &&
              strcmp(err, "bad value '0.5' for +H0.5") == 0,
          "+H0.5 (0 rows): '%s'", err);
    /* Remove_Bounds (+UR, default on) and Split_Unions (+SU, default off). */
    CHECK(o.pt.keep_bounds == 0 && o.pt.split_unions == 0, "bounds defaults");
    CHECK(cli_apply_switch(&o, "-UR", err, sizeof err) == 0 && o.pt.keep_bounds == 1 &&
              cli_apply_switch(&o, "+UR", err, sizeof err) == 0 && o.pt.keep_bounds == 0 &&
              cli_apply_switch(&o, "+SU", err, sizeof err) == 0 && o.pt.split_unions == 1,
          "-UR +UR +SU: %s", err);
    CHECK(cli_parse_ini_text(&o, "Remove_Bounds=off\nSplit_Unions=false\n", "b.ini", err,
                             sizeof err) == 0 &&
              o.pt.keep_bounds == 1 && o.pt.split_unions == 0,
          "Remove_Bounds=off Split_Unions=false: %s", err);
    CHECK(o.pt.bounding_threshold == 0 && o.pt.bounding_off == 0 &&
              cli_apply_switch(&o, "+MB3", err, sizeof err) == 0 && o.pt.bounding_threshold == 3 &&
              cli_apply_switch(&o, "-MB", err, sizeof err) == 0 && o.pt.bounding_off == 1 &&
              o.pt.bounding_threshold == 3 && cli_apply_switch(&o, "+MB", err, sizeof err) == 0 &&
              o.pt.bounding_off == 0,
          "+MB3 -MB +MB: %s", err);
    CHECK(cli_parse_ini_text(&o, "Bounding=off\nBounding_Threshold=5\n", "b.ini", err,
                             sizeof err) == 0 &&
              o.pt.bounding_off == 1 && o.pt.bounding_threshold == 5,
          "Bounding=off Bounding_Threshold=5: %s", err);
    CHECK(cli_apply_switch(&o, "+MBx", err, sizeof err) == 1 &&
              strcmp(err, "bad value 'x' for +MBx") == 0,
          "+MBx: '%s'", err);
    CHECK(cli_parse_ini_text(&o, "Remove_Bounds=maybe\n", "b.ini", err, sizeof err) == 1 &&
              strcmp(err, "b.ini:1: bad value 'maybe' for Remove_Bounds") == 0,
          "Remove_Bounds=maybe: '%s'", err);
    CHECK(cli_apply_switch(&o, "+MV9", err, sizeof err) == 1 &&
              strcmp(err, "bad value '9' for +MV9") == 0,
          "+MV9: '%s'", err);
    cli_options_free(&o);

    /* Long options and command-line Key=Value; precedence by order. */
    CHECK(parse(&o, ARGS("--width", "64", "--height=32", "--antialias=0.2",
                         "--threads=4", "--library-path", "/inc",
                         "--output=o.png", "--input=i.pov", "+W65",
                         "File_Gamma=1.0", "--alpha")) == 0,
          "long options: %s", err);
    CHECK(o.pt.width == 65 && o.pt.height == 32, "--width 64 then +W65");
    CHECK(o.pt.antialias && o.pt.aa_threshold == 0.2, "--antialias=0.2");
    CHECK(o.pt.threads == 4 && o.n_lib_paths == 1 && o.pt.output_alpha,
          "--threads --library-path --alpha");
    CHECK(o.pt.file_gamma == 1.0, "File_Gamma=1.0 on the command line");
    CHECK(strcmp(o.output, "o.png") == 0 && strcmp(o.input, "i.pov") == 0,
          "--output --input");
    cli_options_free(&o);
    CHECK(parse(&o, ARGS("+W10", "--width=20", "+W30")) == 0 &&
              o.pt.width == 30,
          "last of +W/--width wins");
    cli_options_free(&o);
    CHECK(parse(&o, ARGS("--help")) == 0 && o.show_help, "--help");
    cli_options_free(&o);
    CHECK(parse(&o, ARGS("--version")) == 0 && o.show_version, "--version");
    cli_options_free(&o);

    /* An INI file named on the command line, applied at its position. */
    char path[] = "/tmp/pt-test-cli-XXXXXX.ini";
    int fd = mkstemps(path, 4);
    CHECK(fd >= 0, "mkstemps");
    if (fd >= 0) {
        const char *t = "Width=111\nHeight=77\n";
        CHECK(write(fd, t, strlen(t)) == (ssize_t)strlen(t), "write ini");
        close(fd);
        CHECK(parse(&o, ARGS("+W5", path, "+H9")) == 0 && o.pt.width == 111 &&
                  o.pt.height == 9,
              "ini in argv order: %dx%d (%s)", o.pt.width, o.pt.height, err);
        cli_options_free(&o);
        unlink(path);
        CHECK(parse(&o, ARGS(path)) == 1 && strstr(err, "cannot read INI file"),
              "missing INI: '%s'", err);
        cli_options_free(&o);
    }
}

static void check_out(const char *const *args, const char *want,
                      PtFormat fmt)
{
    CliOptions o;
    char *p;
    parse(&o, args);
    p = cli_output_path(&o);
    CHECK(p && strcmp(p, want) == 0 && o.pt.format == fmt,
          "output path '%s' format %d, want '%s' format %d", p ? p : "(null)",
          o.pt.format, want, fmt);
    pt_free(p);
    cli_options_free(&o);
}

static void test_output_names(void)
{
    char dir[] = "/tmp/pt-test-cli-dir-XXXXXX";
    char args_o[128], want[160];
    check_out(ARGS("scenes/ball.pov"), "scenes/ball.png", PT_FMT_PNG);
    check_out(ARGS("/a/b/ball.pov", "+FP"), "/a/b/ball.ppm", PT_FMT_PPM);
    check_out(ARGS("ball.pov", "+FE"), "ball.exr", PT_FMT_EXR);
    check_out(ARGS("ball.pov", "+Oname"), "name.png", PT_FMT_PNG);
    check_out(ARGS("ball.pov", "+Oz.v1"), "z.v1.png", PT_FMT_PNG);
    check_out(ARGS("ball.pov", "+FP", "+Ox.png"), "x.png.ppm", PT_FMT_PPM);
    check_out(ARGS("ball.pov", "+FT", "+Ow.TGA"), "w.TGA", PT_FMT_TGA);
    check_out(ARGS("ball.pov", "+Oy.tga"), "y.tga", PT_FMT_TGA);
    check_out(ARGS("ball.pov", "+Oout/"), "out/ball.png", PT_FMT_PNG);
    check_out(ARGS("ball.pov", "-O-"), "-", PT_FMT_PNG);
    check_out(ARGS("ball", "+FJ"), "ball.jpg", PT_FMT_JPEG);
    if (mkdtemp(dir)) {
        snprintf(args_o, sizeof args_o, "+O%s", dir);
        snprintf(want, sizeof want, "%s/ball.png", dir);
        check_out(ARGS("x/ball.pov", args_o), want, PT_FMT_PNG);
        rmdir(dir);
    }
}

/* Declare=NAME=VALUE, from INI text and as command-line arguments, with
 * POV-Ray 3.7's rules (measured: first of a name wins, nothing declared
 * without a value). */
static void test_declare(void)
{
    CliOptions o;
    char err[CLI_ERR_MAX];
    const char *ini = "Declare=A=2.5\n"
                      "Declare=B=0x10 ; comment\n"
                      "Declare=A=7\n"
                      "Declare=C=\n"
                      "Declare=D\n"
                      "declare=_e1=-1e3\n"
                      "Input_File_Name=x.pov\n";
    cli_options_init(&o);
    CHECK(cli_parse_ini_text(&o, ini, "d.ini", err, sizeof err) == 0, "declare ini: %s", err);
    CHECK(o.n_declares == 3, "three names declared: %d", o.n_declares);
    CHECK(o.n_declares == 3 && strcmp(o.declares[0].name, "A") == 0 &&
              o.declares[0].value == 2.5,
          "first Declare=A wins");
    CHECK(o.n_declares == 3 && strcmp(o.declares[1].name, "B") == 0 &&
              o.declares[1].value == 16.0,
          "hexadecimal value");
    CHECK(o.n_declares == 3 && strcmp(o.declares[2].name, "_e1") == 0 &&
              o.declares[2].value == -1000.0,
          "key case-insensitive, name kept");
    CHECK(cli_options_finish(&o, err, sizeof err) == 0 && o.pt.n_declares == 3 &&
              o.pt.declares == o.declares,
          "finish hands the declares to the library");
    cli_options_free(&o);

    const char *bad[][2] = {
        {"Declare=V=abc", "bad value 'abc' for Declare=V (a float is needed)"},
        {"Declare=V=1+2", "bad value '1+2' for Declare=V (a float is needed)"},
        {"Declare=2x=1", "Declare=2x=1: '2x' is not an identifier"},
        {"Declare==1", "Declare==1: '' is not an identifier"},
        {"Declare=V=\"s\"", "Declare=V=\"s\": only a float can be declared"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char *argv[] = {"povtrace", (char *)bad[i][0], NULL};
        cli_options_init(&o);
        int rc = cli_parse_args(&o, 2, argv, err, sizeof err);
        CHECK(rc == 1 && strcmp(err, bad[i][1]) == 0, "%s: rc %d, '%s'", bad[i][0], rc, err);
        cli_options_free(&o);
    }
}

int main(void)
{
    test_declare();
    test_switches();
    test_errors();
    test_ini_and_long();
    test_output_names();
    printf("%d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
