#include "noc/inference/batch_fused_inference.hpp"

#include "noc/model/model_program.hpp"
#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch_params.hpp"
#include "noc/sdf/texel_grid.hpp"

#include <algorithm>
#include <chrono>

namespace noc {

BfiOptions default_bfi_options(const DeviceInfo& d) {
    const LaunchParams& p = launch_params(d);
    BfiOptions o;
    o.stage_local = p.bfi_stage_local;
    o.local_size = p.bfi_local;
    return o;
}

BatchFusedInference::BatchFusedInference(Runtime& rt, const ModelConfig& config,
                                         PoolBackend backend, const BfiOptions& options)
    : runtime_(&rt), backend_(backend), options_(options),
      mask_local_(launch_params(rt.info()).mask_local) {
    if (options.local_size < 1 || options.local_size > rt.info().max_work_group)
        throw Error(ErrorKind::InvalidArgument, "BFI: work-group size out of the device's range");
    std::string opts = model_build_options(config) +
                       " -DNOC_POOL_IMAGE=" + (backend == PoolBackend::Image ? "1" : "0") +
                       " -DNOC_STAGE_LOCAL=" + (options.stage_local ? "1" : "0");
    cl::Program prog = build_program(
        rt, {"model/vector_sum.cl", "model/model.cl", "inference/batch_fused_inference.cl"}, opts);
    mask_texels_ = Kernel(rt, prog, "bfi_mask_texels");
    infer_ = Kernel(rt, prog, "bfi_infer");
}

BfiPlan BatchFusedInference::plan(const CacheBuffer& cache, const std::vector<std::uint8_t>& masks,
                                  int size, const std::vector<PoolSlot>& slots) const {
    const std::uint32_t N = cache.models();
    const std::size_t n = static_cast<std::size_t>(size) * size;
    if (size < 1 || size > 4096 || masks.size() != n * N || slots.size() != N)
        throw Error(ErrorKind::InvalidArgument, "BFI plan: masks or slots do not match the models");
    BfiPlan p;
    p.size = size;
    p.models = N;
    p.total_texels = std::uint64_t(n) * N;
    std::vector<cl_uint4> entries;
    std::vector<cl_uint> band;
    std::vector<cl_uint2> masked;
    const std::size_t L = options_.stage_local ? options_.local_size : 1;
    for (std::uint32_t m = 0; m < N; ++m) {
        std::size_t g = cache.group_of(m);
        std::uint32_t local = m - cache.groups()[g].first_model;
        BfiPlan::Launch one;
        one.group = g;
        one.page = slots[m].page;
        one.first_entry = static_cast<std::uint32_t>(entries.size());
        one.first_masked = static_cast<std::uint32_t>(masked.size());
        one.masked = 1;
        masked.push_back({{m, slots[m].slot}});
        std::size_t first_band = band.size();
        for (std::size_t i = 0; i < n; ++i)
            if (options_.infer_all || masks[m * n + i] == mask_byte(MaskState::Band))
                band.push_back(static_cast<cl_uint>(i));
        std::size_t count = band.size() - first_band;
        for (std::size_t k = 0; k < count; k += NOC_TILE)
            entries.push_back({{local, static_cast<cl_uint>(first_band + k),
                                static_cast<cl_uint>(std::min<std::size_t>(NOC_TILE, count - k)),
                                slots[m].slot}});
        // Pad so a work-group never spans two models (local staging reads one model).
        while ((entries.size() - one.first_entry) % L)
            entries.push_back({{local, 0, 0, 0}});
        one.entries = static_cast<std::uint32_t>(entries.size()) - one.first_entry;
        p.band_texels += count;
        p.serial.push_back(one);
        // Consecutive models of one group and page share one fused launch.
        if (!p.fused.empty() && p.fused.back().group == g && p.fused.back().page == one.page) {
            p.fused.back().entries += one.entries;
            p.fused.back().masked += 1;
        } else {
            p.fused.push_back(one);
        }
    }
    std::string what = "the BFI work lists of " + std::to_string(N) + " models";
    p.entries = upload(*runtime_, entries, what);
    p.band = upload(*runtime_, band, what);
    p.masked_models = upload(*runtime_, masked, what);
    p.masks = upload(*runtime_, masks, what);
    return p;
}

BfiStats BatchFusedInference::run(const BfiPlan& p, const CacheBuffer& cache, TexturePool& pool,
                                  bool serial) {
    if (pool.size() != p.size || pool.backend() != backend_)
        throw Error(ErrorKind::InvalidArgument,
                    "BFI: the pool's size or backend differs from the plan");
    BfiStats st;
    auto t0 = std::chrono::steady_clock::now();
    const std::size_t L = options_.local_size;
    const std::size_t n = std::size_t(p.size) * p.size;
    for (const BfiPlan::Launch& l : serial ? p.serial : p.fused) {
        const CacheGroup& g = cache.groups()[l.group];
        auto launch = [&](const auto& page) {
            mask_texels_.launch(cl::NDRange(round_up(n, mask_local_), l.masked),
                                cl::NDRange(mask_local_, 1), p.masked_models,
                                static_cast<cl_uint>(l.first_masked), p.masks,
                                static_cast<cl_uint>(p.size), page);
            if (l.entries > 0)
                infer_.launch(cl::NDRange(round_up(l.entries, L)), cl::NDRange(L), g.params,
                              g.directory, p.entries, static_cast<cl_uint>(l.first_entry),
                              static_cast<cl_uint>(l.entries), p.band, static_cast<cl_uint>(p.size),
                              page);
        };
        if (backend_ == PoolBackend::Image)
            launch(pool.image_page(l.page));
        else
            launch(pool.buffer_page(l.page));
        st.launches += 1;
    }
    finish(*runtime_, serial ? "serial inference" : "batch-fused inference");
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return st;
}

} // namespace noc
