# image module: PNG (libpng) and PPM in the library, and for image_map input
# TGA, GIF and Radiance HDR too, and JPEG through libjpeg when configure
# finds it; every other format in the OpenImageIO module povtrace_oiio.so,
# dlopen()ed on demand.
libpovtrace_a_SOURCES += src/image/image.h src/image/encode.c \
	src/image/png.c src/image/ppm.c src/image/write.c src/image/oiio.c \
	src/image/oiio_module.h src/image/render_to_file.c \
	src/image/imread.h src/image/read_png.c src/image/read_ppm.c src/image/read_oiio.c \
	src/image/read_file.c src/image/read_tga.c src/image/read_gif.c src/image/read_hdr.c \
	src/image/read_jpeg.c
EXTRA_DIST += src/image/oiio_module.cpp

if HAVE_OIIO
ptmod_PROGRAMS += povtrace_oiio.so
povtrace_oiio_so_SOURCES = src/image/oiio_module.cpp src/image/oiio_module.h
povtrace_oiio_so_CXXFLAGS = $(AM_CXXFLAGS) -fPIC -fvisibility=hidden $(OIIO_CFLAGS)
povtrace_oiio_so_LDFLAGS = -shared -fPIC
povtrace_oiio_so_LDADD = $(OIIO_LIBS)
endif
