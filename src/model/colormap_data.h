/* The colour maps' published tables (colormap_data.c). Internal to
 * src/model/. */
#ifndef TG_COLORMAP_DATA_H
#define TG_COLORMAP_DATA_H

/* viridis, magma, inferno, plasma, cividis: the order of tg_colormap. */
#define TG_COLORMAP_TABLE_COUNT 5

extern const double TG_COLORMAP_TABLES[TG_COLORMAP_TABLE_COUNT][256][3];

#endif
