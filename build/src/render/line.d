build/src/render/line.o: src/render/line.c src/render/pipeline.h \
 include/3dgen/render.h include/3dgen/maths.h
src/render/pipeline.h:
include/3dgen/render.h:
include/3dgen/maths.h:
