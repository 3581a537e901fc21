/* noc's C API: bake fonts into neural outline caches, read and write packs, infer their SDF
 * textures, compute exact SDFs and render text, from C or any language with a C FFI.
 *
 * Conventions:
 * - Every function returns a noc_status (NOC_OK = 0) unless it only frees or reports. No C++
 *   exception crosses this boundary; a failure's message, naming the file, glyph or OpenCL
 *   error as the library's own errors do, is noc_last_error() on the calling thread.
 * - Handles are opaque. A handle may be used by one thread at a time, and so may a context
 *   together with the renderers made from it (they share its device); other handles from other
 *   threads. Destroying NULL does nothing.
 * - Pointers are checked: NULL where an object is needed is NOC_ERROR_INVALID_ARGUMENT. Sizes
 *   and counts are bounded as the library bounds them (below); strings are UTF-8 and at most
 *   NOC_MAX_STRING_BYTES long.
 * - Textures are float32, size × size per glyph, glyph after glyph, top row first; a texel is
 *   the normalised SDF clamp(0.5 + d / (2 r), 0, 1) (d texels, positive inside).
 * The ABI may change with every minor version before 1.0 (like the C++ libraries'). */
#ifndef NOC_CAPI_NOC_C_H
#define NOC_CAPI_NOC_C_H

#include "noc/version.h"

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#if defined(NOC_CAPI_BUILDING)
#define NOC_C_API __declspec(dllexport)
#else
#define NOC_C_API
#endif
#else
#define NOC_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* A pack glyph baked by glyph index alone (a ligature) has no code point. */
#define NOC_NO_CODEPOINT 0xFFFFFFFFu
/* The longest string (path, character set, text) an entry point reads. */
#define NOC_MAX_STRING_BYTES (1u << 20)

typedef enum noc_status {
    NOC_OK = 0,
    NOC_ERROR_INVALID_ARGUMENT = 1, /* a NULL pointer, a size or count out of range */
    NOC_ERROR_FILE_NOT_FOUND = 2,
    NOC_ERROR_NOT_A_FONT = 3,
    NOC_ERROR_FACE_INDEX = 4,
    NOC_ERROR_MISSING_GLYPH = 5, /* the font or pack has no glyph for a character */
    NOC_ERROR_FONT_DATA = 6,
    NOC_ERROR_OPENCL = 7,
    NOC_ERROR_KERNEL_BUILD = 8,
    NOC_ERROR_NO_DEVICE = 9,
    NOC_ERROR_IMAGE = 10,
    NOC_ERROR_PACK_FORMAT = 11, /* a truncated, corrupt or hostile .nocpack */
    NOC_ERROR_IO = 12,
    NOC_ERROR_BUFFER_TOO_SMALL = 13, /* a caller's buffer holds less than the result */
    NOC_ERROR_OUT_OF_MEMORY = 14,
    NOC_ERROR_INTERNAL = 15,
    NOC_ERROR_CANCELLED = 16 /* a progress callback stopped the work (noc_bake_with_progress) */
} noc_status;

typedef struct noc_context noc_context;   /* an OpenCL device opened for work */
typedef struct noc_pack noc_pack;         /* a baked font (.nocpack) */
typedef struct noc_renderer noc_renderer; /* a pack's textures on a device, ready to draw text */

/* --- versions and errors -------------------------------------------------------------------- */

/* The library's version, "MAJOR.MINOR.PATCH" (NOC_VERSION_STRING of the headers built with). */
NOC_C_API const char* noc_version(void);
/* "ok", "invalid argument", "file not found", ...; "unknown status" for other values. */
NOC_C_API const char* noc_status_name(noc_status status);
/* The message of the calling thread's last call: "" after a success. Valid until that thread's
 * next call into the library. Never NULL. */
NOC_C_API const char* noc_last_error(void);
/* Frees what a *_alloc function returned. */
NOC_C_API void noc_free(void* memory);

/* --- devices -------------------------------------------------------------------------------- */

/* device: an index or a substring of the device's name; NULL or "" takes $NOC_DEVICE, else the
 * first GPU, else the first CPU device. */
NOC_C_API noc_status noc_context_create(const char* device, noc_context** out);
NOC_C_API void noc_context_destroy(noc_context* context);
/* The device's name; valid while the context lives. */
NOC_C_API noc_status noc_context_device_name(const noc_context* context, const char** name);

/* --- packs ---------------------------------------------------------------------------------- */

typedef struct noc_model_config {
    int levels, features, base_resolution; /* the hash-grid encoding */
    double per_level_scale;
    int log2_table_size;
    int hidden, hidden_layers;     /* the MLP */
    uint32_t parameters_per_glyph; /* floats */
} noc_model_config;

typedef struct noc_pack_info {
    size_t glyph_count;
    uint32_t texture_size; /* S: the pack's textures are S × S */
    double units_per_em;
    double spread;           /* r, texels */
    const char* font_name;   /* file stem; valid while the pack lives */
    const char* font_family; /* valid while the pack lives */
    int embeds_font;         /* the font file is inside the pack */
    noc_model_config config;
} noc_pack_info;

/* Reads and validates a pack file. */
NOC_C_API noc_status noc_pack_open(const char* path, noc_pack** out);
/* Writes atomically (a temporary file, then a rename). */
NOC_C_API noc_status noc_pack_save(const noc_pack* pack, const char* path);
NOC_C_API void noc_pack_destroy(noc_pack* pack);
NOC_C_API noc_status noc_pack_get_info(const noc_pack* pack, noc_pack_info* info);
/* The glyphs' code points (NOC_NO_CODEPOINT for none), in pack order; capacity is in entries and
 * must be at least the glyph count. */
NOC_C_API noc_status noc_pack_codepoints(const noc_pack* pack, uint32_t* codepoints,
                                         size_t capacity);

/* --- baking --------------------------------------------------------------------------------- */

typedef enum noc_model_choice {
    NOC_MODEL_DEFAULT = 0, /* the paper's model */
    NOC_MODEL_AUTO = 1,    /* the large model for long outlines (noc bake --model auto) */
    NOC_MODEL_LARGE = 2
} noc_model_choice;

typedef struct noc_bake_settings {
    int iterations;       /* training steps, 0..10^7 (default 3000) */
    int batch;            /* samples per glyph per step, a multiple of 32 (default 16384) */
    double learning_rate; /* default 0.01 */
    uint64_t seed;        /* default 1 */
    int near_samples;     /* points near the outline per glyph (default 32768) */
    int band_samples;     /* points in the band per glyph (default 16384) */
    int group;      /* glyphs trained per launch set; 0: all at once; -1 (the default): as many as a
                       quarter of the device's memory holds */
    int model;      /* a noc_model_choice */
    int face_index; /* of the font file */
    int embed_font; /* the font file goes into the pack (default 1) */
} noc_bake_settings;

NOC_C_API noc_bake_settings noc_bake_settings_default(void);
/* Bakes the characters of `chars` (UTF-8; "A-Z" ranges as noc bake --chars) from a font file.
 * settings NULL: the defaults. A character the font lacks fails before any training. */
NOC_C_API noc_status noc_bake(noc_context* context, const char* font_path, const char* chars,
                              const noc_bake_settings* settings, noc_pack** out);

/* Where a bake is, as its progress callback sees it. The library fills it; later versions may add
 * fields at the end (the callback only reads it). */
typedef struct noc_bake_progress {
    uint32_t glyphs;                  /* the bake's */
    uint32_t groups;                  /* groups the glyphs train in (noc_bake_settings.group) */
    uint32_t group;                   /* the group training now, 0 .. groups - 1 */
    uint32_t group_first, group_last; /* its glyphs [first, last) */
    uint32_t glyphs_done;             /* glyphs of the groups before this one */
    int step, steps;                  /* of this group's training (0: the plan, before any) */
    double loss;                      /* mean over the group's glyphs at this step (0 at step 0) */
    double fraction;                  /* of the whole bake's steps, 0 .. 1 */
    double elapsed_seconds;           /* since the training began */
    double estimated_seconds;         /* the whole bake's, from the pace so far; 0: none yet */
} noc_bake_progress;

/* Called once with step 0 before any training (the plan: glyphs, groups, steps), then at least
 * every 100 steps of each group and about every 5 seconds, the first after the first step. The
 * progress is valid during the call only. Returning non-zero cancels the bake: noc_bake_with_
 * progress then returns NOC_ERROR_CANCELLED (the message says at which glyphs and step), sets
 * *out to NULL and writes no file. Called on the thread that called the bake; it must not call
 * the library with the bake's context. */
typedef int (*noc_bake_progress_fn)(const noc_bake_progress* progress, void* user);

/* noc_bake with a progress callback (NULL: none, as noc_bake); `user` is handed to it. */
NOC_C_API noc_status noc_bake_with_progress(noc_context* context, const char* font_path,
                                            const char* chars, const noc_bake_settings* settings,
                                            noc_bake_progress_fn progress, void* user,
                                            noc_pack** out);

/* How noc_bake_to_file writes its pack and what it goes on from (noc bake's -o, --resume,
 * --shard, --precision and --compress). */
typedef struct noc_bake_file_options {
    int resume; /* go on from OUT.partial, the glyphs a stopped bake of the same settings finished
                   (a grouped bake writes it after every group); 0: bake from the first glyph */
    uint32_t shard_index, shard_count; /* bake only slice shard_index (1-based) of shard_count
                                          (noc merge joins the parts); 0 and 0: the whole set */
    int fp16;                          /* store the parameters as fp16 (half the bytes) */
    int compress;                      /* zlib-compress the parameters */
} noc_bake_file_options;

NOC_C_API noc_bake_file_options noc_bake_file_options_default(void);
/* Bakes the characters of `chars` into the pack file `out_path`, as noc bake -o does: the path is
 * reserved first (a second bake to it is refused while this one runs, and it may not be the font),
 * a grouped bake's finished models wait in a scratch file rather than in memory and OUT.partial is
 * written after each group, and the pack is written whole or not at all. options NULL: the
 * defaults; progress as noc_bake_with_progress (NULL: none). On any error, a cancel included, an
 * existing file at out_path is left as it was; OUT.partial stays for a later resume. */
NOC_C_API noc_status noc_bake_to_file(noc_context* context, const char* font_path,
                                      const char* chars, const noc_bake_settings* settings,
                                      const noc_bake_file_options* options, const char* out_path,
                                      noc_bake_progress_fn progress, void* user);

/* --- textures ------------------------------------------------------------------------------- */

/* Floats noc_infer writes for `size` (0: the pack's texture size; else 8..2048 within 2 GiB of
 * textures): glyphs × size². */
NOC_C_API noc_status noc_infer_texel_count(const noc_pack* pack, int size, size_t* texels);
/* Every glyph's texture by batch-fused inference (what noc infer writes) into the caller's
 * buffer of `capacity` floats. */
NOC_C_API noc_status noc_infer(noc_context* context, const noc_pack* pack, int size, float* texels,
                               size_t capacity);
/* The same into memory the library allocates (free it with noc_free); *count: floats. */
NOC_C_API noc_status noc_infer_alloc(noc_context* context, const noc_pack* pack, int size,
                                     float** texels, size_t* count);
/* The exact SDF of each character of `chars` at size × size (16..1024), as noc sdf writes it:
 * *glyphs textures into memory the library allocates (free it with noc_free). */
NOC_C_API noc_status noc_exact_sdf_alloc(noc_context* context, const char* font_path,
                                         int face_index, const char* chars, int size,
                                         float** texels, size_t* glyphs);

/* --- text ----------------------------------------------------------------------------------- */

typedef enum noc_pixel_format {
    NOC_PIXELS_GRAY8 = 1, /* one byte a pixel: the Rec. 709 luma of the RGBA frame */
    NOC_PIXELS_RGBA8 = 4  /* straight RGBA, one byte a channel */
} noc_pixel_format;

typedef struct noc_render_settings {
    float color[4];      /* the text, straight RGBA in 0..1 (default white) */
    float background[4]; /* default opaque black */
    float padding;       /* pixels around the text, 0..4096 (default 16) */
} noc_render_settings;

NOC_C_API noc_render_settings noc_render_settings_default(void);
/* Infers the pack's textures onto the context's device once. The font shapes text: font_path
 * when not NULL, else the font embedded in the pack, else (for a pack opened from a file) a font
 * file named after the pack's font beside it; whichever it is, it is verified against the pack.
 * The renderer keeps the device open: it may outlive the context. */
NOC_C_API noc_status noc_renderer_create(noc_context* context, const noc_pack* pack,
                                         const char* font_path, noc_renderer** out);
NOC_C_API void noc_renderer_destroy(noc_renderer* renderer);
/* Renders UTF-8 `text` at `pixel_height` pixels an em (1..4096; settings NULL: the defaults)
 * into a frame sized to the text (at most 16384 pixels a side): *width and *height are set.
 * pixels NULL: only the size. Otherwise `capacity` bytes must hold width × height × format, else
 * NOC_ERROR_BUFFER_TOO_SMALL (sizes still set). Rows are top first, without gaps. The last frame
 * is kept, so asking for the size and then the pixels renders once. */
NOC_C_API noc_status noc_render_text(noc_renderer* renderer, const char* text, float pixel_height,
                                     const noc_render_settings* settings, noc_pixel_format format,
                                     uint8_t* pixels, size_t capacity, int* width, int* height);
/* Later frames draw with the style graph of a JSON file (docs/style-graphs.md: layers of fill
 * sources, distance bands, edge ramps and bevels) instead of the plain fill; NULL goes back to the
 * plain fill. A file that cannot be read or is not a valid style keeps the renderer's style as it
 * was; the error names the file and the node. */
NOC_C_API noc_status noc_renderer_set_style(noc_renderer* renderer, const char* style_path);

#ifdef __cplusplus
}
#endif

#endif /* NOC_CAPI_NOC_C_H */
