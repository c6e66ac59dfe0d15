# src/lang/local.mk — the scene language: lexer, directives, expressions, parser.
libpovtrace_a_SOURCES += src/lang/keywords.h src/lang/lang.h src/lang/diag.c \
	src/lang/lexer.c src/lang/symtab.c src/lang/stream.c src/lang/expr.c \
	src/lang/xform.c src/lang/texture.c src/lang/objects.c src/lang/items.c \
	src/lang/api.c
libpovtrace_a_SOURCES += src/lang/flow.c src/lang/macro.c src/lang/dirio.c \
	src/lang/builtin.c src/lang/array.c src/lang/func.h src/lang/func.c \
	src/lang/funcparse.c src/lang/pattern.c src/lang/atmos.c \
	src/lang/radsettings.c src/lang/compact.c src/lang/imagemap.c src/lang/material.c
