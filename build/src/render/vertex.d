build/src/render/vertex.o: src/render/vertex.c src/render/pipeline.h \
 include/3dgen/render.h include/3dgen/maths.h
src/render/pipeline.h:
include/3dgen/render.h:
include/3dgen/maths.h:
