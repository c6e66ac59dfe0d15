# render module: camera rays, shading, tracing, sampling, the threaded driver,
# and the acceleration structure it traces through (src/accel/)
libpovtrace_a_SOURCES += src/render/render.h src/render/camera.c src/render/shade.c \
	src/render/trace.c src/render/sample.c src/render/render.c src/render/area.c \
	src/render/pattern.h src/render/pattern.c src/render/imagemap.c src/render/noise.c src/render/atmos.c \
	src/render/radiosity.h src/render/radiosity.c src/render/radiosity_cache.h src/render/radiosity_grid.c \
	src/accel/bvh.h src/accel/box4.h src/accel/bvh.c src/accel/bvh_build.c
# noise.c's measured tables, written by scripts/measure-noise.py
EXTRA_DIST += src/render/noise_table.inc scripts/measure-noise.py
