// The C API over .nocpack files: open, save, describe.
#include "noc/capi/capi_call.hpp"
#include "noc/capi/capi_handles.hpp"

#include <algorithm>

using noc::capi::guarded;
using noc::capi::require;
using noc::capi::string_arg;

extern "C" {

noc_status noc_pack_open(const char* path, noc_pack** out) {
    return guarded("noc_pack_open", [&] {
        require(out, "out");
        *out = nullptr;
        const std::string p = string_arg(path, "path");
        *out = new noc_pack{noc::read_nocpack(p), p};
        return NOC_OK;
    });
}

noc_status noc_pack_save(const noc_pack* pack, const char* path) {
    return guarded("noc_pack_save", [&] {
        require(pack, "pack");
        noc::write_nocpack(string_arg(path, "path"), pack->pack);
        return NOC_OK;
    });
}

void noc_pack_destroy(noc_pack* pack) {
    delete pack;
}

noc_status noc_pack_get_info(const noc_pack* pack, noc_pack_info* info) {
    return guarded("noc_pack_get_info", [&] {
        require(pack, "pack");
        require(info, "info");
        const noc::NocPack& p = pack->pack;
        noc_pack_info i{};
        i.glyph_count = p.glyphs.size();
        i.texture_size = p.texture_size;
        i.units_per_em = p.units_per_em;
        i.spread = p.spread;
        i.font_name = p.font_name.c_str();
        i.font_family = p.font_family.c_str();
        i.embeds_font = p.font_file.empty() ? 0 : 1;
        const noc::ModelConfig& c = p.config;
        i.config = {c.levels,          c.features, c.base_resolution, c.per_level_scale,
                    c.log2_table_size, c.hidden,   c.hidden_layers,   c.total_params()};
        *info = i;
        return NOC_OK;
    });
}

noc_status noc_pack_codepoints(const noc_pack* pack, uint32_t* codepoints, size_t capacity) {
    return guarded("noc_pack_codepoints", [&] {
        require(pack, "pack");
        require(codepoints, "codepoints");
        const std::vector<noc::PackGlyph>& glyphs = pack->pack.glyphs;
        noc::capi::require_capacity(capacity, glyphs.size(), "codepoints (entries)");
        std::transform(glyphs.begin(), glyphs.end(), codepoints,
                       [](const noc::PackGlyph& g) { return g.codepoint; });
        return NOC_OK;
    });
}

} // extern "C"
