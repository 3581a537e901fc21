// Exact signed distance (docs/design.md, "Signed distance") for many glyphs in one launch.
// Twin: src/noc/sdf/sdf_reference.cpp (same math in double precision).
//
// Segments: float8 (p0.xy, p1.xy, p2.xy, flags, unused) with the NOC_SEGMENT_* flags of the
// contract (quadratic; visible = on the filled region's boundary). Pieces are monotone in y.
// Glyph g owns segments [seg_offset[g], seg_offset[g + 1]); fill[g] is 0 nonzero, 1 even-odd.

__attribute__((always_inline)) float noc_x_at_y(float8 s, uint quad, float y) {
    float t;
    if (!quad) {
        t = (y - s.s1) / (s.s5 - s.s1);
    } else {
        float a = s.s1 - 2.0f * s.s3 + s.s5;
        float b = 2.0f * (s.s3 - s.s1);
        float c = s.s1 - y;
        if (fabs(a) < 1e-6f * fabs(b)) {
            t = -c / b;
        } else {
            float disc = fmax(b * b - 4.0f * a * c, 0.0f);
            float q = -0.5f * (b + copysign(sqrt(disc), b));
            float t1 = q / a;
            float t2 = q != 0.0f ? c / q : t1;
            float o1 = t1 < 0.0f ? -t1 : (t1 > 1.0f ? t1 - 1.0f : 0.0f);
            float o2 = t2 < 0.0f ? -t2 : (t2 > 1.0f ? t2 - 1.0f : 0.0f);
            t = o1 <= o2 ? t1 : t2;
        }
    }
    t = clamp(t, 0.0f, 1.0f);
    float u = 1.0f - t;
    return u * u * s.s0 + 2.0f * u * t * s.s2 + t * t * s.s4;
}

// Winding contribution of one y-monotone piece for a ray from p towards +x.
__attribute__((always_inline)) int noc_winding(float8 s, uint flags, float2 p) {
    float y0 = s.s1, y1 = s.s5;
    if (y0 == y1) return 0;
    int up = y0 < y1;
    float lo = up ? y0 : y1, hi = up ? y1 : y0;
    if (p.y < lo || p.y >= hi) return 0;
    if (noc_x_at_y(s, flags & NOC_SEGMENT_QUADRATIC, p.y) > p.x) return up ? 1 : -1;
    return 0;
}

// (squared distance, parameter) of the closest point of a line from a to b.
__attribute__((always_inline)) float2 noc_closest_line(float2 a, float2 b, float2 p) {
    float2 d = b - a;
    float dd = dot(d, d);
    float t = dd > 0.0f ? clamp(dot(p - a, d) / dd, 0.0f, 1.0f) : 0.0f;
    float2 e = a + t * d - p;
    return (float2)(dot(e, e), t);
}

__attribute__((always_inline)) float noc_dist2_line(float2 a, float2 b, float2 p) {
    return noc_closest_line(a, b, p).x;
}

// One candidate parameter of the closest point, polished by Newton steps on
// f(t) = (q + 2tA + t^2 C).(A + tC), then (the squared distance there, t).
__attribute__((always_inline)) float2 noc_quad_candidate(float t, float k3, float k2, float k1,
                                                         float k0, float2 q, float2 A, float2 C) {
    t = clamp(t, 0.0f, 1.0f);
    for (int it = 0; it < 3; ++it) {
        float f = ((k3 * t + k2) * t + k1) * t + k0;
        float df = (3.0f * k3 * t + 2.0f * k2) * t + k1;
        if (df <= 0.0f) break;
        t = clamp(t - f / df, 0.0f, 1.0f);
    }
    float2 e = q + (2.0f * t) * A + (t * t) * C;
    return (float2)(dot(e, e), t);
}

// The nearer of two (squared distance, parameter) candidates, the first on a tie.
__attribute__((always_inline)) float2 noc_nearer(float2 best, float2 c) {
    return c.x < best.x ? c : best;
}

// (squared distance, parameter) of the closest point of a quadratic Bézier to p: the ends, the
// projection on the chord (the start that matters for flat curves, where the closed form loses
// precision) and the closed-form roots of the cubic f(t) = 0. No private arrays: PoCL keeps those
// per work-item on the stack of the work-group function, which large work-groups overflow.
__attribute__((always_inline)) float2 noc_closest_quad(float2 p0, float2 p1, float2 p2, float2 p) {
    float2 A = p1 - p0;
    float2 C = p0 - 2.0f * p1 + p2;
    float2 q = p0 - p;
    float k3 = dot(C, C), k2 = 3.0f * dot(A, C), k1 = 2.0f * dot(A, A) + dot(q, C), k0 = dot(q, A);
    float2 chord = p2 - p0;
    float2 best = noc_quad_candidate(0.0f, k3, k2, k1, k0, q, A, C);
    best = noc_nearer(best, noc_quad_candidate(1.0f, k3, k2, k1, k0, q, A, C));
    best = noc_nearer(best, noc_quad_candidate(dot(p - p0, chord) / fmax(dot(chord, chord), 1e-30f),
                                               k3, k2, k1, k0, q, A, C));
    if (k3 > 1e-6f * dot(A, A)) {
        float a = k2 / k3, b = k1 / k3, c = k0 / k3;
        float a2 = a * a;
        float Q = (a2 - 3.0f * b) / 9.0f;
        float R = (a * (2.0f * a2 - 9.0f * b) + 27.0f * c) / 54.0f;
        float R2 = R * R, Q3 = Q * Q * Q;
        float a3 = a / 3.0f;
        if (R2 < Q3) {
            float th = acos(clamp(R / sqrt(Q3), -1.0f, 1.0f));
            float m = -2.0f * sqrt(Q);
            best = noc_nearer(best,
                              noc_quad_candidate(m * cos(th / 3.0f) - a3, k3, k2, k1, k0, q, A, C));
            best = noc_nearer(best, noc_quad_candidate(m * cos((th + 2.0f * M_PI_F) / 3.0f) - a3,
                                                       k3, k2, k1, k0, q, A, C));
            best = noc_nearer(best, noc_quad_candidate(m * cos((th - 2.0f * M_PI_F) / 3.0f) - a3,
                                                       k3, k2, k1, k0, q, A, C));
        } else {
            float Aa = -copysign(cbrt(fabs(R) + sqrt(R2 - Q3)), R);
            float Bb = Aa == 0.0f ? 0.0f : Q / Aa;
            best = noc_nearer(best, noc_quad_candidate((Aa + Bb) - a3, k3, k2, k1, k0, q, A, C));
        }
    }
    return best;
}

__attribute__((always_inline)) float noc_dist2_quad(float2 p0, float2 p1, float2 p2, float2 p) {
    return noc_closest_quad(p0, p1, p2, p).x;
}

// Signed distance (texels, positive inside) from p to glyph g's filled region's boundary.
__attribute__((always_inline)) float noc_signed_distance(__global const float8* segs, uint begin,
                                                         uint end, uint fill, float2 p) {
    // Seed the bound with the nearest start point of a visible piece (a point on the boundary),
    // so the box test below culls from the first piece on.
    float best = INFINITY;
    for (uint i = begin; i < end; ++i) {
        float8 s = segs[i];
        float2 e = s.s01 - p;
        if (as_uint(s.s6) & NOC_SEGMENT_VISIBLE) best = fmin(best, dot(e, e));
    }
    int w = 0;
    for (uint i = begin; i < end; ++i) {
        float8 s = segs[i];
        uint flags = as_uint(s.s6);
        w += noc_winding(s, flags, p);
        if (flags & NOC_SEGMENT_VISIBLE) {
            // The curve lies in its control points' box: skip it when the box is farther than
            // the best distance so far (an exact bound, so results are unchanged).
            float2 lo = fmin(fmin(s.s01, s.s23), s.s45), hi = fmax(fmax(s.s01, s.s23), s.s45);
            float2 out = fmax(fmax(lo - p, p - hi), 0.0f);
            if (dot(out, out) <= best) {
                float d2 = (flags & NOC_SEGMENT_QUADRATIC) ? noc_dist2_quad(s.s01, s.s23, s.s45, p)
                                                           : noc_dist2_line(s.s01, s.s45, p);
                best = fmin(best, d2);
            }
        }
    }
    int inside = fill ? (w & 1) : (w != 0);
    float d = sqrt(best);
    return inside ? d : -d;
}

__attribute__((always_inline)) void noc_store_sdf(float d, float spread, uint i,
                                                  __global float* out_d, __global float* out_sdf,
                                                  __global uchar* out_mask) {
    out_d[i] = d;
    out_sdf[i] = clamp(0.5f + d / (2.0f * spread), 0.0f, 1.0f);
    out_mask[i] = d <= -(spread + 1.0f) ? NOC_MASK_EXTERIOR
                                        : (d >= spread + 1.0f ? NOC_MASK_INTERIOR : NOC_MASK_BAND);
}

// Arbitrary query points: point i belongs to glyph point_glyph[i].
__kernel void sdf_points(__global const float8* segs, __global const uint* seg_offset,
                         __global const uint* fill, __global const float2* points,
                         __global const uint* point_glyph, uint n_points, float spread,
                         __global float* out_d, __global float* out_sdf, __global uchar* out_mask) {
    uint i = get_global_id(0);
    if (i >= n_points) return;
    uint g = point_glyph[i];
    float d = noc_signed_distance(segs, seg_offset[g], seg_offset[g + 1], fill[g], points[i]);
    noc_store_sdf(d, spread, i, out_d, out_sdf, out_mask);
}

// Texel centres of a size×size grid per glyph, top row first: global (size*size, glyphs).
__kernel void sdf_grid(__global const float8* segs, __global const uint* seg_offset,
                       __global const uint* fill, uint size, float spread, __global float* out_d,
                       __global float* out_sdf, __global uchar* out_mask) {
    uint t = get_global_id(0);
    uint g = get_global_id(1);
    if (t >= size * size) return;
    uint row = t / size, col = t % size;
    float2 p = (float2)((float)col + NOC_TEXEL_CENTRE, (float)(size - row) - NOC_TEXEL_CENTRE);
    float d = noc_signed_distance(segs, seg_offset[g], seg_offset[g + 1], fill[g], p);
    noc_store_sdf(d, spread, g * size * size + t, out_d, out_sdf, out_mask);
}
