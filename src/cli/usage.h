/* usage.h — command-line stage: the --help text. */
#ifndef PT_CLI_USAGE_H
#define PT_CLI_USAGE_H

#include <stdio.h>

void cli_print_usage(FILE *fp);

#endif
