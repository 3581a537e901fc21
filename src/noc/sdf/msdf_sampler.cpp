#include "noc/sdf/msdf_sampler.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"

#include <limits>

namespace noc {

MsdfSampler::MsdfSampler(Runtime& runtime)
    : runtime_(&runtime), local_(launch_params(runtime.info()).sdf_local), sdf_(runtime) {
    cl::Program program = build_program(runtime, {"sdf/sdf.cl", "sdf/msdf.cl"});
    kernel_ = Kernel(runtime, program, "msdf_points");
}

DeviceColouredShapes MsdfSampler::upload(const std::vector<const PreparedShape*>& shapes,
                                         const std::vector<std::vector<std::uint32_t>>& channels) {
    if (channels.size() != shapes.size())
        throw Error(ErrorKind::InvalidArgument, "msdf upload: one channel list per shape");
    std::vector<std::uint32_t> flat;
    for (std::size_t g = 0; g < shapes.size(); ++g) {
        if (channels[g].size() != shapes[g]->segments.size())
            throw Error(ErrorKind::InvalidArgument, "msdf upload: one channel word per segment");
        flat.insert(flat.end(), channels[g].begin(), channels[g].end());
    }
    DeviceColouredShapes d;
    d.shapes = sdf_.upload(shapes);
    if (flat.empty()) flat.push_back(0); // no empty buffers
    d.channels = noc::upload(*runtime_, flat, std::to_string(shapes.size()) + " edge colourings");
    return d;
}

std::vector<std::array<float, 4>>
MsdfSampler::sample_points(const DeviceColouredShapes& shapes, const std::vector<Vec2>& points,
                           const std::vector<std::uint32_t>& glyph_of_point) {
    if (points.size() != glyph_of_point.size())
        throw Error(ErrorKind::InvalidArgument, "msdf sample_points: one glyph index per point");
    if (points.size() >= std::numeric_limits<std::uint32_t>::max())
        throw Error(ErrorKind::InvalidArgument, "msdf sample_points: too many points");
    for (std::uint32_t g : glyph_of_point)
        if (g >= shapes.shapes.glyphs)
            throw Error(ErrorKind::InvalidArgument,
                        "msdf sample_points: glyph index " + std::to_string(g) + " out of range");
    const std::size_t n = points.size();
    std::vector<std::array<float, 4>> out(n);
    if (n == 0) return out;
    std::vector<float> xy(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        xy[2 * i] = static_cast<float>(points[i].x);
        xy[2 * i + 1] = static_cast<float>(points[i].y);
    }
    Runtime& rt = *runtime_;
    const std::string what = std::to_string(n) + " multi-channel distances (msdf_points)";
    cl::Buffer pts = noc::upload(rt, xy, what), owner = noc::upload(rt, glyph_of_point, what);
    cl::Buffer result = device_buffer(rt, 4 * n * sizeof(float), what, Access::WriteOnly);
    kernel_.launch(cl::NDRange(round_up(n, local_)), cl::NDRange(local_), shapes.shapes.segments,
                   shapes.shapes.offsets, shapes.shapes.fill_rules, shapes.channels, pts, owner,
                   static_cast<cl_uint>(n), result);
    std::vector<float> flat = download<float>(rt, result, 4 * n, what);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 4; ++k)
            out[i][k] = flat[4 * i + k];
    return out;
}

} // namespace noc
