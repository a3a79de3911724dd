build/src/render/fragment.o: src/render/fragment.c src/render/pipeline.h \
 include/3dgen/render.h include/3dgen/maths.h
src/render/pipeline.h:
include/3dgen/render.h:
include/3dgen/maths.h:
