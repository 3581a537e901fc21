/* The C API from a C99 program: a couple of glyphs baked with few iterations, saved, read back,
 * inferred, their exact SDF and a line of text rendered; bad input (missing font, missing glyph,
 * NULL handles, sizes out of range, small buffers) answered by a status and a message naming it.
 *   capi_test FONT.ttf OUT_DIR */
#include "noc/capi/noc_c.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

#define CHECK(cond)                                                                                \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "%s:%d: CHECK(%s) failed; last error: %s\n", __FILE__, __LINE__,       \
                    #cond, noc_last_error());                                                      \
            ++failures;                                                                            \
        }                                                                                          \
    } while (0)

/* A call that fails with `status` and a message holding `needle`. */
#define CHECK_FAILS(call, status, needle)                                                          \
    do {                                                                                           \
        noc_status got_ = (call);                                                                  \
        if (got_ != (status) || !strstr(noc_last_error(), (needle))) {                             \
            fprintf(stderr, "%s:%d: %s gave %s (\"%s\"), expected %s with \"%s\"\n", __FILE__,     \
                    __LINE__, #call, noc_status_name(got_), noc_last_error(),                      \
                    noc_status_name(status), (needle));                                            \
            ++failures;                                                                            \
        }                                                                                          \
    } while (0)

static noc_bake_settings quick_settings(void) {
    noc_bake_settings s = noc_bake_settings_default();
    s.iterations = 20;
    s.batch = 256;
    s.near_samples = 2048;
    s.band_samples = 1024;
    s.seed = 7;
    return s;
}

static void check_errors_without_a_device(const char* font) {
    noc_pack* pack = (noc_pack*)1; /* set to NULL by every failing constructor */
    noc_pack_info info;
    size_t n = 0;
    int w = 0, h = 0;
    CHECK(strcmp(noc_version(), NOC_VERSION_STRING) == 0);
    CHECK(strcmp(noc_status_name(NOC_ERROR_MISSING_GLYPH), "missing glyph") == 0);
    CHECK(strcmp(noc_status_name((noc_status)999), "unknown status") == 0);
    CHECK_FAILS(noc_context_create(NULL, NULL), NOC_ERROR_INVALID_ARGUMENT,
                "noc_context_create: out is NULL");
    CHECK_FAILS(noc_pack_open(NULL, &pack), NOC_ERROR_INVALID_ARGUMENT, "path is NULL");
    CHECK(pack == NULL);
    CHECK_FAILS(noc_pack_open("no-such.nocpack", &pack), NOC_ERROR_FILE_NOT_FOUND,
                "no-such.nocpack");
    CHECK_FAILS(noc_pack_open(font, &pack), NOC_ERROR_PACK_FORMAT, font);
    CHECK_FAILS(noc_pack_get_info(NULL, &info), NOC_ERROR_INVALID_ARGUMENT, "pack is NULL");
    CHECK_FAILS(noc_pack_save(NULL, "x.nocpack"), NOC_ERROR_INVALID_ARGUMENT, "pack is NULL");
    CHECK_FAILS(noc_infer_texel_count(NULL, 0, &n), NOC_ERROR_INVALID_ARGUMENT, "pack");
    CHECK_FAILS(noc_infer(NULL, NULL, 0, NULL, 0), NOC_ERROR_INVALID_ARGUMENT, "context");
    CHECK_FAILS(noc_bake(NULL, font, "a", NULL, &pack), NOC_ERROR_INVALID_ARGUMENT,
                "noc_bake: context is NULL");
    CHECK_FAILS(noc_render_text(NULL, "a", 32, NULL, NOC_PIXELS_RGBA8, NULL, 0, &w, &h),
                NOC_ERROR_INVALID_ARGUMENT, "renderer is NULL");
    CHECK_FAILS(noc_renderer_create(NULL, NULL, NULL, NULL), NOC_ERROR_INVALID_ARGUMENT, "out");
    /* Destroying NULL does nothing. */
    noc_pack_destroy(NULL);
    noc_context_destroy(NULL);
    noc_renderer_destroy(NULL);
    noc_free(NULL);
    {
        /* A string past the bound is refused without being read to its end. */
        size_t len = (size_t)NOC_MAX_STRING_BYTES + 10;
        char* long_path = (char*)malloc(len + 1);
        CHECK(long_path != NULL);
        if (long_path) {
            memset(long_path, 'a', len);
            long_path[len] = '\0';
            CHECK_FAILS(noc_pack_open(long_path, &pack), NOC_ERROR_INVALID_ARGUMENT,
                        "path is longer than");
            free(long_path);
        }
    }
}

static void check_bake_errors(noc_context* ctx, const char* font) {
    noc_pack* pack = NULL;
    noc_bake_settings s = quick_settings();
    CHECK_FAILS(noc_bake(ctx, "no-such-font.ttf", "ab", &s, &pack), NOC_ERROR_FILE_NOT_FOUND,
                "no-such-font.ttf");
    CHECK(pack == NULL);
    /* U+3041 (HIRAGANA SMALL A), which Arimo lacks: named before any training. */
    CHECK_FAILS(noc_bake(ctx, font, "a\xe3\x81\x81", &s, &pack), NOC_ERROR_MISSING_GLYPH, "U+3041");
    CHECK_FAILS(noc_bake(ctx, font, "", &s, &pack), NOC_ERROR_INVALID_ARGUMENT, "chars is empty");
    CHECK_FAILS(noc_bake(ctx, font, "\xff", &s, &pack), NOC_ERROR_INVALID_ARGUMENT, "UTF-8");
    CHECK_FAILS(noc_bake(ctx, font, NULL, &s, &pack), NOC_ERROR_INVALID_ARGUMENT, "chars is NULL");
    s.iterations = -1;
    CHECK_FAILS(noc_bake(ctx, font, "a", &s, &pack), NOC_ERROR_INVALID_ARGUMENT, "iterations");
    s = quick_settings();
    s.batch = 1000;
    CHECK_FAILS(noc_bake(ctx, font, "a", &s, &pack), NOC_ERROR_INVALID_ARGUMENT, "batch");
    s = quick_settings();
    s.face_index = 5;
    CHECK_FAILS(noc_bake(ctx, font, "a", &s, &pack), NOC_ERROR_FACE_INDEX, "face");
    s = quick_settings();
    s.model = 9;
    CHECK_FAILS(noc_bake(ctx, font, "a", &s, &pack), NOC_ERROR_INVALID_ARGUMENT, "model");
}

/* Normalised SDF texels: within [0, 1], ink (> 0.5) and background (< 0.5) in every glyph. */
static void check_textures(const float* t, size_t glyphs, size_t size) {
    size_t g, i;
    for (g = 0; g < glyphs; ++g) {
        size_t inside = 0, outside = 0, bad = 0;
        for (i = 0; i < size * size; ++i) {
            float v = t[g * size * size + i];
            if (!(v >= 0 && v <= 1)) ++bad;
            if (v > 0.5f) ++inside;
            if (v < 0.5f) ++outside;
        }
        CHECK(bad == 0);
        CHECK(inside > 0);
        CHECK(outside > size * size / 4);
    }
}

static noc_pack* check_bake_and_pack(noc_context* ctx, const char* font, const char* out_path) {
    noc_pack* pack = NULL;
    noc_pack* again = NULL;
    noc_pack_info info, info2;
    noc_bake_settings s = quick_settings();
    uint32_t cps[2] = {0, 0}, cps2[2] = {0, 0};
    CHECK(noc_bake(ctx, font, "ab", &s, &pack) == NOC_OK);
    CHECK(strcmp(noc_last_error(), "") == 0);
    if (!pack) return NULL;
    CHECK(noc_pack_get_info(pack, &info) == NOC_OK);
    CHECK(info.glyph_count == 2);
    CHECK(info.texture_size == 64);
    CHECK(strcmp(info.font_name, "Arimo-Regular") == 0);
    CHECK(info.embeds_font == 1);
    CHECK(info.config.levels == 4 && info.config.hidden == 64 && info.config.hidden_layers == 2);
    CHECK(info.config.parameters_per_glyph > 0);
    CHECK(info.units_per_em == 2048.0 && info.spread == 4.0);
    CHECK(noc_pack_codepoints(pack, cps, 2) == NOC_OK);
    CHECK(cps[0] == 'a' && cps[1] == 'b');
    CHECK_FAILS(noc_pack_codepoints(pack, cps, 1), NOC_ERROR_BUFFER_TOO_SMALL, "needs 2");

    CHECK(noc_pack_save(pack, out_path) == NOC_OK);
    CHECK_FAILS(noc_pack_save(pack, "/no-such-dir/x.nocpack"), NOC_ERROR_IO, "no-such-dir");
    CHECK(noc_pack_open(out_path, &again) == NOC_OK);
    if (again) {
        CHECK(noc_pack_get_info(again, &info2) == NOC_OK);
        CHECK(info2.glyph_count == 2 && info2.texture_size == 64);
        CHECK(info2.config.levels == info.config.levels &&
              info2.config.log2_table_size == info.config.log2_table_size &&
              info2.config.per_level_scale == info.config.per_level_scale &&
              info2.config.parameters_per_glyph == info.config.parameters_per_glyph);
        CHECK(noc_pack_codepoints(again, cps2, 2) == NOC_OK);
        CHECK(cps2[0] == 'a' && cps2[1] == 'b');
        noc_pack_destroy(again);
    }
    return pack;
}

/* What a bake's progress callback saw. */
typedef struct progress_log {
    int calls, ordered, cancel_at; /* cancel_at: return 1 at this call (0: never) */
    int plan_first, estimated_early, user_seen;
    uint32_t group, groups;
    int step;
    double fraction;
} progress_log;

static int log_progress(const noc_bake_progress* p, void* user) {
    progress_log* log = (progress_log*)user;
    log->user_seen = 1;
    ++log->calls;
    if (log->calls == 1) {
        log->plan_first = p->step == 0 && p->steps == 20 && p->glyphs == 2 && p->groups == 2 &&
                          p->fraction == 0.0 && p->estimated_seconds == 0.0;
    } else {
        /* Later than the call before: a later group, or a later step of the same one. */
        if (!(p->group > log->group || (p->group == log->group && p->step > log->step)) ||
            p->fraction < log->fraction || p->step < 1 || p->step > p->steps ||
            p->group_last - p->group_first != 1 || p->glyphs_done != p->group)
            log->ordered = 0;
        /* An estimate of the whole bake before the first group is done. */
        if (p->group == 0 && p->step < p->steps && p->estimated_seconds > 0)
            log->estimated_early = 1;
    }
    log->group = p->group;
    log->groups = p->groups;
    log->step = p->step;
    log->fraction = p->fraction;
    return log->calls == log->cancel_at;
}

static long file_bytes(const char* path, unsigned char* bytes, long capacity) {
    long n;
    FILE* f = fopen(path, "rb");
    if (!f) return -1;
    n = (long)fread(bytes, 1, (size_t)capacity, f);
    fclose(f);
    return n;
}

/* noc_bake_with_progress: the plan first, then progress in order, an estimate early; a callback
 * returning non-zero cancels the bake with its own status, and a pack saved before keeps its
 * bytes (the bake writes no file). */
static void check_bake_progress(noc_context* ctx, const char* font, const char* saved) {
    static unsigned char before[1 << 20], after[1 << 20];
    noc_pack* pack = NULL;
    noc_bake_settings s = quick_settings();
    progress_log log;
    long n_before, n_after;
    s.group = 1; /* two groups of one glyph */
    memset(&log, 0, sizeof log);
    log.ordered = 1;
    CHECK(noc_bake_with_progress(ctx, font, "ab", &s, log_progress, &log, &pack) == NOC_OK);
    CHECK(pack != NULL);
    noc_pack_destroy(pack);
    pack = NULL;
    CHECK(log.user_seen && log.plan_first && log.ordered && log.estimated_early);
    /* The plan, the first step of each group (the pace measured) and each group's last. */
    CHECK(log.calls >= 5);
    CHECK(log.groups == 2 && log.group == 1 && log.step == 20 && log.fraction == 1.0);

    n_before = file_bytes(saved, before, (long)sizeof before);
    CHECK(n_before > 0 && n_before < (long)sizeof before);
    memset(&log, 0, sizeof log);
    log.ordered = 1;
    log.cancel_at = 2; /* the first step's report */
    CHECK_FAILS(noc_bake_with_progress(ctx, font, "ab", &s, log_progress, &log, &pack),
                NOC_ERROR_CANCELLED, "cancelled by the progress callback at step 1 of 20");
    CHECK(strcmp(noc_status_name(NOC_ERROR_CANCELLED), "cancelled") == 0);
    CHECK(pack == NULL);
    CHECK(log.calls == 2); /* none after the cancel */
    n_after = file_bytes(saved, after, (long)sizeof after);
    CHECK(n_after == n_before && memcmp(before, after, (size_t)n_before) == 0);
    /* A NULL callback is noc_bake. */
    CHECK(noc_bake_with_progress(ctx, font, "a", &s, NULL, NULL, &pack) == NOC_OK);
    noc_pack_destroy(pack);
}

/* Cancels at the first report of the second group: the first group's models are then in
 * OUT.partial. */
static int cancel_in_second_group(const noc_bake_progress* p, void* user) {
    (void)user;
    return p->group == 1 && p->step >= 1;
}

/* The first glyph of the first group that trained a step (user: an int, -1 before any). */
static int first_group_trained(const noc_bake_progress* p, void* user) {
    int* first = (int*)user;
    if (p->step >= 1 && *first < 0) *first = (int)p->group_first;
    return 0;
}

static int file_exists(const char* path) {
    FILE* f = fopen(path, "rb");
    if (f) fclose(f);
    return f != NULL;
}

/* noc_bake_to_file: a grouped bake stopped in its second group leaves no pack and a partial; a
 * resume writes the same bytes as an uninterrupted bake, and those are noc_bake's pack saved; a
 * shard holds its slice; a pack over the font or a bad shard is refused before any work. */
static void check_bake_to_file(noc_context* ctx, const char* font, const char* dir) {
    static unsigned char whole[1 << 20], resumed[1 << 20], saved[1 << 20];
    char out[4096], partial[4200], again[4096], mem[4096], part[4096];
    noc_bake_settings s = quick_settings();
    noc_bake_file_options o = noc_bake_file_options_default();
    noc_pack* pack = NULL;
    noc_pack_info info;
    uint32_t cp = 0;
    int first_group = -1;
    long n_whole, n_resumed, n_saved;
    snprintf(out, sizeof out, "%s/to_file.nocpack", dir);
    snprintf(partial, sizeof partial, "%s.partial", out);
    snprintf(again, sizeof again, "%s/to_file_whole.nocpack", dir);
    snprintf(mem, sizeof mem, "%s/to_file_memory.nocpack", dir);
    snprintf(part, sizeof part, "%s/to_file_part2.nocpack", dir);
    remove(out);
    remove(partial);
    s.group = 1; /* two groups of one glyph */
    CHECK(o.resume == 0 && o.shard_index == 0 && o.shard_count == 0 && o.fp16 == 0);
    CHECK_FAILS(noc_bake_to_file(ctx, font, "ab", &s, &o, out, cancel_in_second_group, NULL),
                NOC_ERROR_CANCELLED, "of glyphs 2..2 of 2");
    CHECK(!file_exists(out));
    CHECK(file_exists(partial));
    o.resume = 1;
    CHECK(noc_bake_to_file(ctx, font, "ab", &s, &o, out, first_group_trained, &first_group) ==
          NOC_OK);
    CHECK(first_group == 1); /* glyph 0's group came from the partial */
    CHECK(!file_exists(partial));
    o.resume = 0;
    CHECK(noc_bake_to_file(ctx, font, "ab", &s, &o, again, NULL, NULL) == NOC_OK);
    CHECK(noc_bake(ctx, font, "ab", &s, &pack) == NOC_OK);
    CHECK(pack && noc_pack_save(pack, mem) == NOC_OK);
    noc_pack_destroy(pack);
    pack = NULL;
    n_resumed = file_bytes(out, resumed, (long)sizeof resumed);
    n_whole = file_bytes(again, whole, (long)sizeof whole);
    n_saved = file_bytes(mem, saved, (long)sizeof saved);
    CHECK(n_whole > 0 && n_whole < (long)sizeof whole);
    CHECK(n_resumed == n_whole && memcmp(resumed, whole, (size_t)n_whole) == 0);
    CHECK(n_saved == n_whole && memcmp(saved, whole, (size_t)n_whole) == 0);

    o.shard_index = 2;
    o.shard_count = 2;
    o.fp16 = 1;
    CHECK(noc_bake_to_file(ctx, font, "ab", &s, &o, part, NULL, NULL) == NOC_OK);
    CHECK(noc_pack_open(part, &pack) == NOC_OK);
    if (pack) {
        CHECK(noc_pack_get_info(pack, &info) == NOC_OK && info.glyph_count == 1);
        CHECK(noc_pack_codepoints(pack, &cp, 1) == NOC_OK && cp == 'b');
        noc_pack_destroy(pack);
        pack = NULL;
    }
    o.shard_index = 3;
    CHECK_FAILS(noc_bake_to_file(ctx, font, "ab", &s, &o, part, NULL, NULL),
                NOC_ERROR_INVALID_ARGUMENT, "shard 3 of 2");
    o.shard_index = 0;
    o.shard_count = 0;
    CHECK_FAILS(noc_bake_to_file(ctx, font, "ab", &s, &o, font, NULL, NULL), NOC_ERROR_IO,
                "is also an input");
    CHECK_FAILS(noc_bake_to_file(ctx, font, "ab", &s, &o, NULL, NULL, NULL),
                NOC_ERROR_INVALID_ARGUMENT, "out_path");
}

static void check_infer(noc_context* ctx, const noc_pack* pack) {
    size_t n = 0, count = 0;
    float* mine;
    float* theirs = NULL;
    CHECK(noc_infer_texel_count(pack, 0, &n) == NOC_OK);
    CHECK(n == 2 * 64 * 64);
    CHECK(noc_infer_texel_count(pack, 32, &n) == NOC_OK);
    CHECK(n == 2 * 32 * 32);
    CHECK_FAILS(noc_infer_texel_count(pack, 4096, &n), NOC_ERROR_INVALID_ARGUMENT, "8..2048");
    CHECK_FAILS(noc_infer_texel_count(pack, -1, &n), NOC_ERROR_INVALID_ARGUMENT, "-1");
    CHECK_FAILS(noc_infer_alloc(ctx, pack, 1 << 30, &theirs, &count), NOC_ERROR_INVALID_ARGUMENT,
                "inference size");
    CHECK(theirs == NULL && count == 0);

    mine = (float*)malloc(2 * 32 * 32 * sizeof(float));
    if (!mine) return;
    CHECK_FAILS(noc_infer(ctx, pack, 32, mine, 2 * 32 * 32 - 1), NOC_ERROR_BUFFER_TOO_SMALL,
                "texels (floats) holds 2047");
    CHECK(noc_infer(ctx, pack, 32, mine, 2 * 32 * 32) == NOC_OK);
    check_textures(mine, 2, 32);
    CHECK(noc_infer_alloc(ctx, pack, 32, &theirs, &count) == NOC_OK);
    CHECK(count == 2 * 32 * 32);
    if (theirs) CHECK(memcmp(mine, theirs, count * sizeof(float)) == 0);
    noc_free(theirs);
    free(mine);
    CHECK(noc_infer_alloc(ctx, pack, 0, &theirs, &count) == NOC_OK);
    CHECK(count == 2 * 64 * 64);
    if (theirs) check_textures(theirs, 2, 64);
    noc_free(theirs);
}

static void check_exact_sdf(noc_context* ctx, const char* font) {
    float* t = NULL;
    size_t glyphs = 0;
    CHECK(noc_exact_sdf_alloc(ctx, font, 0, "abc", 32, &t, &glyphs) == NOC_OK);
    CHECK(glyphs == 3);
    if (t) check_textures(t, 3, 32);
    noc_free(t);
    CHECK_FAILS(noc_exact_sdf_alloc(ctx, font, 0, "a", 5000, &t, &glyphs),
                NOC_ERROR_INVALID_ARGUMENT, "16..1024");
    CHECK(t == NULL && glyphs == 0);
    CHECK_FAILS(noc_exact_sdf_alloc(ctx, "no-such-font.ttf", 0, "a", 32, &t, &glyphs),
                NOC_ERROR_FILE_NOT_FOUND, "no-such-font.ttf");
    CHECK_FAILS(noc_exact_sdf_alloc(ctx, font, 0, "\xe3\x81\x81", 32, &t, &glyphs),
                NOC_ERROR_MISSING_GLYPH, "U+3041");
}

/* A style graph from a file: a green glow under the white fill, then back to the plain fill; a bad
 * file keeps the style as it was. */
static void write_file(const char* path, const char* text) {
    FILE* f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static size_t green_pixels(noc_renderer* r) {
    int w = 0, h = 0;
    size_t i, n = 0;
    unsigned char* rgba;
    if (noc_render_text(r, "ab", 32, NULL, NOC_PIXELS_RGBA8, NULL, 0, &w, &h) != NOC_OK) return 0;
    rgba = (unsigned char*)malloc((size_t)w * h * 4);
    if (!rgba) return 0;
    if (noc_render_text(r, "ab", 32, NULL, NOC_PIXELS_RGBA8, rgba, (size_t)w * h * 4, &w, &h) ==
        NOC_OK)
        for (i = 0; i < (size_t)w * h; ++i)
            if (rgba[4 * i + 1] > 60 && rgba[4 * i] < 40) ++n; /* green, not white */
    free(rgba);
    return n;
}

static void check_render_style(noc_renderer* r, const char* out_dir) {
    char glow[4096], bad[4096];
    snprintf(glow, sizeof glow, "%s/glow.json", out_dir);
    snprintf(bad, sizeof bad, "%s/bad.json", out_dir);
    write_file(glow, "{\"layers\": [{\"nodes\": [{\"type\": \"solid\", \"color\": \"#00FF00\"},"
                     " {\"type\": \"outer_glow\", \"radius\": \"3px\"}]},"
                     " {\"nodes\": [{\"type\": \"fill\"}]}]}");
    write_file(bad, "{\"layers\": [{\"nodes\": [{\"type\": \"sparkle\"}]}]}");
    CHECK(green_pixels(r) == 0);
    CHECK(noc_renderer_set_style(r, glow) == NOC_OK);
    CHECK(green_pixels(r) > 20);
    CHECK_FAILS(noc_renderer_set_style(r, bad), NOC_ERROR_INVALID_ARGUMENT,
                "unknown node type 'sparkle'");
    CHECK(green_pixels(r) > 20); /* still the glow */
    CHECK_FAILS(noc_renderer_set_style(NULL, glow), NOC_ERROR_INVALID_ARGUMENT, "renderer");
    CHECK(noc_renderer_set_style(r, NULL) == NOC_OK);
    CHECK(green_pixels(r) == 0);
}

/* The frames of one text in both formats as files for tests/capi/capi_renders.cmake, which
 * compares them pixel for pixel with `noc render` of the saved pack at the same settings:
 * OUT_DIR/<name>.rgba and <name>.gray (rows top first) and <name>.size ("W H"). */
static void write_bytes(const char* path, const unsigned char* bytes, size_t n) {
    FILE* f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f) return;
    CHECK(fwrite(bytes, 1, n, f) == n);
    CHECK(fclose(f) == 0);
}
static void write_frames(noc_renderer* r, const char* text, float px, const noc_render_settings* s,
                         const char* out_dir, const char* name) {
    char path[4096];
    int w = 0, h = 0;
    unsigned char* rgba;
    unsigned char* gray;
    FILE* f;
    CHECK(noc_render_text(r, text, px, s, NOC_PIXELS_RGBA8, NULL, 0, &w, &h) == NOC_OK);
    if (w <= 0 || h <= 0) return;
    rgba = (unsigned char*)malloc((size_t)w * h * 4);
    gray = (unsigned char*)malloc((size_t)w * h);
    if (rgba && gray &&
        noc_render_text(r, text, px, s, NOC_PIXELS_RGBA8, rgba, (size_t)w * h * 4, &w, &h) ==
            NOC_OK &&
        noc_render_text(r, text, px, s, NOC_PIXELS_GRAY8, gray, (size_t)w * h, &w, &h) == NOC_OK) {
        snprintf(path, sizeof path, "%s/%s.rgba", out_dir, name);
        write_bytes(path, rgba, (size_t)w * h * 4);
        snprintf(path, sizeof path, "%s/%s.gray", out_dir, name);
        write_bytes(path, gray, (size_t)w * h);
        snprintf(path, sizeof path, "%s/%s.size", out_dir, name);
        f = fopen(path, "w");
        CHECK(f != NULL);
        if (f) {
            fprintf(f, "%d %d\n", w, h);
            CHECK(fclose(f) == 0);
        }
    } else {
        CHECK(!"rendering the frames to write failed");
    }
    free(rgba);
    free(gray);
}

/* Colours in whole 1/255 steps, so that `noc render --color #RRGGBB` means the same floats. */
static void check_render_colours(noc_renderer* r, const char* out_dir) {
    noc_render_settings s = noc_render_settings_default();
    /* Orange (#FF8020) on slate blue (#204060), 5 px of padding. */
    s.color[0] = 1.0f, s.color[1] = 128.0f / 255, s.color[2] = 32.0f / 255, s.color[3] = 1.0f;
    s.background[0] = 32.0f / 255, s.background[1] = 64.0f / 255, s.background[2] = 96.0f / 255;
    s.padding = 5;
    write_frames(r, "abba", 32, &s, out_dir, "orange");
    /* Half-transparent green text (#10E04080) on light grey (#C8C8C8), at 27 px. */
    s.color[0] = 16.0f / 255, s.color[1] = 224.0f / 255, s.color[2] = 64.0f / 255;
    s.color[3] = 128.0f / 255;
    s.background[0] = s.background[1] = s.background[2] = 200.0f / 255;
    s.padding = 16;
    write_frames(r, "baab", 27, &s, out_dir, "green");
}

static void check_render(noc_context* ctx, const noc_pack* pack, const char* out_dir) {
    noc_renderer* r = NULL;
    noc_render_settings s = noc_render_settings_default();
    int w = 0, h = 0, w2 = 0, h2 = 0;
    size_t i, bright = 0;
    unsigned char* rgba;
    unsigned char* gray;
    CHECK_FAILS(noc_renderer_create(ctx, pack, "no-such-font.ttf", &r), NOC_ERROR_FILE_NOT_FOUND,
                "no-such-font.ttf");
    CHECK(noc_renderer_create(ctx, pack, NULL, &r) == NOC_OK);
    if (!r) return;
    CHECK(noc_render_text(r, "abba", 32, NULL, NOC_PIXELS_RGBA8, NULL, 0, &w, &h) == NOC_OK);
    CHECK(w > 2 * 16 && h > 2 * 16 && w < 400 && h < 200);
    rgba = (unsigned char*)malloc((size_t)w * h * 4);
    gray = (unsigned char*)malloc((size_t)w * h);
    if (rgba && gray) {
        CHECK_FAILS(noc_render_text(r, "abba", 32, NULL, NOC_PIXELS_RGBA8, rgba,
                                    (size_t)w * h * 4 - 1, &w2, &h2),
                    NOC_ERROR_BUFFER_TOO_SMALL, "pixels (bytes)");
        CHECK(w2 == w && h2 == h); /* the size, still */
        CHECK(noc_render_text(r, "abba", 32, &s, NOC_PIXELS_RGBA8, rgba, (size_t)w * h * 4, &w2,
                              &h2) == NOC_OK);
        CHECK(noc_render_text(r, "abba", 32, &s, NOC_PIXELS_GRAY8, gray, (size_t)w * h, &w2, &h2) ==
              NOC_OK);
        /* White text on opaque black: the padding is background, the text's core is white. */
        CHECK(rgba[0] == 0 && rgba[1] == 0 && rgba[2] == 0 && rgba[3] == 255);
        for (i = 0; i < (size_t)w * h; ++i) {
            if (gray[i] > 250) ++bright;
            if (gray[i] != rgba[4 * i]) break; /* gray of white-on-black is the red channel */
        }
        CHECK(i == (size_t)w * h);
        CHECK(bright > 20);
    }
    free(rgba);
    free(gray);
    CHECK_FAILS(noc_render_text(r, "abz", 32, NULL, NOC_PIXELS_RGBA8, NULL, 0, &w, &h),
                NOC_ERROR_MISSING_GLYPH, "byte 2 of the text");
    CHECK(w == 0 && h == 0);
    CHECK_FAILS(noc_render_text(r, "a", 1e9f, NULL, NOC_PIXELS_RGBA8, NULL, 0, &w, &h),
                NOC_ERROR_INVALID_ARGUMENT, "pixel height");
    CHECK_FAILS(noc_render_text(r, "a", (float)NAN, NULL, NOC_PIXELS_RGBA8, NULL, 0, &w, &h),
                NOC_ERROR_INVALID_ARGUMENT, "pixel height");
    CHECK_FAILS(noc_render_text(r, "a", 32, NULL, (noc_pixel_format)3, NULL, 0, &w, &h),
                NOC_ERROR_INVALID_ARGUMENT, "format");
    s.padding = -1;
    CHECK_FAILS(noc_render_text(r, "a", 32, &s, NOC_PIXELS_RGBA8, NULL, 0, &w, &h),
                NOC_ERROR_INVALID_ARGUMENT, "padding");
    CHECK_FAILS(noc_render_text(r, "a", 32, NULL, NOC_PIXELS_RGBA8, NULL, 0, NULL, &h),
                NOC_ERROR_INVALID_ARGUMENT, "width is NULL");
    s = noc_render_settings_default();
    s.color[1] = 2;
    CHECK_FAILS(noc_render_text(r, "a", 32, &s, NOC_PIXELS_RGBA8, NULL, 0, &w, &h),
                NOC_ERROR_INVALID_ARGUMENT, "colour");
    check_render_colours(r, out_dir);
    check_render_style(r, out_dir);
    noc_renderer_destroy(r);
}

/* A pack baked without its font renders with the font named, and says so without one. */
static void check_render_without_embedded_font(noc_context* ctx, const char* font) {
    noc_pack* pack = NULL;
    noc_renderer* r = NULL;
    noc_bake_settings s = quick_settings();
    noc_pack_info info;
    int w = 0, h = 0;
    s.iterations = 0; /* untrained models draw too */
    s.embed_font = 0;
    CHECK(noc_bake(ctx, font, "a", &s, &pack) == NOC_OK);
    if (!pack) return;
    CHECK(noc_pack_get_info(pack, &info) == NOC_OK);
    CHECK(info.embeds_font == 0);
    CHECK_FAILS(noc_renderer_create(ctx, pack, NULL, &r), NOC_ERROR_FILE_NOT_FOUND,
                "baked without its font");
    CHECK(r == NULL);
    CHECK(noc_renderer_create(ctx, pack, font, &r) == NOC_OK);
    CHECK(noc_render_text(r, "aa", 16, NULL, NOC_PIXELS_GRAY8, NULL, 0, &w, &h) == NOC_OK);
    CHECK(w > 0 && h > 0);
    noc_renderer_destroy(r);
    noc_pack_destroy(pack);
}

int main(int argc, char** argv) {
    noc_context* ctx = NULL;
    noc_pack* pack;
    const char* name = NULL;
    char path[4096];
    if (argc != 3) {
        fprintf(stderr, "usage: capi_test FONT.ttf OUT_DIR\n");
        return 2;
    }
    snprintf(path, sizeof path, "%s/capi.nocpack", argv[2]);
    check_errors_without_a_device(argv[1]);
    CHECK_FAILS(noc_context_create("no-such-device-name", &ctx), NOC_ERROR_NO_DEVICE,
                "no-such-device-name");
    CHECK(ctx == NULL);
    if (noc_context_create(NULL, &ctx) != NOC_OK) {
        fprintf(stderr, "no device: %s\n", noc_last_error());
        return 1;
    }
    CHECK(noc_context_device_name(ctx, &name) == NOC_OK && name && name[0]);
    check_bake_errors(ctx, argv[1]);
    pack = check_bake_and_pack(ctx, argv[1], path);
    if (pack) check_bake_progress(ctx, argv[1], path);
    check_bake_to_file(ctx, argv[1], argv[2]);
    if (pack) {
        check_infer(ctx, pack);
        check_render(ctx, pack, argv[2]);
    }
    check_render_without_embedded_font(ctx, argv[1]);
    check_exact_sdf(ctx, argv[1]);
    /* The renderer keeps its device: a renderer outlives the context it was made with. */
    if (pack) {
        noc_renderer* r = NULL;
        int w = 0, h = 0;
        CHECK(noc_renderer_create(ctx, pack, NULL, &r) == NOC_OK);
        noc_context_destroy(ctx);
        ctx = NULL;
        CHECK(noc_render_text(r, "ab", 24, NULL, NOC_PIXELS_GRAY8, NULL, 0, &w, &h) == NOC_OK);
        CHECK(w > 0 && h > 0);
        noc_renderer_destroy(r);
    }
    noc_pack_destroy(pack);
    noc_context_destroy(ctx);
    if (failures)
        fprintf(stderr, "%d checks failed\n", failures);
    else
        printf("capi_test: all checks passed\n");
    return failures ? 1 : 0;
}
