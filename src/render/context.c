/* Stage 1: the rendering context, holding every piece of pipeline state
 * (the library has no globals): the caller's, and the library's own part
 * behind ctx->internal (state.h). Initial values are OpenGL's (GL 1.5 spec,
 * tables 6.5 to 6.11), except GL_NORMALIZE, which is on here because rotated
 * and scaled models should light correctly without the caller asking. */
#include "pipeline.h"

#include <stdlib.h>
#include <string.h>

void tg_light_init(tg_light *light, int index)
{
    tg_color black = {0, 0, 0, 1}, white = {1, 1, 1, 1};
    memset(light, 0, sizeof *light);
    light->ambient = black;
    light->diffuse = index == 0 ? white : black;
    light->specular = index == 0 ? white : black;
    light->position = (tg_vec4){0, 0, 1, 0};
    light->spot_direction = tg_v3(0, 0, -1);
    light->spot_cutoff = 180.0f;
    light->constant_attenuation = 1.0f;
}

static void material_init(tg_material *m)
{
    tg_color black = {0, 0, 0, 1};
    tg_color ambient = {0.2f, 0.2f, 0.2f, 1}, diffuse = {0.8f, 0.8f, 0.8f, 1};
    m->emission = black;
    m->ambient = ambient;
    m->diffuse = diffuse;
    m->specular = black;
    m->shininess = 0.0f;
}

void tg_context_init(tg_context *ctx, tg_framebuffer *fb)
{
    memset(ctx, 0, sizeof *ctx);
    ctx->fb = fb;
    ctx->allocator = fb->allocator;  /* the scratch from where the framebuffer's arrays came */
    ctx->modelview = tg_mat4_identity();
    ctx->projection = tg_mat4_identity();
    ctx->viewport = (tg_viewport){0, 0, fb->width, fb->height};
    ctx->depth_near = 0.0;
    ctx->depth_far = 1.0;
    ctx->lighting.model_ambient = (tg_color){0.2f, 0.2f, 0.2f, 1.0f};
    material_init(&ctx->lighting.material[0]);
    material_init(&ctx->lighting.material[1]);
    for (int i = 0; i < TG_MAX_LIGHTS; i++) tg_light_init(&ctx->lighting.light[i], i);
    ctx->normalize = 1;
    ctx->depth_test = 1;
    ctx->depth_write = 1;
    ctx->cull = TG_CULL_NONE;
    ctx->front_ccw = 1;
    ctx->shade = TG_SHADE_SMOOTH;
    ctx->polygon_mode = TG_FILL;
    ctx->vertex_output = TG_VERTEX_COLOR;
    ctx->top_left_rule = 1;
    ctx->guard_band = 4096.0;
    ctx->wide_vertex = tg_wide_vertex_available();
    ctx->pipeline = TG_PIPELINE_FAST;
}

/* The default of ctx->wide_vertex: whether the vertex stage's wide twin
 * (fast/vertex_wide.c) is built in and this processor has its AVX2. */
int tg_wide_vertex_available(void)
{
#if TG_WIDE_LANES
    return __builtin_cpu_supports("avx2");
#else
    return 0;
#endif
}

void tg_executor_run(const tg_executor *ex, size_t n, tg_task_fn fn, void *data)
{
    if (ex->run && n > 1) {
        ex->run(ex->pool, n, fn, data);
        return;
    }
    for (size_t i = 0; i < n; i++) fn(data, i);
}

void *tg_alloc(const tg_allocator *a, size_t size)
{
    return a->alloc ? a->alloc(a->self, size) : malloc(size);
}

void *tg_alloc_zeroed(const tg_allocator *a, size_t size)
{
    if (!a->alloc) return calloc(1, size ? size : 1);
    void *p = a->alloc(a->self, size);
    if (p) memset(p, 0, size);
    return p;
}

void tg_release(const tg_allocator *a, void *p)
{
    if (a->alloc) a->release(a->self, p);
    else free(p);
}

static int scratch_grow(tg_scratch *s, const tg_allocator *a, size_t need, int zeroed)
{
    if (need <= s->capacity) return 0;
    void *p = zeroed ? tg_alloc_zeroed(a, need) : tg_alloc(a, need);  /* not realloc: nothing in the old block is kept */
    if (!p) return -1;
    tg_release(a, s->data);
    s->data = p;
    s->capacity = need;
    return 0;
}

int tg_scratch_reserve(tg_scratch *s, const tg_allocator *a, size_t need) { return scratch_grow(s, a, need, 0); }
int tg_scratch_reserve_zeroed(tg_scratch *s, const tg_allocator *a, size_t need) { return scratch_grow(s, a, need, 1); }

tg_context_internal *tg_internal(tg_context *ctx)
{
    if (!ctx->internal) ctx->internal = calloc(1, sizeof *ctx->internal);  /* small: the C library's */
    return ctx->internal;
}

tg_scratch *tg_caller_scratch(tg_context *ctx)
{
    tg_context_internal *in = tg_internal(ctx);
    return in ? &in->caller_scratch : NULL;
}

void tg_internal_release(tg_context *ctx)
{
    if (!ctx->internal) return;
    tg_release(&ctx->allocator, ctx->internal->caller_scratch.data);
    free(ctx->internal);
    ctx->internal = NULL;
}

void tg_light_set_position(tg_context *ctx, int index, tg_vec4 p)
{
    if (index < 0 || index >= TG_MAX_LIGHTS) return;
    ctx->lighting.light[index].position = tg_mat4_apply(&ctx->modelview, p);
}
