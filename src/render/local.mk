# render module: camera rays, shading, tracing, sampling, the threaded driver
libpovtrace_a_SOURCES += src/render/render.h src/render/camera.c src/render/shade.c \
	src/render/trace.c src/render/sample.c src/render/render.c
