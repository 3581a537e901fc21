#include "noc/sdf_sampler.hpp"

#include "noc/errors.hpp"

#include <cstring>
#include <limits>

namespace noc {

namespace {

constexpr std::uint32_t kQuadratic = 1u, kVisible = 2u;
// An explicit work-group size: left to itself PoCL picks thousands of work-items per group,
// whose per-item state can overflow its worker threads' stacks.
constexpr std::size_t kLocal = 64;
std::size_t round_up(std::size_t n, std::size_t m) {
    return (n + m - 1) / m * m;
}

// The data is copied at creation (CL_MEM_COPY_HOST_PTR), so `host` may go away at once.
template <typename T> cl::Buffer make_buffer(Runtime& rt, const std::vector<T>& host) {
    if (host.empty()) // a zero-size buffer is invalid in OpenCL: keep one element
        return cl::Buffer(rt.context(), CL_MEM_READ_ONLY, sizeof(T));
    return cl::Buffer(rt.context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                      host.size() * sizeof(T), const_cast<T*>(host.data()));
}

} // namespace

std::vector<float> pack_segments(const PreparedShape& shape) {
    std::vector<float> out;
    out.reserve(shape.segments.size() * 8);
    for (const PreparedSegment& s : shape.segments) {
        std::uint32_t flags = (s.quadratic ? kQuadratic : 0u) | (s.visible ? kVisible : 0u);
        float f;
        std::memcpy(&f, &flags, sizeof f);
        const float v[8] = {float(s.p0.x),
                            float(s.p0.y),
                            float(s.p1.x),
                            float(s.p1.y),
                            float(s.p2.x),
                            float(s.p2.y),
                            f,
                            0.0f};
        out.insert(out.end(), v, v + 8);
    }
    return out;
}

SdfSampler::SdfSampler(Runtime& runtime) : runtime_(&runtime) {
    points_kernel_ = runtime.kernel({"sdf.cl"}, "sdf_points");
    grid_kernel_ = runtime.kernel({"sdf.cl"}, "sdf_grid");
}

DeviceShapes SdfSampler::upload(const std::vector<const PreparedShape*>& shapes) {
    if (shapes.size() >= std::numeric_limits<std::uint32_t>::max())
        throw Error(ErrorKind::InvalidArgument, "too many glyphs in one SDF batch");
    std::vector<float> segs;
    std::vector<std::uint32_t> offsets{0};
    std::vector<std::uint32_t> fill;
    for (const PreparedShape* s : shapes) {
        std::vector<float> packed = pack_segments(*s);
        if ((segs.size() + packed.size()) / 8 >= std::numeric_limits<std::uint32_t>::max())
            throw Error(ErrorKind::InvalidArgument, "too many segments in one SDF batch");
        segs.insert(segs.end(), packed.begin(), packed.end());
        offsets.push_back(static_cast<std::uint32_t>(segs.size() / 8));
        fill.push_back(s->fill == FillRule::EvenOdd ? 1u : 0u);
    }
    DeviceShapes d;
    try {
        d.segments = make_buffer(*runtime_, segs);
        d.offsets = make_buffer(*runtime_, offsets);
        d.fill = make_buffer(*runtime_, fill);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "uploading " + std::to_string(shapes.size()) + " glyph outlines");
    }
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
    out.d.resize(n);
    out.sdf.resize(n);
    out.mask.resize(n);
    if (n == 0) return out;
    std::vector<float> xy(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        xy[2 * i] = static_cast<float>(points[i].x);
        xy[2 * i + 1] = static_cast<float>(points[i].y);
    }
    try {
        cl::Buffer pts = make_buffer(*runtime_, xy);
        cl::Buffer owner = make_buffer(*runtime_, glyph_of_point);
        cl::Buffer bd(runtime_->context(), CL_MEM_WRITE_ONLY, n * sizeof(float));
        cl::Buffer bs(runtime_->context(), CL_MEM_WRITE_ONLY, n * sizeof(float));
        cl::Buffer bm(runtime_->context(), CL_MEM_WRITE_ONLY, n);
        cl::Kernel& k = points_kernel_;
        k.setArg(0, shapes.segments);
        k.setArg(1, shapes.offsets);
        k.setArg(2, shapes.fill);
        k.setArg(3, pts);
        k.setArg(4, owner);
        k.setArg(5, static_cast<cl_uint>(n));
        k.setArg(6, static_cast<float>(spread));
        k.setArg(7, bd);
        k.setArg(8, bs);
        k.setArg(9, bm);
        cl::CommandQueue& q = runtime_->queue();
        q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(round_up(n, kLocal)),
                               cl::NDRange(kLocal));
        q.enqueueReadBuffer(bd, CL_FALSE, 0, n * sizeof(float), out.d.data());
        q.enqueueReadBuffer(bs, CL_FALSE, 0, n * sizeof(float), out.sdf.data());
        q.enqueueReadBuffer(bm, CL_TRUE, 0, n, out.mask.data());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "sampling " + std::to_string(n) + " signed distances (sdf_points)");
    }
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
    std::vector<float> d(n), s(n);
    std::vector<std::uint8_t> m(n);
    try {
        cl::Buffer bd(runtime_->context(), CL_MEM_WRITE_ONLY, n * sizeof(float));
        cl::Buffer bs(runtime_->context(), CL_MEM_WRITE_ONLY, n * sizeof(float));
        cl::Buffer bm(runtime_->context(), CL_MEM_WRITE_ONLY, n);
        cl::Kernel& k = grid_kernel_;
        k.setArg(0, shapes.segments);
        k.setArg(1, shapes.offsets);
        k.setArg(2, shapes.fill);
        k.setArg(3, static_cast<cl_uint>(size));
        k.setArg(4, static_cast<float>(spread));
        k.setArg(5, bd);
        k.setArg(6, bs);
        k.setArg(7, bm);
        cl::CommandQueue& q = runtime_->queue();
        q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(round_up(per, kLocal), shapes.glyphs),
                               cl::NDRange(kLocal, 1));
        q.enqueueReadBuffer(bd, CL_FALSE, 0, n * sizeof(float), d.data());
        q.enqueueReadBuffer(bs, CL_FALSE, 0, n * sizeof(float), s.data());
        q.enqueueReadBuffer(bm, CL_TRUE, 0, n, m.data());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "sampling SDF grids of " + std::to_string(shapes.glyphs) + " glyphs");
    }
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
