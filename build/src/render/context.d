build/src/render/context.o: src/render/context.c include/3dgen/render.h \
 include/3dgen/maths.h
include/3dgen/render.h:
include/3dgen/maths.h:
