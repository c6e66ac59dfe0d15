/* read_jpeg.c — image input stage: JPEG files for image_map, through
 * libjpeg (libjpeg62-turbo), linked when configure finds it: the library
 * OpenImageIO decodes JPEG with, used with the same defaults (integer
 * IDCT, fancy upsampling), so the samples are the same.  Grey files are
 * widened to RGB by libjpeg.  CMYK and YCCK files are left to the
 * OpenImageIO module (IMREAD_DEFER).  Without libjpeg this file
 * compiles to nothing and every JPEG goes to the module. */
#ifdef PT_HAVE_LIBJPEG
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

#include <jerror.h>
#include <jpeglib.h>

#include "image/imread.h"
#include "util/alloc.h"

/* Most pixels one byte of JPEG data can stand for: an 8x8 block of one
 * colour takes a few bits per component; 2x2 chroma subsampling makes it
 * 16x16.  Beyond any real file; it stops a short file from asking for a
 * large image. */
#define JPEG_PER_BYTE 1024

typedef struct JpegErr {
    struct jpeg_error_mgr mgr;
    jmp_buf jump;
    char *msg;
    size_t n;
    bool ended; /* libjpeg met the end of the data before the image's end */
} JpegErr;

static void jpeg_fail(j_common_ptr cinfo)
{
    JpegErr *e = (JpegErr *)cinfo->err;
    char text[JMSG_LENGTH_MAX];
    (*cinfo->err->format_message)(cinfo, text);
    snprintf(e->msg, e->n, "%s", text);
    longjmp(e->jump, 1);
}

/* Warnings are not shown (corrupt data libjpeg can live with), but the
 * end of the data in mid-image, which libjpeg pads with grey, is noted:
 * the file is reported as truncated. */
static void jpeg_quiet(j_common_ptr cinfo, int level)
{
    JpegErr *e = (JpegErr *)cinfo->err;
    if (level < 0 && cinfo->err->msg_code == JWRN_JPEG_EOF)
        e->ended = true;
}

/* The decode proper, once the error manager is armed; libjpeg errors
 * longjmp past this frame to imread_jpeg_bytes (nothing here is live
 * across it: the rows go straight into out). */
static __attribute__((noinline)) int jpeg_rows(struct jpeg_decompress_struct *ci, Imread *out,
                                               unsigned char *row, const JpegErr *err, char *msg,
                                               size_t n)
{
    int w = out->width;
    while (ci->output_scanline < ci->output_height) {
        JSAMPROW r = row;
        size_t y = ci->output_scanline;
        if (jpeg_read_scanlines(ci, &r, 1) != 1 || err->ended) {
            snprintf(msg, n, "truncated JPEG file");
            return -1;
        }
        float *o = out->rgba + y * (size_t)w * 4;
        for (int x = 0; x < w; x++, o += 4) {
            o[0] = row[3 * x] / 255.0f;
            o[1] = row[3 * x + 1] / 255.0f;
            o[2] = row[3 * x + 2] / 255.0f;
            o[3] = 1.0f;
        }
    }
    return 0;
}

int imread_jpeg_bytes(const unsigned char *d, size_t len, Imread *out, char *msg, size_t n)
{
    memset(out, 0, sizeof *out);
    if (len < 3 || d[0] != 0xff || d[1] != 0xd8) {
        snprintf(msg, n, "not a JPEG file");
        return -1;
    }
    struct jpeg_decompress_struct ci;
    JpegErr err;
    unsigned char *volatile row = NULL;
    ci.err = jpeg_std_error(&err.mgr);
    err.mgr.error_exit = jpeg_fail;
    err.mgr.emit_message = jpeg_quiet;
    err.msg = msg;
    err.n = n;
    err.ended = false;
    if (setjmp(err.jump)) {
        jpeg_destroy_decompress(&ci);
        pt_free(row);
        imread_free(out);
        return -1;
    }
    jpeg_create_decompress(&ci);
    jpeg_mem_src(&ci, d, (unsigned long)len);
    jpeg_read_header(&ci, TRUE);
    if (ci.jpeg_color_space == JCS_CMYK || ci.jpeg_color_space == JCS_YCCK) {
        jpeg_destroy_decompress(&ci);
        snprintf(msg, n, "CMYK JPEG");
        return IMREAD_DEFER;
    }
    ci.out_color_space = JCS_RGB;
    jpeg_start_decompress(&ci);
    if (ci.output_components != 3) {
        snprintf(msg, n, "JPEG with %d components", ci.output_components);
        longjmp(err.jump, 1);
    }
    if (imread_alloc_pixels(out, (long)ci.output_width, (long)ci.output_height, len, JPEG_PER_BYTE,
                            false, msg, n)) {
        jpeg_destroy_decompress(&ci);
        return -1;
    }
    row = pt_malloc((size_t)ci.output_width * 3);
    if (!row) {
        snprintf(msg, n, "out of memory");
        longjmp(err.jump, 1);
    }
    int rc = jpeg_rows(&ci, out, row, &err, msg, n);
    if (rc == 0)
        jpeg_finish_decompress(&ci);
    jpeg_destroy_decompress(&ci);
    pt_free(row);
    if (rc)
        imread_free(out);
    return rc;
}

int imread_jpeg(const char *path, Imread *out, char *msg, size_t n)
{
    return imread_file_with(path, imread_jpeg_bytes, out, msg, n);
}
#else
typedef int pt_read_jpeg_unused; /* ISO C: a translation unit is not empty */
#endif
