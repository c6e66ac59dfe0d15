# tests/cgal/local.mk
