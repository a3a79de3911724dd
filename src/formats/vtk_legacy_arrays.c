/* The POINT_DATA and CELL_DATA of a VTK legacy file: SCALARS, VECTORS,
 * NORMALS, TEXTURE_COORDINATES, TENSORS, COLOR_SCALARS and FIELD arrays
 * kept (when they have one tuple per point or cell), lookup tables and
 * METADATA read past. */
#include "vtk_legacy.h"

#include <string.h>

/* An array's name: VTK writes spaces in names as %20. */
static void array_name(const token *t, char *buf, size_t size)
{
    size_t o = 0;
    for (size_t i = 0; i < t->n && o + 1 < size; i++) {
        if (t->s[i] == '%' && i + 2 < t->n && t->s[i + 1] == '2' && t->s[i + 2] == '0') buf[o++] = ' ', i += 2;
        else buf[o++] = (char)t->s[i];
    }
    buf[o] = 0;
}

/* Reads tuples x components values into a new point (cell 0) or cell array. */
static int read_array(lexer *lx, tg_polylines *pl, int cell, const token *name, value_kind k, int components, size_t tuples)
{
    char nm[TG_POLY_NAME];
    array_name(name, nm, sizeof nm);
    if (tuples > TG_FORMAT_MAX_IDS / (size_t)components)
        return legacy_fail_at(lx, name->pos, "expected at most %u values in array '%s', found %zu", TG_FORMAT_MAX_IDS, nm, tuples * (size_t)components);
    /* Check the length before allocating. */
    size_t save = lx->pos;
    size_t count = tuples * (size_t)components;
    if (lx->binary ? count > (lx->n - lx->pos) / (size_t)kind_size(k) : count > (lx->n - lx->pos + 1) / 2)
        return legacy_read_values(lx, k, count, NULL, nm);
    lx->pos = save;
    tg_poly_array *a = tg_polylines_add_array(pl, cell, nm, strlen(nm), components, tuples);
    if (!a) return legacy_no_memory(lx);
    return legacy_read_values(lx, k, count, a->values, nm);
}

/* A FIELD block's arrays: "NAME COMPONENTS TUPLES TYPE" and the values
 * (or NULL_ARRAY). `tuples` is the data's size (0 for the dataset's own
 * field data, which is read past). */
int legacy_read_field(lexer *lx, tg_polylines *pl, int cell, size_t tuples, int keep)
{
    size_t arrays;
    token fname = legacy_next_word(lx);
    if (fname.n == 0) return legacy_expected(lx, &fname, "the field's name");
    if (legacy_read_count(lx, "the number of arrays", 100000, &arrays) != 0) return -1;
    for (size_t i = 0; i < arrays; i++) {
        token name = legacy_next_word(lx);
        if (name.n == 0) return legacy_expected(lx, &name, "an array's name");
        if (legacy_is(&name, "NULL_ARRAY")) continue;
        size_t comps, n;
        value_kind k;
        if (legacy_read_count(lx, "the number of components", TG_FORMAT_MAX_COMPONENTS, &comps) != 0) return -1;
        if (comps == 0) return legacy_fail_at(lx, lx->pos - 1, "expected at least 1 component, found 0");
        if (legacy_read_count(lx, "the number of tuples", TG_FORMAT_MAX_IDS, &n) != 0) return -1;
        if (legacy_read_type(lx, &k) != 0) return -1;
        if (keep && n == tuples) {
            if (read_array(lx, pl, cell, &name, k, (int)comps, n) != 0) return -1;
        } else if (legacy_read_values(lx, k, comps * n, NULL, "a field array") != 0)
            return -1;
        /* VTK writes METADATA after an array that has information keys. */
        size_t save = lx->pos;
        token t = legacy_next_word(lx);
        lx->pos = save;
        if (legacy_is(&t, "METADATA")) {
            legacy_next_word(lx);
            while (lx->pos < lx->n && !(lx->d[lx->pos] == '\n' && lx->pos + 1 < lx->n && lx->d[lx->pos + 1] == '\n')) lx->pos++;
        }
    }
    return 0;
}

