#include "noc/batch_fused_inference.hpp"
#include "noc/render_path.hpp"

#include "noc/errors.hpp"
#include "noc/model_kernels.hpp"
#include "noc/model_reference.hpp"
#include "noc/sdf_reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace noc {

BfiOptions default_bfi_options(const DeviceInfo& d) {
    BfiOptions o;
    o.stage_local = d.is_gpu; // PoCL: __local is ordinary memory and barriers spill (POCL-NOTES)
    o.local_size = d.is_gpu ? 64 : 16;
    return o;
}

BatchFusedInference::BatchFusedInference(Runtime& rt, const ModelConfig& config,
                                         PoolBackend backend, const BfiOptions& options)
    : runtime_(&rt), backend_(backend), options_(options) {
    if (options.local_size < 1 || options.local_size > rt.info().max_work_group)
        throw Error(ErrorKind::InvalidArgument, "BFI: work-group size out of the device's range");
    std::string opts = config.to_defines() + " -DNOC_TILE=" + std::to_string(kModelTile) +
                       " -DNOC_POOL_IMAGE=" + (backend == PoolBackend::Image ? "1" : "0") +
                       " -DNOC_STAGE_LOCAL=" + (options.stage_local ? "1" : "0");
    cl::Program prog = rt.program({"noc_model.cl", "batch_fused_inference.cl"}, opts);
    try {
        fill_ = cl::Kernel(prog, "bfi_fill");
        infer_ = cl::Kernel(prog, "bfi_infer");
    } catch (const cl::Error& e) {
        rethrow_cl(e, "creating the BFI kernels");
    }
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
    std::vector<cl_uint2> fills;
    const std::size_t L = options_.stage_local ? options_.local_size : 1;
    for (std::uint32_t m = 0; m < N; ++m) {
        std::size_t g = cache.group_of(m);
        std::uint32_t local = m - cache.groups()[g].first_model;
        BfiPlan::Launch one;
        one.group = g;
        one.page = slots[m].page;
        one.first_entry = static_cast<std::uint32_t>(entries.size());
        one.first_fill = static_cast<std::uint32_t>(fills.size());
        one.fills = 1;
        fills.push_back({{m, slots[m].slot}});
        std::size_t first_band = band.size();
        for (std::size_t i = 0; i < n; ++i)
            if (options_.infer_all ||
                masks[m * n + i] == static_cast<std::uint8_t>(MaskState::Band))
                band.push_back(static_cast<cl_uint>(i));
        std::size_t count = band.size() - first_band;
        for (std::size_t k = 0; k < count; k += kModelTile)
            entries.push_back({{local, static_cast<cl_uint>(first_band + k),
                                static_cast<cl_uint>(std::min<std::size_t>(kModelTile, count - k)),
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
            p.fused.back().fills += 1;
        } else {
            p.fused.push_back(one);
        }
    }
    if (entries.empty()) entries.push_back({{0, 0, 0, 0}});
    if (band.empty()) band.push_back(0);
    if (fills.empty()) fills.push_back({{0, 0}});
    try {
        cl::Context ctx = runtime_->context();
        auto up = [&](auto& v) {
            return cl::Buffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, v.size() * sizeof(v[0]),
                              v.data());
        };
        p.entries = up(entries);
        p.band = up(band);
        p.fill_models = up(fills);
        std::vector<std::uint8_t> m = masks.empty() ? std::vector<std::uint8_t>(1) : masks;
        p.masks = up(m);
    } catch (const cl::Error& e) {
        rethrow_cl(e, "uploading the BFI work lists");
    }
    return p;
}

BfiStats BatchFusedInference::run(const BfiPlan& p, const CacheBuffer& cache, TexturePool& pool,
                                  bool serial) {
    if (pool.size() != p.size || pool.backend() != backend_)
        throw Error(ErrorKind::InvalidArgument,
                    "BFI: the pool's size or backend differs from the plan");
    BfiStats st;
    cl::CommandQueue& q = runtime_->queue();
    auto t0 = std::chrono::steady_clock::now();
    const std::size_t L = options_.local_size;
    try {
        for (const BfiPlan::Launch& l : serial ? p.serial : p.fused) {
            const CacheGroup& g = cache.groups()[l.group];
            auto set_page = [&](cl::Kernel& k, int arg) {
                if (backend_ == PoolBackend::Image)
                    k.setArg(arg, pool.image_page(l.page));
                else
                    k.setArg(arg, pool.buffer_page(l.page));
            };
            fill_.setArg(0, p.fill_models);
            fill_.setArg(1, static_cast<cl_uint>(l.first_fill));
            fill_.setArg(2, p.masks);
            fill_.setArg(3, static_cast<cl_uint>(p.size));
            set_page(fill_, 4);
            std::size_t n = std::size_t(p.size) * p.size;
            q.enqueueNDRangeKernel(fill_, cl::NullRange, cl::NDRange((n + 63) / 64 * 64, l.fills),
                                   cl::NDRange(64, 1));
            if (l.entries > 0) {
                infer_.setArg(0, g.params);
                infer_.setArg(1, g.directory);
                infer_.setArg(2, p.entries);
                infer_.setArg(3, static_cast<cl_uint>(l.first_entry));
                infer_.setArg(4, static_cast<cl_uint>(l.entries));
                infer_.setArg(5, p.band);
                infer_.setArg(6, static_cast<cl_uint>(p.size));
                set_page(infer_, 7);
                q.enqueueNDRangeKernel(infer_, cl::NullRange,
                                       cl::NDRange((l.entries + L - 1) / L * L), cl::NDRange(L));
            }
            st.launches += 1;
        }
        q.finish();
    } catch (const cl::Error& e) {
        rethrow_cl(e, serial ? "serial inference" : "batch-fused inference");
    }
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return st;
}

std::vector<std::uint8_t> resample_masks(const std::vector<std::uint8_t>& masks, int from, int to) {
    std::size_t nf = std::size_t(from) * from, nt = std::size_t(to) * to;
    if (from < 1 || to < 1 || masks.size() % nf)
        throw Error(ErrorKind::InvalidArgument, "resample_masks: sizes do not match");
    std::size_t models = masks.size() / nf;
    std::vector<std::uint8_t> out(models * nt);
    for (std::size_t m = 0; m < models; ++m)
        for (int r = 0; r < to; ++r)
            for (int c = 0; c < to; ++c) {
                int sr = std::min(from - 1, static_cast<int>((r + 0.5) * from / to));
                int sc = std::min(from - 1, static_cast<int>((c + 0.5) * from / to));
                out[m * nt + std::size_t(r) * to + c] = masks[m * nf + std::size_t(sr) * from + sc];
            }
    return out;
}

std::vector<std::uint8_t> refine_masks(const std::vector<float>& textures,
                                       const std::vector<std::uint8_t>& masks, int from, int to,
                                       double near_sdf) {
    std::size_t nf = std::size_t(from) * from, nt = std::size_t(to) * to;
    if (from < 1 || to < 1 || masks.size() % nf || textures.size() != masks.size() ||
        !(near_sdf > 0))
        throw Error(ErrorKind::InvalidArgument, "refine_masks: sizes do not match");
    std::vector<std::uint8_t> out = resample_masks(masks, from, to);
    std::size_t models = masks.size() / nf;
    for (std::size_t m = 0; m < models; ++m) {
        const float* t = textures.data() + m * nf;
        for (int r = 0; r < to; ++r)
            for (int c = 0; c < to; ++c) {
                std::uint8_t& k = out[m * nt + std::size_t(r) * to + c];
                if (k != static_cast<std::uint8_t>(MaskState::Band)) continue;
                // Bilinear at the fine texel's centre, texel-centre convention of the coarse grid.
                double s = bilinear_reference(t, from, (c + 0.5) * from / to - 0.5,
                                              (r + 0.5) * from / to - 0.5);
                if (s >= 0.5 + near_sdf)
                    k = static_cast<std::uint8_t>(MaskState::Interior);
                else if (s <= 0.5 - near_sdf)
                    k = static_cast<std::uint8_t>(MaskState::Exterior);
            }
    }
    return out;
}

std::vector<float> reference_texture(const ModelConfig& config, const std::vector<float>& model,
                                     const std::vector<std::uint8_t>& mask, int size) {
    std::size_t n = std::size_t(size) * size;
    if (mask.size() != n) throw Error(ErrorKind::InvalidArgument, "reference_texture: mask size");
    std::vector<float> out(n);
    for (int r = 0; r < size; ++r)
        for (int c = 0; c < size; ++c) {
            std::size_t i = std::size_t(r) * size + c;
            if (mask[i] != static_cast<std::uint8_t>(MaskState::Band)) {
                out[i] = mask[i] == static_cast<std::uint8_t>(MaskState::Interior) ? 1.0f : 0.0f;
                continue;
            }
            Vec2 p = texel_centre(c, r, size);
            out[i] = static_cast<float>(
                std::clamp(ref_predict(config, model, {p.x / size, p.y / size}), 0.0, 1.0));
        }
    return out;
}

} // namespace noc
