AC_PREREQ([2.69])
AC_INIT([povtrace], [0.1.0], [], [povtrace])
AC_CONFIG_SRCDIR([include/povtrace.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Wno-portability silent-rules])
AM_SILENT_RULES([yes])
# C at -O3 unless the user sets CFLAGS (issue 6): against -O2, 5-10 % less
# CPU time on the conformance scenes (perf task-clock, min of 5, 960x720,
# basics 157 -> 141 ms, showcase 653 -> 598 ms under load 8) and the same
# bytes in every scene's picture (-std=c11 keeps floating-point
# contraction off, and no -ffast-math: no reassociation).  C++ (the CGAL
# checks) keeps autoconf's -O2.
: ${CFLAGS="-g -O3"}
AC_PROG_CC
AC_PROG_CXX
AM_PROG_AR
AC_PROG_RANLIB
PKG_PROG_PKG_CONFIG

AC_CHECK_LIB([m], [sqrt])
AC_CHECK_LIB([dl], [dlopen])
AX_PTHREAD_FLAGS="-pthread"
AC_SUBST([PTHREAD_CFLAGS], [-pthread])
AC_SUBST([PTHREAD_LIBS], [-pthread])

PKG_CHECK_MODULES([PNG], [libpng])

# OpenImageIO: optional; builds the on-demand module for non-PNG formats.
PKG_CHECK_MODULES([OIIO], [OpenImageIO], [have_oiio=yes], [have_oiio=no])
AM_CONDITIONAL([HAVE_OIIO], [test "x$have_oiio" = xyes])

# libjpeg (Debian libjpeg62-turbo-dev, the library OpenImageIO itself
# decodes JPEG with): optional; with it JPEG image_maps are decoded in the
# library, without it through the OpenImageIO module.  Linking it costs
# ~0.1 M instructions and ~0.1 MB at each start (doc/speed.md).
AC_ARG_WITH([libjpeg], [AS_HELP_STRING([--without-libjpeg],
    [read JPEG image_maps through the OpenImageIO module only])], [], [with_libjpeg=check])
have_jpeg=no
AS_IF([test "x$with_libjpeg" != xno],
    [AC_CHECK_HEADER([jpeglib.h],
        [AC_CHECK_LIB([jpeg], [jpeg_read_header], [have_jpeg=yes])])])
AS_IF([test "x$have_jpeg" = xyes],
    [AC_DEFINE([PT_HAVE_LIBJPEG], [1], [JPEG image_maps through libjpeg])
     AC_SUBST([JPEG_LIBS], [-ljpeg])],
    [AS_IF([test "x$with_libjpeg" = xyes], [AC_MSG_ERROR([libjpeg not found])])
     AC_SUBST([JPEG_LIBS], [])])

# CGAL (header-only in Debian 12) with GMP/MPFR: tests only.
AC_LANG_PUSH([C++])
AC_CHECK_HEADER([CGAL/Exact_predicates_exact_constructions_kernel.h], [have_cgal=yes], [have_cgal=no])
AC_LANG_POP([C++])
AM_CONDITIONAL([HAVE_CGAL], [test "x$have_cgal" = xyes])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
echo "povtrace: OpenImageIO module: $have_oiio; libjpeg: $have_jpeg; CGAL exact checks: $have_cgal"
