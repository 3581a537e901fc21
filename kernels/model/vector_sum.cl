// The horizontal sum of a float16, for the MLPs that vectorise along hidden units (the NOC's,
// model/model.cl, and the NeRF-MLP baseline's, baseline/nerf.cl). Needs no configuration.
__attribute__((always_inline)) float noc_hsum16(float16 v) {
    float8 a = v.lo + v.hi;
    float4 b = a.lo + a.hi;
    float2 c = b.lo + b.hi;
    return c.x + c.y;
}
