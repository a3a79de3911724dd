/* 3dgen/version.h - the library's version, at compile time and at run time.
 * Links against: nothing beyond lib3dgen (C standard library only).
 *
 * MAJOR.MINOR.PATCH; what each kind of release may change is promised at
 * the top of 3dgen/render.h. The Makefile reads the three numbers below
 * (the shared library's file name and pkg-config's Version), so this is
 * the one place they are written. */
#ifndef TG_VERSION_H
#define TG_VERSION_H

#define TG_VERSION_MAJOR 0
#define TG_VERSION_MINOR 9
#define TG_VERSION_PATCH 0

#define TG_VERSION_TEXT_(a, b, c) #a "." #b "." #c
#define TG_VERSION_TEXT(a, b, c) TG_VERSION_TEXT_(a, b, c)
/* "0.9.0": the version of the headers a program was compiled with. */
#define TG_VERSION_STRING TG_VERSION_TEXT(TG_VERSION_MAJOR, TG_VERSION_MINOR, TG_VERSION_PATCH)

/* The version of the library a program runs with ("0.9.0"): with the
 * shared library it may be a later PATCH (or MINOR) than TG_VERSION_STRING. */
const char *tg_version(void);

#endif
