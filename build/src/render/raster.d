build/src/render/raster.o: src/render/raster.c src/render/pipeline.h \
 include/3dgen/render.h include/3dgen/maths.h
src/render/pipeline.h:
include/3dgen/render.h:
include/3dgen/maths.h:
