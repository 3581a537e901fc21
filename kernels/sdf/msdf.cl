// Multi-channel signed pseudo-distance (msdfgen's method; docs/design.md, "Atlas types") for
// many glyphs in one launch. Built after sdf.cl: the same segment buffers and distance helpers.
// Twin: src/noc/sdf/msdf_reference.cpp (same math in double precision).
//
// channels[i] (NOC_EDGE_* of the contract): segment i's edge colour and which side is filled.
// Per channel, among the visible segments of that colour, the nearest (a tie within
// NOC_MSDF_TIE broken by the smaller |cos| between its tangent and the way to the point), then
// the signed distance to it extended past its ends along their tangents (the pseudo-distance),
// positive on the filled side. Channel w is the true signed distance.

// The tangent of segment s at t (not normalised; never zero for a piece of nonzero length).
__attribute__((always_inline)) float2 noc_tangent(float8 s, uint quad, float t) {
    float2 chord = s.s45 - s.s01;
    if (!quad) return chord;
    float2 d = mix(s.s23 - s.s01, s.s45 - s.s23, t);
    return (d.x == 0.0f && d.y == 0.0f) ? chord : d;
}

__attribute__((always_inline)) float noc_cross2(float2 a, float2 b) {
    return a.x * b.y - a.y * b.x;
}

// The signed pseudo-distance from p to segment s whose closest point has parameter t and lies
// at distance d, positive on the segment's left.
__attribute__((always_inline)) float noc_pseudo_distance(float8 s, uint quad, float t, float d,
                                                         float2 p) {
    float u = 1.0f - t;
    float2 q =
        quad ? u * u * s.s01 + 2.0f * u * t * s.s23 + t * t * s.s45 : s.s01 + t * (s.s45 - s.s01);
    float sd = noc_cross2(noc_tangent(s, quad, t), p - q) >= 0.0f ? d : -d;
    if (t <= 0.0f) {
        float2 dir = normalize(noc_tangent(s, quad, 0.0f));
        float2 aq = p - s.s01;
        if (dot(aq, dir) < 0.0f) {
            float ps = noc_cross2(dir, aq);
            if (fabs(ps) <= fabs(sd)) sd = ps;
        }
    } else if (t >= 1.0f) {
        float2 dir = normalize(noc_tangent(s, quad, 1.0f));
        float2 bq = p - s.s45;
        if (dot(bq, dir) > 0.0f) {
            float ps = noc_cross2(dir, bq);
            if (fabs(ps) <= fabs(sd)) sd = ps;
        }
    }
    return sd;
}

// Whether a candidate at distance d with orthogonality o beats the best (bd, bo) so far.
__attribute__((always_inline)) int noc_msdf_better(float d, float o, float bd, float bo) {
    return d < bd - NOC_MSDF_TIE || (d <= bd + NOC_MSDF_TIE && o < bo);
}

__attribute__((always_inline)) float4 noc_msdf(__global const float8* segs,
                                               __global const uint* channels, uint begin, uint end,
                                               uint fill, float2 p) {
    float3 bd = (float3)(INFINITY), bo = (float3)(2.0f), v = (float3)(0.0f);
    for (uint i = begin; i < end; ++i) {
        float8 s = segs[i];
        uint flags = as_uint(s.s6);
        uint c = channels[i];
        if (!(flags & NOC_SEGMENT_VISIBLE) || !(c & NOC_EDGE_CHANNELS)) continue;
        // Skip a segment whose box lies beyond every channel it could improve (exact bound).
        float lim =
            fmax(fmax((c & 1u) ? bd.x : 0.0f, (c & 2u) ? bd.y : 0.0f), (c & 4u) ? bd.z : 0.0f) +
            NOC_MSDF_TIE;
        float2 lo = fmin(fmin(s.s01, s.s23), s.s45), hi = fmax(fmax(s.s01, s.s23), s.s45);
        float2 out = fmax(fmax(lo - p, p - hi), 0.0f);
        if (dot(out, out) > lim * lim) continue;
        uint quad = flags & NOC_SEGMENT_QUADRATIC;
        float2 ct =
            quad ? noc_closest_quad(s.s01, s.s23, s.s45, p) : noc_closest_line(s.s01, s.s45, p);
        float d = sqrt(ct.x), t = ct.y;
        float u = 1.0f - t;
        float2 q = quad ? u * u * s.s01 + 2.0f * u * t * s.s23 + t * t * s.s45
                        : s.s01 + t * (s.s45 - s.s01);
        float o = d > 0.0f ? fabs(dot(normalize(noc_tangent(s, quad, t)), (p - q) / d)) : 0.0f;
        int bx = (c & 1u) && noc_msdf_better(d, o, bd.x, bo.x);
        int by = (c & 2u) && noc_msdf_better(d, o, bd.y, bo.y);
        int bz = (c & 4u) && noc_msdf_better(d, o, bd.z, bo.z);
        if (!(bx || by || bz)) continue;
        float sd = noc_pseudo_distance(s, quad, t, d, p);
        if (!(c & NOC_EDGE_FILL_LEFT)) sd = -sd;
        if (bx) bd.x = d, bo.x = o, v.x = sd;
        if (by) bd.y = d, bo.y = o, v.y = sd;
        if (bz) bd.z = d, bo.z = o, v.z = sd;
    }
    float a = noc_signed_distance(segs, begin, end, fill, p);
    // A channel no edge is coloured with takes the true distance.
    return (float4)(isinf(bd.x) ? a : v.x, isinf(bd.y) ? a : v.y, isinf(bd.z) ? a : v.z, a);
}

// Arbitrary query points: point i belongs to glyph point_glyph[i]; out[i] = (r, g, b, true).
__kernel void msdf_points(__global const float8* segs, __global const uint* seg_offset,
                          __global const uint* fill, __global const uint* channels,
                          __global const float2* points, __global const uint* point_glyph,
                          uint n_points, __global float4* out) {
    uint i = get_global_id(0);
    if (i >= n_points) return;
    uint g = point_glyph[i];
    out[i] = noc_msdf(segs, channels, seg_offset[g], seg_offset[g + 1], fill[g], points[i]);
}
