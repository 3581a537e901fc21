// make_test_pack FONT CHARS TEXTURE_SIZE OUT.nocpack: a valid pack for the end-to-end tests
// (tests/cli/cli_hardening.cmake) at any texture size, without training: the glyph table of
// FONT (glyph index, the fit at TEXTURE_SIZE with a margin of 4 texels, advance and metrics),
// the masks of the exact SDF grid at TEXTURE_SIZE, and seeded random models.
#include "support/random_model.hpp"
#include "support/test_helpers.hpp"

#include "noc/font/char_set.hpp"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr double kMargin = 4.0;

int parse_size(const std::string& s) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < 1 || v > 4096)
        throw noc::Error(noc::ErrorKind::InvalidArgument,
                         "texture size '" + s + "' is not a whole number in 1..4096");
    return static_cast<int>(v);
}

noc::NocPack make_pack(const std::string& font_path, const std::string& chars, int size) {
    noc::FontFace font(font_path);
    const std::vector<char32_t> codepoints = noc::parse_char_set(chars);
    if (codepoints.empty())
        throw noc::Error(noc::ErrorKind::InvalidArgument, "no characters in '" + chars + "'");
    std::vector<noc::PreparedGlyph> glyphs;
    for (char32_t c : codepoints)
        glyphs.push_back(noc::prepare_glyph(font, c, size, kMargin));

    noc::NocPack p;
    p.font_name = font.stem();
    p.font_family = font.family();
    p.units_per_em = font.units_per_em();
    p.texture_size = static_cast<std::uint32_t>(size);
    p.margin = kMargin;
    p.spread = noc::kDefaultSpread;
    p.notes = {{"made_by", "make_test_pack (random models)"}};

    const std::uint32_t n = static_cast<std::uint32_t>(glyphs.size());
    noc::CacheBufferLayout layout(p.config, n);
    p.params.assign(layout.total_floats(), 0.0f);
    for (std::uint32_t g = 0; g < n; ++g)
        layout.scatter_model(g, noc::test::random_model(p.config, 1000 + g), p.params);

    noc::SdfSampler sampler(noc::test::runtime());
    const std::vector<noc::SdfGrid> grids =
        sampler.sample_grids(sampler.upload(noc::test::shapes_of(glyphs)), size, p.spread);
    for (std::uint32_t g = 0; g < n; ++g) {
        p.glyphs.push_back(noc::pack_glyph(glyphs[g]));
        p.masks.insert(p.masks.end(), grids[g].mask.begin(), grids[g].mask.end());
    }
    return p;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::cerr << "usage: make_test_pack FONT CHARS TEXTURE_SIZE OUT.nocpack\n";
        return 1;
    }
    try {
        const noc::NocPack pack = make_pack(argv[1], argv[2], parse_size(argv[3]));
        noc::write_nocpack(argv[4], pack);
        std::cout << "wrote " << argv[4] << ": " << pack.glyphs.size() << " glyphs, "
                  << pack.texture_size << "x" << pack.texture_size << " texels\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "make_test_pack: " << e.what() << "\n";
        return 1;
    }
}
