// The host/kernel contract: every constant that both the C++ host code and the OpenCL kernels
// rely on, in one header that is valid C++17 and valid OpenCL C 1.2. The build embeds it in
// front of every OpenCL program (build_program, runtime/runtime_cl.hpp); C++ code reads it
// through the stage headers that give the values types and names (sdf/texel_grid.hpp,
// render/effect_style.hpp, model/training_settings.hpp, render/rasterizer.hpp). Plain macros,
// because the kernels need some of them as array sizes and in #if. docs/design.md explains what
// each one means.
#ifndef NOC_KERNEL_CONTRACT_H
#define NOC_KERNEL_CONTRACT_H

// --- Texel grid ------------------------------------------------------------------------------
// Texel (col, row) of an S×S grid, row 0 on top, has its centre at
// (col + NOC_TEXEL_CENTRE, S - row - NOC_TEXEL_CENTRE) in y-up texel units.
#define NOC_TEXEL_CENTRE 0.5f

// Valid-region mask states, one byte per texel.
#define NOC_MASK_EXTERIOR 0
#define NOC_MASK_BAND 1
#define NOC_MASK_INTERIOR 2

// --- Prepared segments (sdf/sdf_sampler.cpp -> kernels/sdf/sdf.cl) ---------------------------
// A segment is 8 floats: p0.xy, p1.xy, p2.xy, flags (a uint's bit pattern), unused.
#define NOC_SEGMENT_FLOATS 8
#define NOC_SEGMENT_QUADRATIC 1u
#define NOC_SEGMENT_VISIBLE 2u
// Multi-channel fields (sdf/msdf_sampler.cpp -> kernels/sdf/msdf.cl): one uint per segment,
// bits 0-2 the channels of its edge colour (geometry/edge_colouring.hpp: red 1, green 2,
// blue 4) and NOC_EDGE_FILL_LEFT when the filled region lies on its left.
#define NOC_EDGE_CHANNELS 7u
#define NOC_EDGE_FILL_LEFT 8u
// Two edges whose distances from a point differ by at most this (shape units: atlas pixels)
// tie, and the one the point lies more squarely beside wins (msdfgen's rule).
#define NOC_MSDF_TIE 1e-4f

// --- Model kernels (kernels/model, kernels/inference) ----------------------------------------
// Samples (or texels) per work-item step: independent FMA chains over float16 hidden units.
#define NOC_TILE 4
// Gradient blocks per glyph in training, summed by adam_step in a fixed order.
#define NOC_CHUNKS 8
// Training's sample choice: a 32-bit integer hash (two multiply-xorshift rounds), and the
// constants that mix the step number into each glyph's seed (model/train_reference.cpp).
#define NOC_HASH_MUL1 0x7feb352du
#define NOC_HASH_MUL2 0x846ca68bu
#define NOC_STEP_MUL 0x9E3779B9u
#define NOC_STEP_ADD 0x632BE5ABu

// One Adam step's scalars, as every Adam kernel takes them (by value): this step's learning
// rate, Adam's constants, and the bias corrections 1 - beta1^t and 1 - beta2^t of step t
// (1-based). Made by one host function (model/adam_state.hpp, adam_step_scalars). Plain floats
// only, so the layout is the same in C++ and OpenCL C.
typedef struct {
    float lr, beta1, beta2, eps;
    float bias1, bias2;
} NocAdamStep;

// One training step's scalars, as both training launch shapes take them (by value; made by
// model/train_launch.cpp). Each of a glyph's NOC_CHUNKS gradient chunks owns batch / NOC_CHUNKS
// batch positions; a launch runs positions [chunk_begin, chunk_end) of every chunk (a multiple of
// NOC_TILE each), so a device that cuts long loops short runs a step as several launches with the
// same result. round: the work-group shape's samples per round (a multiple of NOC_TILE; the
// size of its __local scratch); the tile shape does not read it.
typedef struct {
    unsigned int step, batch;
    unsigned int take_centres, take_near, take_pixels;
    unsigned int chunk_begin, chunk_end, round;
    float huber_beta, image_weight;
} NocTrainStep;

// One glyph's share of a training step, as every training kernel reads it from one buffer
// (made by model/train_launch.cpp, glyph_step_info): the glyph's sample pool sections in
// order (its first sample, then how many texel centres, near-surface and band samples), its
// image-phase pixels (first, count; zero outside the phase or for a baseline) and its 32-bit
// seed. Plain unsigned ints, so the layout is the same in C++ and OpenCL C.
typedef struct {
    unsigned int begin, n_centres, n_near, n_band;
    unsigned int pixel_begin, n_pixels;
    unsigned int seed, unused;
} NocGlyphInfo;

// One instance's gradient window in the rasterizer's backward pass (made by
// render/rasterizer_backward.cpp): the pixels of its bounding box on the frame, x0..x1 and
// y0..y1 inclusive (x1 < x0: none), and its first cell in the windows' cells. Plain ints, so the
// layout is the same in C++ and OpenCL C.
typedef struct {
    int x0, y0, x1, y1;
    unsigned int first, unused[3];
} NocGradWindow;

// --- Real-time rasterizer (kernels/render/rasterizer.cl) -------------------------------------
#define NOC_RASTER_TILE 32 // screen tile side, pixels
#define NOC_SPAN 16        // pixels per work-item in the span shading shape (CPU devices)
// Pool pages one frame can sample (kernel arguments pool0..pool7), and how an instance's texture
// is named: its page (of those) in the bits from NOC_FRAME_PAGE_SHIFT up, its slot below.
#define NOC_FRAME_PAGES 8
#define NOC_FRAME_PAGE_SHIFT 24

// One frame's scalars, as every shading kernel over the rasterizer's tile lists takes them (by
// value): shade and shade_span (render/rasterizer.cpp), raster_backward_pixels
// (render/rasterizer_backward.cpp), nerf_scene_shade and gaussian_scene_shade
// (baseline/nerf_scene.cpp, baseline/gaussian_scene.cpp). background: premultiplied RGBA;
// tiles_x: screen tiles across; width, height: the frame in pixels; size: texels on a texture's
// (a glyph's) side; threshold, spread: the SDF's edge and spread. beta, scale: the edit-feedback
// loss's smooth L1 beta and weight (raster_backward_pixels only); glyphs, cells: the Gaussian
// scene's glyph count and splat cells per glyph side (gaussian_scene_shade only). Fields a
// kernel does not read are 0. Plain floats and uints only, so the layout is the same in C++ and
// OpenCL C.
typedef struct {
    float background[4];
    unsigned int tiles_x, width, height, size;
    float threshold, spread;
    float beta, scale;
    unsigned int glyphs, cells;
    unsigned int unused[2];
} NocRasterFrame;

// --- Gaussian-splatting baseline (kernels/baseline/gaussian_splat.cl) ------------------------
// One gaussian_forward launch's scalars (by value; made by baseline/gaussian_render.cpp): count
// splats per glyph; width × height pixels per glyph image, a size-texel square; the splat tile
// lists' tile side in pixels, tiles across, tiles per glyph and list capacity per glyph; mode 0
// (opacity) or 1 (training: smooth L1 of beta against the target). Plain floats and uints only,
// so the layout is the same in C++ and OpenCL C.
typedef struct {
    unsigned int count, width, height;
    unsigned int tile, tiles_x, tiles, capacity;
    unsigned int mode;
    float size, beta;
} NocSplatForward;

// --- Procedural effects ------------------------------------------------------------------------
// How far the fixed effects move a glyph's shadow, in texels: the default 4-texel margin of the
// glyph fit.
#define NOC_FX_MAX_SHADOW_OFFSET 4.0f
// How far lengths reach in texels for an SDF of spread r, which saturates r texels from the
// edge: r less these insets. An outline's one-pixel edge ramp and a shadow's softness ramp end a
// texel inside, r - 1; a glow's falloff may reach r - 1/2. The fixed effects' kernel
// (noc_fx_texels) and host twin (effect_texels) read them here; style graphs' generated code and
// twin through style/style_math.hpp.
#define NOC_FX_OUTLINE_INSET 1.0f
#define NOC_FX_GLOW_INSET 0.5f
#define NOC_FX_SOFTNESS_INSET 1.0f

// One scene's effects as the shading kernel reads them (a __constant buffer holding one
// struct). Sizes are output pixels; colours straight RGBA. Plain floats only, so the layout is
// the same in C++ and OpenCL C.
typedef struct {
    float shadow_color[4];
    float glow_color[4];
    float outline_color[4];
    float outline_width;
    float glow_radius;
    float shadow_offset[2];
    float shadow_softness;
    float unused[3];
} NocEffectParams;

#endif
