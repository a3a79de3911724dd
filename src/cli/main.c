#include <stdio.h>
int main(void){puts("3dgen");return 0;}
