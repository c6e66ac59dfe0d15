/* options.h — command-line stage: POV-Ray style switches, INI files and
 * GNU long options turned into render options.  Pure functions (no output,
 * no exit) so that tests call them directly. */
#ifndef PT_CLI_OPTIONS_H
#define PT_CLI_OPTIONS_H

#include <stddef.h>

#include "povtrace.h"

#define CLI_ERR_MAX 512
#define CLI_INI_DEPTH_MAX 8 /* INI files naming INI files: recursion guard */

typedef struct CliOptions {
    PtOptions pt;         /* library options (library_paths set by finish) */
    char *input;          /* Input_File_Name, NULL if none                  */
    char *output;         /* Output_File_Name as given, NULL if none        */
    int format_given;     /* +F / Output_File_Type seen                     */
    int output_to_file;   /* Output_To_File (-F turns it off)               */
    char **lib_paths;     /* Library_Path / +L, in order                    */
    int n_lib_paths;
    PtDeclare *declares;  /* Declare=NAME=VALUE, first of each name kept    */
    int n_declares;
    /* Render window as given: value > 1 (or an integer) is a 1-based pixel
     * number, a decimal in [0,1] a fraction; < 0 = not given. */
    double start_row, end_row, start_col, end_col;
    int display, pause_when_done; /* accepted, ignored (no display)      */
    int show_help, show_version;
    int ini_depth;
} CliOptions;

void cli_options_init(CliOptions *o);
void cli_options_free(CliOptions *o);

/* Apply argv[1..argc-1] in order (later settings win).  Bare arguments
 * ending in .ini are INI files (read at that point), others the input
 * scene.  Returns 0, or 1 with a one-line message in err (no prefix). */
int cli_parse_args(CliOptions *o, int argc, char *const *argv, char *err,
                   size_t errlen);

/* Apply one POV-Ray switch ("+W640", "-UA"). */
int cli_apply_switch(CliOptions *o, const char *sw, char *err, size_t errlen);

/* Apply one INI setting (key case-insensitive). */
int cli_apply_key(CliOptions *o, const char *key, const char *value,
                  char *err, size_t errlen);

/* Apply INI text; `name` is used in messages ("name:line: ..."). */
int cli_parse_ini_text(CliOptions *o, const char *text, const char *name,
                       char *err, size_t errlen);
int cli_parse_ini_file(CliOptions *o, const char *path, char *err,
                       size_t errlen);

/* After parsing: resolve the render window against width/height, point
 * pt.library_paths at lib_paths and pt.declares at declares, check
 * consistency.  Returns 0 or 1. */
int cli_options_finish(CliOptions *o, char *err, size_t errlen);

/* The output file path POV-Ray would use (see doc/cli.md), malloc'd, or
 * NULL when out of memory.  Also sets o->pt.format when it was AUTO. */
char *cli_output_path(CliOptions *o);

#endif
