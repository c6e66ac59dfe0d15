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

# CGAL (header-only in Debian 12) with GMP/MPFR: tests only.
AC_LANG_PUSH([C++])
AC_CHECK_HEADER([CGAL/Exact_predicates_exact_constructions_kernel.h], [have_cgal=yes], [have_cgal=no])
AC_LANG_POP([C++])
AM_CONDITIONAL([HAVE_CGAL], [test "x$have_cgal" = xyes])

AC_CONFIG_FILES([Makefile])
AC_OUTPUT
echo "povtrace: OpenImageIO module: $have_oiio; CGAL exact checks: $have_cgal"
