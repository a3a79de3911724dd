build/src/render/setup.o: src/render/setup.c src/render/pipeline.h \
 include/3dgen/render.h include/3dgen/maths.h
src/render/pipeline.h:
include/3dgen/render.h:
include/3dgen/maths.h:
