/* runcmd.c — bench: run a command N times and report the median wall time
 * and the median peak resident set size of the child (from wait4's rusage),
 * so start-up cost is measured without a timing wrapper's own overhead.
 *
 *   runcmd [-o FILE] N cmd [args...]
 *       ->  "median_ms=<f> min_ms=<f> median_rss_kb=<n>"
 * The command's stdout/stderr go to /dev/null, or with -o are appended to
 * FILE (so a caller can read what the program reported, e.g. its parse
 * time); a failing run is an error. */
#define _GNU_SOURCE
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    const char *out = "/dev/null";
    if (argc > 2 && strcmp(argv[1], "-o") == 0) {
        out = argv[2];
        argc -= 2;
        argv += 2;
    }
    if (argc < 3) {
        fprintf(stderr, "usage: runcmd [-o FILE] N cmd [args...]\n");
        return 2;
    }
    int n = atoi(argv[1]);
    if (n < 1)
        n = 1;
    double *ms = calloc((size_t)n, sizeof *ms), *kb = calloc((size_t)n, sizeof *kb);
    double *cpu = calloc((size_t)n, sizeof *cpu);
    if (!ms || !kb || !cpu)
        return 2;
    for (int i = 0; i < n; i++) {
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        pid_t pid = fork();
        if (pid < 0)
            return 2;
        if (pid == 0) {
            int fd = open(out, O_WRONLY | O_CREAT | O_APPEND, 0644);
            if (fd < 0)
                _exit(126);
            dup2(fd, 1);
            dup2(fd, 2);
            execvp(argv[2], argv + 2);
            _exit(127);
        }
        int st;
        struct rusage ru;
        if (wait4(pid, &st, 0, &ru) < 0)
            return 2;
        clock_gettime(CLOCK_MONOTONIC, &t1);
        if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
            fprintf(stderr, "runcmd: '%s' failed (status %d)\n", argv[2], st);
            return 1;
        }
        ms[i] = (t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6;
        kb[i] = (double)ru.ru_maxrss;
        cpu[i] = (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
                 (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
    }
    qsort(ms, (size_t)n, sizeof *ms, cmp_d);
    qsort(kb, (size_t)n, sizeof *kb, cmp_d);
    qsort(cpu, (size_t)n, sizeof *cpu, cmp_d);
    printf("median_ms=%.3f min_ms=%.3f median_rss_kb=%.0f median_cpu_ms=%.3f\n", ms[n / 2], ms[0],
           kb[n / 2], cpu[n / 2]);
    free(cpu);
    free(ms);
    free(kb);
    return 0;
}
