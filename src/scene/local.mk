libpovtrace_a_SOURCES += src/scene/arena.c src/scene/arena.h \
	src/scene/scene.h src/scene/scene.c src/scene/object.c src/scene/options.c src/scene/ptscene.h
