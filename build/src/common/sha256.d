build/src/common/sha256.o: src/common/sha256.c include/3dgen/sha256.h
include/3dgen/sha256.h:
