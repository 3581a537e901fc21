#include "noc/sdf/sdf_sampler.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

#include <cstring>
#include <limits>

namespace noc {

std::vector<float> pack_segments(const PreparedShape& shape) {
    std::vector<float> out;
    out.reserve(shape.segments.size() * NOC_SEGMENT_FLOATS);
    for (const PreparedSegment& s : shape.segments) {
        std::uint32_t flags =
            (s.quadratic ? NOC_SEGMENT_QUADRATIC : 0u) | (s.visible ? NOC_SEGMENT_VISIBLE : 0u);
        float f;
        std::memcpy(&f, &flags, sizeof f);
        const float v[NOC_SEGMENT_FLOATS] = {float(s.p0.x),
                                             float(s.p0.y),
                                             float(s.p1.x),
                                             float(s.p1.y),
                                             float(s.p2.x),
                                             float(s.p2.y),
                                             f,
                                             0.0f};
        out.insert(out.end(), v, v + NOC_SEGMENT_FLOATS);
    }
    return out;
}

SdfSampler::SdfSampler(Runtime& runtime)
    : runtime_(&runtime), local_(launch_params(runtime.info()).sdf_local) {
    cl::Program program = build_program(runtime, {"sdf/sdf.cl"});
    points_kernel_ = Kernel(runtime, program, "sdf_points");
    grid_kernel_ = Kernel(runtime, program, "sdf_grid");
}

DeviceShapes SdfSampler::upload(const std::vector<const PreparedShape*>& shapes) {
    if (shapes.size() >= std::numeric_limits<std::uint32_t>::max())
        throw Error(ErrorKind::InvalidArgument, "too many glyphs in one SDF batch");
    std::vector<float> segs;
    std::vector<std::uint32_t> offsets{0};
    std::vector<std::uint32_t> fill;
    for (const PreparedShape* s : shapes) {
        std::vector<float> packed = pack_segments(*s);
        if ((segs.size() + packed.size()) / NOC_SEGMENT_FLOATS >=
            std::numeric_limits<std::uint32_t>::max())
            throw Error(ErrorKind::InvalidArgument, "too many segments in one SDF batch");
        segs.insert(segs.end(), packed.begin(), packed.end());
        offsets.push_back(static_cast<std::uint32_t>(segs.size() / NOC_SEGMENT_FLOATS));
        fill.push_back(s->fill_rule == FillRule::EvenOdd ? 1u : 0u);
    }
    std::string what = std::to_string(shapes.size()) + " glyph outlines";
    DeviceShapes d;
    d.segments = noc::upload(*runtime_, segs, what);
    d.offsets = noc::upload(*runtime_, offsets, what);
    d.fill_rules = noc::upload(*runtime_, fill, what);
    d.glyphs = static_cast<std::uint32_t>(shapes.size());
    d.segment_count = offsets.back();
    return d;
}

SdfSamples SdfSampler::sample_points(const DeviceShapes& shapes, const std::vector<Vec2>& points,
                                     const std::vector<std::uint32_t>& glyph_of_point,
                                     double spread) {
    if (points.size() != glyph_of_point.size())
        throw Error(ErrorKind::InvalidArgument, "sample_points: one glyph index per point");
    if (points.size() >= std::numeric_limits<std::uint32_t>::max())
        throw Error(ErrorKind::InvalidArgument, "sample_points: too many points");
    for (std::uint32_t g : glyph_of_point)
        if (g >= shapes.glyphs)
            throw Error(ErrorKind::InvalidArgument,
                        "sample_points: glyph index " + std::to_string(g) + " out of range");
    SdfSamples out;
    std::size_t n = points.size();
    if (n == 0) return out;
    std::vector<float> xy(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        xy[2 * i] = static_cast<float>(points[i].x);
        xy[2 * i + 1] = static_cast<float>(points[i].y);
    }
    Runtime& rt = *runtime_;
    std::string what = std::to_string(n) + " signed distances (sdf_points)";
    cl::Buffer pts = noc::upload(rt, xy, what), owner = noc::upload(rt, glyph_of_point, what);
    cl::Buffer bd = device_buffer(rt, n * sizeof(float), what, Access::WriteOnly);
    cl::Buffer bs = device_buffer(rt, n * sizeof(float), what, Access::WriteOnly);
    cl::Buffer bm = device_buffer(rt, n, what, Access::WriteOnly);
    points_kernel_.launch(cl::NDRange(round_up(n, local_)), cl::NDRange(local_), shapes.segments,
                          shapes.offsets, shapes.fill_rules, pts, owner, static_cast<cl_uint>(n),
                          static_cast<float>(spread), bd, bs, bm);
    out.d = download<float>(rt, bd, n, what);
    out.sdf = download<float>(rt, bs, n, what);
    out.mask = download<std::uint8_t>(rt, bm, n, what);
    return out;
}

std::vector<SdfGrid> SdfSampler::sample_grids(const DeviceShapes& shapes, int size, double spread) {
    if (size < 1 || size > 4096)
        throw Error(ErrorKind::InvalidArgument,
                    "SDF grid size " + std::to_string(size) + " is outside 1..4096");
    std::size_t per = static_cast<std::size_t>(size) * size;
    std::size_t n = per * shapes.glyphs;
    std::vector<SdfGrid> grids(shapes.glyphs);
    if (n == 0) return grids;
    Runtime& rt = *runtime_;
    std::string what = "SDF grids of " + std::to_string(shapes.glyphs) + " glyphs";
    cl::Buffer bd = device_buffer(rt, n * sizeof(float), what, Access::WriteOnly);
    cl::Buffer bs = device_buffer(rt, n * sizeof(float), what, Access::WriteOnly);
    cl::Buffer bm = device_buffer(rt, n, what, Access::WriteOnly);
    grid_kernel_.launch(cl::NDRange(round_up(per, local_), shapes.glyphs), cl::NDRange(local_, 1),
                        shapes.segments, shapes.offsets, shapes.fill_rules,
                        static_cast<cl_uint>(size), static_cast<float>(spread), bd, bs, bm);
    std::vector<float> d = download<float>(rt, bd, n, what), s = download<float>(rt, bs, n, what);
    std::vector<std::uint8_t> m = download<std::uint8_t>(rt, bm, n, what);
    for (std::uint32_t g = 0; g < shapes.glyphs; ++g) {
        SdfGrid& grid = grids[g];
        grid.size = size;
        grid.d.assign(d.begin() + g * per, d.begin() + (g + 1) * per);
        grid.sdf.assign(s.begin() + g * per, s.begin() + (g + 1) * per);
        grid.mask.assign(m.begin() + g * per, m.begin() + (g + 1) * per);
    }
    return grids;
}

} // namespace noc