/* The attributes of POINT_DATA or CELL_DATA until the next section. */
int legacy_read_attribute(lexer *lx, tg_polylines *pl, int cell, size_t tuples, const token *t)
{
    token name;
    value_kind k;
    size_t comps = 1;
    if (legacy_is(t, "FIELD")) return legacy_read_field(lx, pl, cell, tuples, 1);
    if (legacy_is(t, "METADATA")) {
        while (lx->pos < lx->n && !(lx->d[lx->pos] == '\n' && lx->pos + 1 < lx->n && lx->d[lx->pos + 1] == '\n')) lx->pos++;
        return 0;
    }
    if (legacy_is(t, "LOOKUP_TABLE")) {  /* a colour table of its own: SIZE RGBA values */
        size_t size;
        if (legacy_next_word(lx).n == 0 || legacy_read_count(lx, "the table's size", TG_FORMAT_MAX_IDS / 4, &size) != 0) return -1;
        return legacy_read_values(lx, lx->binary ? K_U8 : K_F32, 4 * size, NULL, "the lookup table");
    }
    name = legacy_next_word(lx);
    if (name.n == 0) return legacy_expected(lx, &name, "the array's name");
    if (legacy_is(t, "COLOR_SCALARS")) {
        if (legacy_read_count(lx, "the number of values", TG_FORMAT_MAX_COMPONENTS, &comps) != 0) return -1;
        if (comps == 0) return legacy_fail_at(lx, lx->pos - 1, "expected at least 1 value per colour, found 0");
        return read_array(lx, pl, cell, &name, lx->binary ? K_U8 : K_F32, (int)comps, tuples);
    }
    if (legacy_is(t, "TEXTURE_COORDINATES")) {
        if (legacy_read_count(lx, "the dimension", 3, &comps) != 0) return -1;
        if (comps == 0) return legacy_fail_at(lx, lx->pos - 1, "expected a dimension from 1 to 3, found 0");
    }
    if (legacy_read_type(lx, &k) != 0) return -1;
    if (legacy_is(t, "SCALARS")) {
        /* An optional component count, then a LOOKUP_TABLE line (required). */
        size_t save = lx->pos;
        token c = legacy_next_word(lx);
        if (c.n && c.s[0] >= '0' && c.s[0] <= '9') {
            lx->pos = save;
            if (legacy_read_count(lx, "the number of components", 4, &comps) != 0) return -1;
            if (comps == 0) return legacy_fail_at(lx, lx->pos - 1, "expected 1 to 4 components, found 0");
            save = lx->pos;
            c = legacy_next_word(lx);
        }
        if (!legacy_is(&c, "LOOKUP_TABLE")) return legacy_expected(lx, &c, "LOOKUP_TABLE after SCALARS");
        if (legacy_next_word(lx).n == 0) return legacy_fail_at(lx, lx->pos, "expected the lookup table's name, found the end of the file");
        (void)save;
    } else if (legacy_is(t, "VECTORS") || legacy_is(t, "NORMALS")) {
        comps = 3;
    } else if (legacy_is(t, "TENSORS") || legacy_is(t, "TENSORS6")) {
        comps = legacy_is(t, "TENSORS") ? 9 : 6;
    } else if (!legacy_is(t, "TEXTURE_COORDINATES") && !legacy_is(t, "GLOBAL_IDS") && !legacy_is(t, "PEDIGREE_IDS")) {
        return legacy_expected(lx, t, "SCALARS, VECTORS, NORMALS, TEXTURE_COORDINATES, TENSORS, COLOR_SCALARS, FIELD or a section");
    }
    return read_array(lx, pl, cell, &name, k, (int)comps, tuples);
}
