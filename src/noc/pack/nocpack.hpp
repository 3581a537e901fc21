#pragma once
// The .nocpack file: one baked font. See nocpack.cpp for the byte layout.
#include "noc/export/noc_pack_export.h"
#include "noc/model/model_config.hpp"
#include "noc/model/training_settings.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace noc {

// A pack glyph baked by glyph index alone (a ligature, a contextual form) has no code point.
constexpr std::uint32_t kNoCodepoint = 0xFFFFFFFF;

// The most notes a pack holds (NocPack::notes), written or read.
constexpr std::uint32_t kMaxPackNotes = 256;

struct NOC_PACK_EXPORT PackGlyph {
    std::uint32_t codepoint = 0; // kNoCodepoint for none
    std::uint32_t glyph_index = 0;
    // Glyph fit: texel = scale * font_units + offset (texel units of the S×S grid, y up).
    double fit_scale = 1, fit_offset_x = 0, fit_offset_y = 0;
    // Metrics in font units.
    double advance = 0, bearing_x = 0, bearing_y = 0, width = 0, height = 0;
};

// Which font the pack was baked from (format version 3 on): enough to find and verify it, and
// its line metrics for layout. Font units throughout.
struct NOC_PACK_EXPORT PackFontIdentity {
    std::string style;           // FreeType style name, e.g. "Regular"
    std::string postscript_name; // empty when the font has none
    std::uint32_t face_index = 0;
    double ascender = 0, descender = 0, line_gap = 0, line_height = 0;
    double underline_position = 0, underline_thickness = 0;
    std::uint64_t file_size = 0;              // bytes of the whole font file
    std::array<std::uint8_t, 32> sha256 = {}; // SHA-256 of the whole font file
};

// How a pack stores its parameters (format version 4 on; older files are fp32, uncompressed):
// as fp32 or rounded to fp16 (half the bytes; pack/half_float.hpp), and optionally
// zlib-compressed. The models are inferred in fp32 either way. A pack read keeps its storage, so
// a command that rewrites it stores it the same way.
enum class ParamPrecision { Fp32, Fp16 };
struct NOC_PACK_EXPORT ParamStorage {
    ParamPrecision precision = ParamPrecision::Fp32;
    bool compressed = false;
    bool operator==(const ParamStorage& o) const {
        return precision == o.precision && compressed == o.compressed;
    }
};
NOC_PACK_EXPORT const char* param_precision_name(ParamPrecision p); // "fp32", "fp16"
// "fp32", "fp16", "fp32+zlib", "fp16+zlib": how noc's commands name a storage.
NOC_PACK_EXPORT std::string param_storage_name(const ParamStorage& s);
// Parses "fp32" / "fp16"; throws InvalidArgument.
NOC_PACK_EXPORT ParamPrecision parse_param_precision(const std::string& name);

struct NOC_PACK_EXPORT NocPack {
    ModelConfig config;
    std::string font_name;   // file stem, e.g. "Arimo-Regular"
    std::string font_family; // FreeType family name
    double units_per_em = 0;
    std::uint32_t texture_size = 64; // S
    double margin = 4.0;             // texels
    double spread = 4.0;             // r, texels
    // How the models were trained, as numbers (format version 2 on; false for version 1).
    bool has_training = false;
    TrainSettings training;
    // Free-form notes (device, training time, ...), kept for `noc info`; at most kMaxPackNotes.
    std::vector<std::pair<std::string, std::string>> notes;
    // The font's identity (format version 3 on; false for older files and packs made without
    // a font file), and the font file itself when embedded (empty otherwise): exactly
    // font.file_size bytes whose SHA-256 is font.sha256.
    bool has_font_identity = false;
    PackFontIdentity font;
    std::vector<std::uint8_t> font_file;
    std::vector<PackGlyph> glyphs;
    // glyphs.size() masks of S*S bytes (MaskState: 0 exterior, 1 band, 2 interior), top row first.
    std::vector<std::uint8_t> masks;
    // Parameters of all glyphs' models in the cache buffer layout (docs/design.md) with
    // N = glyphs.size(), exactly as they are uploaded to the device.
    std::vector<float> params;
    // How write_nocpack stores `params` (read_nocpack sets it from the file). Writing at fp16
    // rounds each parameter to the nearest half; one beyond ±65504 is refused.
    ParamStorage storage;
};

// Texels of the pack's grid per em for its glyph `glyph` (the glyph's fit scale times the font's
// units per em): what style lengths in em are measured in (GlyphInstance::em_texels); 0 when the
// pack records no units per em.
NOC_PACK_EXPORT double glyph_em_texels(const NocPack& pack, std::size_t glyph);

// The bytes of a pack's parameter section as `storage` writes them (before any compression),
// and read back: the parameters a pack written that way holds (fp16 rounds each one).
NOC_PACK_EXPORT std::vector<float> stored_params(const std::vector<float>& params,
                                                 ParamPrecision precision);

// Writes atomically: a temporary file in the same directory, then a rename. Throws noc::Error.
NOC_PACK_EXPORT void write_nocpack(const std::string& path, const NocPack& pack);
// The same into an output reserved before the work that made the pack.
NOC_PACK_EXPORT void write_nocpack(PendingOutput& out, const NocPack& pack);
// The pack of the first `count` glyphs of `pack` (their records, masks and models; every other
// field as it is) with `extra_notes` after its notes, written like write_nocpack but streamed from
// `pack` without a copy of its models: a long bake's checkpoint costs a few kilobytes of memory.
// `pack.masks` may hold fewer than N glyphs' masks (at least `count`'s).
NOC_PACK_EXPORT void
write_nocpack_prefix(PendingOutput& out, const NocPack& pack, std::uint32_t count,
                     const std::vector<std::pair<std::string, std::string>>& extra_notes);
// Where the writer takes the models from when they are not in `pack.params` (a bake's
// ModelSpill, model_spill.hpp): component `component` of the cache buffer layout, its blocks of
// models [first, first + n) (the component's stride floats each, back to back) into dst.
using ParamReader =
    std::function<void(std::size_t component, std::uint32_t first, std::uint32_t n, float* dst)>;
// The same with the models from `params` (pack.params must be empty): the parameters are checked
// while they stream, and a bad one leaves no file.
NOC_PACK_EXPORT void
write_nocpack_prefix(PendingOutput& out, const NocPack& pack, std::uint32_t count,
                     const std::vector<std::pair<std::string, std::string>>& extra_notes,
                     const ParamReader& params);
// Checks a pack made in memory as the writer would (its fields, masks and parameters: a pack
// that passes can be inferred, and written and read back); throws InvalidArgument naming
// `label` and what is wrong.
NOC_PACK_EXPORT void check_nocpack(const NocPack& pack, const std::string& label);
// Validates everything before use; throws noc::Error (ErrorKind::PackFormat) naming the file
// and what is wrong.
NOC_PACK_EXPORT NocPack read_nocpack(const std::string& path);
// The same checks on a file's bytes already in memory; `name` labels errors.
NOC_PACK_EXPORT NocPack parse_nocpack(const std::uint8_t* data, std::size_t size,
                                      const std::string& name);

} // namespace noc
