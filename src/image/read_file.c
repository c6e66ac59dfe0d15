/* read_file.c — image input stage: the helpers the built-in decoders
 * (read_tga.c, read_gif.c, read_hdr.c) share: a whole file read into
 * memory, so that every decoder reads from a bounded buffer, and the
 * one check of a header's image size before its pixels are allocated. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "image/imread.h"
#include "util/alloc.h"

/* Files larger than this are refused before reading: far beyond any
 * image_map, and small enough that offsets into the buffer fit an int
 * without care. */
#define IMREAD_MAX_FILE ((long)1 << 30)

int imread_file_bytes(const char *path, unsigned char **data, size_t *len, char *msg, size_t n)
{
    *data = NULL;
    *len = 0;
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        snprintf(msg, n, "cannot open");
        return -1;
    }
    long size = -1;
    if (fseek(fp, 0, SEEK_END) == 0)
        size = ftell(fp);
    if (size < 0 || fseek(fp, 0, SEEK_SET) != 0) {
        fclose(fp);
        snprintf(msg, n, "cannot read the file");
        return -1;
    }
    if (size > IMREAD_MAX_FILE) {
        fclose(fp);
        snprintf(msg, n, "file too large (%ld bytes)", size);
        return -1;
    }
    unsigned char *buf = pt_malloc(size > 0 ? (size_t)size : 1);
    if (!buf) {
        fclose(fp);
        snprintf(msg, n, "out of memory");
        return -1;
    }
    size_t got = fread(buf, 1, (size_t)size, fp);
    fclose(fp);
    if (got != (size_t)size) {
        pt_free(buf);
        snprintf(msg, n, "cannot read the file");
        return -1;
    }
    *data = buf;
    *len = got;
    return 0;
}

int imread_file_with(const char *path, ImreadBytesFn fn, Imread *out, char *msg, size_t n)
{
    unsigned char *d;
    size_t len;
    memset(out, 0, sizeof *out);
    if (imread_file_bytes(path, &d, &len, msg, n))
        return -1;
    int rc = fn(d, len, out, msg, n);
    pt_free(d);
    return rc;
}

int imread_check_size(long w, long h, size_t avail, unsigned per_byte, char *msg, size_t n)
{
    if (w <= 0 || h <= 0) {
        snprintf(msg, n, "empty image (%ld x %ld)", w, h);
        return -1;
    }
    uint64_t np = (uint64_t)w * (uint64_t)h;
    if (w > IMREAD_MAX_SIDE || h > IMREAD_MAX_SIDE || np > IMREAD_MAX_PIXELS) {
        snprintf(msg, n, "image too large (%ld x %ld)", w, h);
        return -1;
    }
    if (np > (uint64_t)avail * per_byte) {
        snprintf(msg, n, "truncated file (%ld x %ld pixels in %zu bytes of data)", w, h, avail);
        return -1;
    }
    return 0;
}

int imread_alloc_pixels(Imread *im, long w, long h, size_t avail, unsigned per_byte, bool index,
                        char *msg, size_t n)
{
    if (imread_check_size(w, h, avail, per_byte, msg, n))
        return -1;
    size_t np = (size_t)w * (size_t)h;
    im->width = (int)w;
    im->height = (int)h;
    im->rgba = pt_malloc(np * 4 * sizeof *im->rgba);
    if (im->rgba && index)
        im->index = pt_malloc(np);
    if (!im->rgba || (index && !im->index)) {
        imread_free(im);
        snprintf(msg, n, "out of memory");
        return -1;
    }
    return 0;
}
