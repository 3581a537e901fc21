#include "noc/cli/info_json.hpp"

#include "noc/eval/json_writer.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/font_face.hpp"
#include "noc/font/sha256.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/version.hpp"

#include <algorithm>
#include <fstream>

namespace noc::cli {

namespace {

// The header's format version (bytes 8..11, little-endian); read_nocpack has checked it.
long long format_version(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char h[12] = {};
    in.read(reinterpret_cast<char*>(h), sizeof h);
    return h[8] | (h[9] << 8) | (h[10] << 16) | (static_cast<long long>(h[11]) << 24);
}

long long n(std::uint64_t v) {
    return static_cast<long long>(v);
}

} // namespace

std::string pack_info_json(const std::string& path, const NocPack& p) {
    CacheBufferLayout layout(p.config, static_cast<std::uint32_t>(p.glyphs.size()));
    JsonWriter j;
    j.begin_object();
    j.key("noc_version").value(kVersion);
    j.key("file").value(path);
    j.key("format_version").value(format_version(path));
    j.key("glyph_count").value(n(p.glyphs.size()));
    std::string chars;
    for (const PackGlyph& g : p.glyphs)
        if (g.codepoint != kNoCodepoint) chars += encode_utf8(g.codepoint);
    j.key("chars").value(chars);
    j.key("texture_size").value(n(p.texture_size));
    j.key("margin").value(p.margin);
    j.key("spread").value(p.spread);

    j.key("font").begin_object();
    j.key("name").value(p.font_name);
    j.key("family").value(p.font_family);
    j.key("units_per_em").value(p.units_per_em);
    if (p.has_font_identity) {
        const PackFontIdentity& f = p.font;
        Sha256 digest;
        std::copy(f.sha256.begin(), f.sha256.end(), digest.begin());
        j.key("style").value(f.style);
        j.key("postscript_name").value(f.postscript_name);
        j.key("face_index").value(n(f.face_index));
        j.key("ascender").value(f.ascender);
        j.key("descender").value(f.descender);
        j.key("line_gap").value(f.line_gap);
        j.key("line_height").value(f.line_height);
        j.key("underline_position").value(f.underline_position);
        j.key("underline_thickness").value(f.underline_thickness);
        j.key("file_bytes").value(n(f.file_size));
        j.key("sha256").value(sha256_hex(digest));
        j.key("embedded_bytes").value(n(p.font_file.size())); // 0: not embedded
    }
    j.end_object();

    const ModelConfig& m = p.config;
    j.key("model").begin_object();
    j.key("levels").value(n(m.levels));
    j.key("features").value(n(m.features));
    j.key("base_resolution").value(n(m.base_resolution));
    j.key("per_level_scale").value(m.per_level_scale);
    j.key("log2_table_size").value(n(m.log2_table_size));
    j.key("hidden").value(n(m.hidden));
    j.key("hidden_layers").value(n(m.hidden_layers));
    j.key("description").value(m.describe());
    j.end_object();
    j.key("cache_buffer").begin_object();
    j.key("components").value(n(layout.components().size()));
    j.key("bytes").value(n(layout.total_bytes()));
    j.end_object();
    j.key("parameter_storage").begin_object();
    j.key("precision").value(param_precision_name(p.storage.precision));
    j.key("compressed").value(p.storage.compressed);
    j.end_object();

    if (p.has_training) {
        const TrainSettings& t = p.training;
        j.key("training").begin_object();
        j.key("iterations").value(n(t.iterations));
        j.key("batch").value(n(t.batch));
        j.key("seed").value(n(t.seed));
        j.key("lr").value(t.lr);
        j.key("lr_decay").value(t.lr_decay);
        j.key("decay_every").value(n(t.decay_every));
        j.key("adam").begin_array().value(t.adam.beta1).value(t.adam.beta2).value(t.adam.eps);
        j.end_array();
        j.key("huber_beta").value(t.huber_beta);
        j.key("mix_percent").begin_array();
        j.value(100 * t.frac_centres).value(100 * t.frac_near);
        j.value(100 * (1 - t.frac_centres - t.frac_near)).end_array();
        j.key("near_samples").value(n(t.samples.near));
        j.key("band_samples").value(n(t.samples.band));
        j.key("near_offset").value(t.samples.near_offset);
        j.end_object();
    }
    j.key("notes").begin_object();
    for (const auto& kv : p.notes)
        j.key(kv.first).value(kv.second);
    j.end_object();

    j.key("glyphs").begin_array();
    for (const PackGlyph& g : p.glyphs) {
        j.begin_object();
        // A glyph baked by index alone (a ligature) has no code point: the key is absent.
        if (g.codepoint != kNoCodepoint) {
            j.key("codepoint").value(n(g.codepoint));
            j.key("char").value(encode_utf8(g.codepoint));
        }
        j.key("glyph_index").value(n(g.glyph_index));
        j.key("advance").value(g.advance);
        j.key("bearing").begin_array().value(g.bearing_x).value(g.bearing_y).end_array();
        j.key("size").begin_array().value(g.width).value(g.height).end_array();
        j.key("fit_scale").value(g.fit_scale);
        j.key("fit_offset").begin_array().value(g.fit_offset_x).value(g.fit_offset_y).end_array();
        j.end_object();
    }
    j.end_array();
    j.end_object();
    return j.str() + "\n";
}

} // namespace noc::cli
