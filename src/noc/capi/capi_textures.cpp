// The C API's textures: a pack's models inferred (noc::infer) and a font's exact SDF.
#include "noc/capi/capi_call.hpp"
#include "noc/capi/capi_handles.hpp"
#include "noc/font/char_set.hpp"
#include "noc/pipeline/exact_sdf.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

namespace {

std::size_t texel_count(const noc::NocPack& pack, int size) {
    noc::check_infer_size(pack, size); // the bounds noc infer --size has
    const std::size_t s = size > 0 ? std::size_t(size) : pack.texture_size;
    return pack.glyphs.size() * s * s;
}

// malloc'd (freed by noc_free) so that C callers own plain memory.
float* copy_out(const std::vector<float>& texels) {
    float* p = static_cast<float*>(std::malloc(std::max<std::size_t>(1, texels.size()) * 4));
    if (!p) throw std::bad_alloc();
    std::copy(texels.begin(), texels.end(), p);
    return p;
}

} // namespace

extern "C" {

noc_status noc_infer_texel_count(const noc_pack* pack, int size, size_t* texels) {
    return noc::capi::guarded("noc_infer_texel_count", [&] {
        noc::capi::require(pack, "pack");
        noc::capi::require(texels, "texels");
        *texels = texel_count(pack->pack, size);
        return NOC_OK;
    });
}

noc_status noc_infer(noc_context* context, const noc_pack* pack, int size, float* texels,
                     size_t capacity) {
    return noc::capi::guarded("noc_infer", [&] {
        noc::capi::require(context, "context");
        noc::capi::require(pack, "pack");
        noc::capi::require(texels, "texels");
        noc::capi::require_capacity(capacity, texel_count(pack->pack, size), "texels (floats)");
        const noc::InferredTextures t = noc::infer(context->runtime, pack->pack, size);
        std::copy(t.texels.begin(), t.texels.end(), texels);
        return NOC_OK;
    });
}

noc_status noc_infer_alloc(noc_context* context, const noc_pack* pack, int size, float** texels,
                           size_t* count) {
    return noc::capi::guarded("noc_infer_alloc", [&] {
        noc::capi::require(texels, "texels");
        *texels = nullptr;
        noc::capi::require(count, "count");
        *count = 0;
        noc::capi::require(context, "context");
        noc::capi::require(pack, "pack");
        const noc::InferredTextures t = noc::infer(context->runtime, pack->pack, size);
        *texels = copy_out(t.texels);
        *count = t.texels.size();
        return NOC_OK;
    });
}

noc_status noc_exact_sdf_alloc(noc_context* context, const char* font_path, int face_index,
                               const char* chars, int size, float** texels, size_t* glyphs) {
    return noc::capi::guarded("noc_exact_sdf_alloc", [&] {
        noc::capi::require(texels, "texels");
        *texels = nullptr;
        noc::capi::require(glyphs, "glyphs");
        *glyphs = 0;
        noc::capi::require(context, "context");
        const std::string path = noc::capi::string_arg(font_path, "font_path");
        const std::vector<char32_t> codepoints =
            noc::parse_char_set(noc::capi::string_arg(chars, "chars"));
        if (face_index < 0 || face_index > 65535)
            throw noc::Error(noc::ErrorKind::InvalidArgument, "face index outside 0..65535");
        const noc::FontFace font(path, face_index);
        const std::vector<float> t = noc::exact_sdf(context->runtime, font, codepoints, size);
        *texels = copy_out(t);
        *glyphs = codepoints.size();
        return NOC_OK;
    });
}

} // extern "C"
