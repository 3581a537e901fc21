#include "noc/sdf/msdf_reference.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/kernel_contract.h"
#include "noc/sdf/sdf_reference.hpp"

#include <cmath>
#include <limits>

namespace noc {

namespace {

Vec2 tangent(const PreparedSegment& s, double t) {
    Vec2 chord = s.p2 - s.p0;
    if (!s.quadratic) return chord;
    Vec2 a = s.p1 - s.p0, b = s.p2 - s.p1;
    Vec2 d = a + t * (b - a);
    return (d.x == 0 && d.y == 0) ? chord : d;
}

Vec2 unit(Vec2 v) {
    double l = std::sqrt(dot(v, v));
    return l > 0 ? (1 / l) * v : v;
}

double pseudo_distance(const PreparedSegment& s, double t, double d, Vec2 p) {
    Vec2 q = prepared_point(s, t);
    double sd = cross(tangent(s, t), p - q) >= 0 ? d : -d;
    if (t <= 0) {
        Vec2 dir = unit(tangent(s, 0));
        Vec2 aq = p - s.p0;
        if (dot(aq, dir) < 0) {
            double ps = cross(dir, aq);
            if (std::fabs(ps) <= std::fabs(sd)) sd = ps;
        }
    } else if (t >= 1) {
        Vec2 dir = unit(tangent(s, 1));
        Vec2 bq = p - s.p2;
        if (dot(bq, dir) > 0) {
            double ps = cross(dir, bq);
            if (std::fabs(ps) <= std::fabs(sd)) sd = ps;
        }
    }
    return sd;
}

} // namespace

std::vector<std::uint32_t> segment_channels(const PreparedShape& shape,
                                            const std::vector<std::uint8_t>& edge_colour) {
    std::vector<std::uint32_t> out;
    out.reserve(shape.segments.size());
    for (const PreparedSegment& s : shape.segments) {
        if (s.source >= edge_colour.size())
            throw Error(ErrorKind::InvalidArgument,
                        "segment_channels: a segment's source edge has no colour");
        out.push_back((edge_colour[s.source] & NOC_EDGE_CHANNELS) |
                      (s.fill_left ? NOC_EDGE_FILL_LEFT : 0u));
    }
    return out;
}

std::array<double, 4> msdf_reference(const PreparedShape& shape,
                                     const std::vector<std::uint32_t>& channels, Vec2 p) {
    if (channels.size() != shape.segments.size())
        throw Error(ErrorKind::InvalidArgument, "msdf_reference: one channel word per segment");
    const double inf = std::numeric_limits<double>::infinity(), tie = NOC_MSDF_TIE;
    double bd[3] = {inf, inf, inf}, bo[3] = {2, 2, 2}, v[3] = {0, 0, 0};
    for (std::size_t i = 0; i < shape.segments.size(); ++i) {
        const PreparedSegment& s = shape.segments[i];
        const std::uint32_t c = channels[i];
        if (!s.visible || !(c & NOC_EDGE_CHANNELS)) continue;
        SegmentClosest ct = segment_closest(s, p);
        const double d = ct.distance, t = ct.t;
        Vec2 q = prepared_point(s, t);
        const double o = d > 0 ? std::fabs(dot(unit(tangent(s, t)), (1 / d) * (p - q))) : 0;
        bool better[3];
        bool any = false;
        for (int k = 0; k < 3; ++k) {
            better[k] = (c & (1u << k)) && (d < bd[k] - tie || (d <= bd[k] + tie && o < bo[k]));
            any = any || better[k];
        }
        if (!any) continue;
        double sd = pseudo_distance(s, t, d, p);
        if (!(c & NOC_EDGE_FILL_LEFT)) sd = -sd;
        for (int k = 0; k < 3; ++k)
            if (better[k]) bd[k] = d, bo[k] = o, v[k] = sd;
    }
    const double a = signed_distance(shape, p);
    std::array<double, 4> out{};
    for (int k = 0; k < 3; ++k)
        out[std::size_t(k)] = std::isinf(bd[k]) ? a : v[k];
    out[3] = a;
    return out;
}

} // namespace noc
