#include "noc/model_kernels.hpp"

#include "noc/errors.hpp"

#include <string>

namespace noc {

cl::Program model_program(Runtime& runtime, const ModelConfig& config) {
    std::string options = config.to_defines() + " -DNOC_TILE=" + std::to_string(kModelTile) +
                          " -DNOC_CHUNKS=" + std::to_string(kTrainChunks);
    return runtime.program({"noc_model.cl", "noc_train.cl", "noc_infer.cl", "noc_model_tests.cl"},
                           options);
}

std::vector<float> infer_textures(Runtime& rt, const CacheBufferLayout& layout,
                                  const std::vector<float>& params,
                                  const std::vector<std::uint8_t>& masks, int size) {
    std::size_t n = static_cast<std::size_t>(size) * size;
    std::uint32_t glyphs = layout.models();
    if (size < 1 || size > 4096 || params.size() != layout.total_floats() ||
        masks.size() != n * glyphs)
        throw Error(ErrorKind::InvalidArgument, "infer_textures: sizes do not match the layout");
    std::vector<float> out(n * glyphs);
    if (glyphs == 0) return out;
    std::vector<std::uint32_t> dir = layout.directory();
    try {
        cl::Kernel k(model_program(rt, layout.config()), "infer_textures");
        cl::Context ctx = rt.context();
        cl::Buffer bp(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, params.size() * 4,
                      const_cast<float*>(params.data()));
        cl::Buffer bd(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, dir.size() * 4, dir.data());
        cl::Buffer bm(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, masks.size(),
                      const_cast<std::uint8_t*>(masks.data()));
        cl::Buffer bo(ctx, CL_MEM_WRITE_ONLY, out.size() * 4);
        k.setArg(0, bp);
        k.setArg(1, bd);
        k.setArg(2, bm);
        k.setArg(3, static_cast<cl_uint>(size));
        k.setArg(4, bo);
        std::size_t tiles = (n + kModelTile - 1) / kModelTile;
        rt.queue().enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(tiles, glyphs),
                                        cl::NDRange(1, 1));
        rt.queue().enqueueReadBuffer(bo, CL_TRUE, 0, out.size() * 4, out.data());
    } catch (const cl::Error& e) {
        rethrow_cl(e, "inferring " + std::to_string(glyphs) + " textures (infer_textures)");
    }
    return out;
}

} // namespace noc
