build/src/maths/trig.o: src/maths/trig.c include/3dgen/maths.h
include/3dgen/maths.h:
