// The Gaussian-splatting baseline in the real-time scene (src/noc/baseline/README.md, "In the
// real-time scene"): the NOC rasterizer's binning (kernels/render/rasterizer.cl: per-tile
// instance lists, far to near) and this shading kernel, which splats every instance's Gaussians
// at every pixel it covers, every frame.
//
// A glyph's splats sit in a rigid (rotated, uniformly scaled) copy of its texel square on
// screen, so which splats can reach a point of the square does not depend on the frame: each
// glyph's splats are binned once, at construction, into a cells × cells grid over its square
// (a cell lists every splat whose 3-sigma box touches it, in index order). A pixel maps to its
// point of the instance's square, finds the point's cell and multiplies the transmittance of
// that cell's splats only, where looping over all the glyph's splats would be ~2,569 per pixel.
//
// Needs baseline/gaussian_splat.cl (noc_gs_alpha; prepared splats from gaussian_prepare) and
// the host/kernel contract (NOC_RASTER_TILE, NOC_FRAME_PAGE_SHIFT). Twin:
// render_scene_opacity_reference with ref_gaussian_opacity_at.

// Splats stop once the point's transmittance is below this (3DGS's early termination): what
// remains changes the opacity by less than 1e-4, far under an 8-bit step.
#define NOC_GS_SCENE_T_MIN 1e-4f

// Instance arrays as the rasterizer binned them (geo0 = centre, half side, depth; geo1 = cos,
// sin; slot = the glyph index, page 0). Splats: sgeo0/sgeo1 ([glyph][count]); cell c of glyph g
// lists cell_list[cell_offsets[g * cells² + c] .. cell_offsets[g * cells² + c + 1]) (global
// splat indices); cell (cx, cy) is c = cy * cells + cx with cy counted from the square's bottom.
// fr: the frame's scalars (kernel_contract.h, NocRasterFrame): size the glyphs' texel side,
// glyphs and cells the models' count and cells per side.
__kernel void gaussian_scene_shade(__global const uint* list, __global const uint* offsets,
                                   __global const float4* geo0, __global const float4* geo1,
                                   __global const float4* color, __global const uint* slot,
                                   __global const float4* sgeo0, __global const float4* sgeo1,
                                   __global const uint* cell_offsets,
                                   __global const uint* cell_list, const NocRasterFrame fr,
                                   __global uint* frame) {
    const uint tiles_x = fr.tiles_x, width = fr.width, height = fr.height;
    const uint glyphs = fr.glyphs, cells = fr.cells;
    const float size = (float)fr.size;
    const float4 background =
        (float4)(fr.background[0], fr.background[1], fr.background[2], fr.background[3]);
    uint x = get_global_id(0), y = get_global_id(1);
    if (x >= width || y >= height) return;
    uint tile = (y / NOC_RASTER_TILE) * tiles_x + x / NOC_RASTER_TILE;
    float2 p = (float2)((float)x + 0.5f, (float)y + 0.5f);
    float4 c = background; // premultiplied
    const float fc = (float)cells;
    for (uint k = offsets[tile]; k < offsets[tile + 1]; ++k) {
        uint i = list[k];
        float4 g0 = geo0[i], g1 = geo1[i];
        float2 d = p - g0.xy;
        // The rasterizer's instance frame: the texture spans [-half, half]² there.
        float lx = g1.x * d.x + g1.y * d.y, ly = -g1.y * d.x + g1.x * d.y;
        float u = lx / (2.0f * g0.z) + 0.5f, v = ly / (2.0f * g0.z) + 0.5f;
        if (u < 0.0f || u >= 1.0f || v < 0.0f || v >= 1.0f) continue;
        uint g = slot[i] & ((1u << NOC_FRAME_PAGE_SHIFT) - 1u);
        if (g >= glyphs) continue; // the host refuses such scenes; never read past the models
        // Texture v runs down, the splats' y up.
        float w = 1.0f - v;
        float px = u * size, py = w * size;
        uint cx = min((uint)(u * fc), cells - 1u), cy = min((uint)(w * fc), cells - 1u);
        size_t cell = (size_t)g * cells * cells + cy * cells + cx;
        float T = 1.0f;
        for (uint s = cell_offsets[cell], e = cell_offsets[cell + 1];
             s < e && T >= NOC_GS_SCENE_T_MIN; ++s) {
            uint at = cell_list[s];
            float su, sv, se;
            int open;
            T *= 1.0f - noc_gs_alpha(sgeo0[at], sgeo1[at], px, py, &su, &sv, &se, &open);
        }
        float4 col = color[i];
        float a = col.w * (1.0f - T);
        c = (float4)(col.xyz * a, a) + (1.0f - a) * c;
    }
    uint4 q = convert_uint4_sat_rte(clamp(c, 0.0f, 1.0f) * 255.0f);
    frame[y * width + x] = q.x | (q.y << 8) | (q.z << 16) | (q.w << 24);
}
