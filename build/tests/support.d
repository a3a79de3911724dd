build/tests/support.o: tests/support.c tests/support.h \
 include/3dgen/image.h include/3dgen/sha256.h
tests/support.h:
include/3dgen/image.h:
include/3dgen/sha256.h:
