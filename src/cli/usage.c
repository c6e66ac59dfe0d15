/* usage.c — command-line stage: the --help text (kept out of main.c so the
 * option list is in one place). */
#include "cli/usage.h"
#include "povtrace.h"

static const char USAGE[] =
    "Usage: povtrace [options] [file.ini ...] scene.pov\n"
    "Render a POV-Ray 3.7 scene.  POV-Ray's switches, INI files and these\n"
    "GNU-style options are accepted; later settings override earlier ones.\n"
    "\n"
    "  +Ifile  --input=FILE       scene file ('-' = standard input)\n"
    "  +Ofile  --output=FILE      output file ('-' = standard output;\n"
    "                             default: scene name + extension, next to\n"
    "                             the scene)\n"
    "  +Wn +Hn --width --height   image size (default 320x240)\n"
    "  +A[t] -A  --antialias[=t]  anti-aliasing on/off, threshold t (0.3)\n"
    "  +AMn                       sampling method 1 or 2\n"
    "  +Rn                        anti-aliasing depth (3)\n"
    "  +J[a] -J                   jitter on/off, amount a\n"
    "  +Ldir   --library-path=DIR include directory (repeatable)\n"
    "  +WTn    --threads=N        worker threads (0 = all cores)\n"
    "  +Fx[n]                     output type: N PNG (default), P PPM,\n"
    "                             T TGA, C TGA RLE, E OpenEXR, H HDR,\n"
    "                             J JPEG, B BMP; n = bits (N, P: 5..16);\n"
    "                             -F: no output file\n"
    "  +UA     --alpha            alpha channel from the background\n"
    "  +Qn     --quality=N        quality 0..11 (accepted)\n"
    "  +Kn.n                      clock value\n"
    "  +SRn +ERn +SCn +ECn        render window (pixels, or 0.n fractions)\n"
    "  +V      --verbose          statistics on standard error\n"
    "  +D -D +P -P +X +GA ...     accepted; no display in povtrace\n"
    "  File_Gamma=x|sRGB          output gamma (INI setting, default sRGB)\n"
    "  Key=Value                  any INI setting on the command line\n"
    "          --help             this text\n"
    "          --version          print the version\n"
    "\n"
    "Formats other than PNG and PPM need the OpenImageIO module\n"
    "(povtrace_oiio.so), loaded only when such a format is asked for.\n";

void cli_print_usage(FILE *fp)
{
    fputs(USAGE, fp);
}
