# tests/lang.mk
