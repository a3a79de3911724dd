build/src/render/framebuffer.o: src/render/framebuffer.c \
 include/3dgen/render.h include/3dgen/maths.h
include/3dgen/render.h:
include/3dgen/maths.h:
