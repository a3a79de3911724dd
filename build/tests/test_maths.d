build/tests/test_maths.o: tests/test_maths.c tests/support.h \
 include/3dgen/maths.h
tests/support.h:
include/3dgen/maths.h:
