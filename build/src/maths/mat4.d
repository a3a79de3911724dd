build/src/maths/mat4.o: src/maths/mat4.c include/3dgen/maths.h
include/3dgen/maths.h:
