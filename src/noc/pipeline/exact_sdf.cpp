#include "noc/pipeline/exact_sdf.hpp"

#include "noc/font/glyph_ranges.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <string>

namespace noc {

namespace {

// Bounds on what one call computes and returns, checked before any work.
void check_request(std::size_t glyphs, int size) {
    if (size < kMinExactSdfSize || size > kMaxExactSdfSize)
        throw Error(ErrorKind::InvalidArgument,
                    "exact SDF size " + std::to_string(size) + " is outside " +
                        std::to_string(kMinExactSdfSize) + ".." + std::to_string(kMaxExactSdfSize));
    if (glyphs == 0) throw Error(ErrorKind::InvalidArgument, "exact SDF: no characters");
    if (glyphs > kMaxBakeGlyphs ||
        double(glyphs) * size * size * sizeof(float) > double(kMaxExactSdfBytes))
        throw Error(ErrorKind::InvalidArgument,
                    "exact SDF: " + std::to_string(glyphs) + " characters at size " +
                        std::to_string(size) + " exceed " + std::to_string(kMaxBakeGlyphs) +
                        " glyphs or " + std::to_string(kMaxExactSdfBytes >> 20) + " MiB");
}

} // namespace

std::vector<float> exact_sdf(Runtime& runtime, const FontFace& font,
                             const std::vector<char32_t>& chars, int size) {
    check_request(chars.size(), size);
    std::vector<PreparedGlyph> glyphs;
    glyphs.reserve(chars.size());
    for (char32_t c : chars)
        glyphs.push_back(prepare_glyph(font, c, size));
    return exact_sdf(runtime, glyphs, size);
}

std::vector<float> exact_sdf(Runtime& runtime, const std::vector<PreparedGlyph>& glyphs, int size) {
    check_request(glyphs.size(), size);
    std::vector<const PreparedShape*> shapes;
    for (const PreparedGlyph& g : glyphs)
        shapes.push_back(&g.shape);
    SdfSampler sampler(runtime);
    const std::vector<SdfGrid> grids = sampler.sample_grids(sampler.upload(shapes), size);
    std::vector<float> out;
    out.reserve(glyphs.size() * std::size_t(size) * size);
    for (const SdfGrid& g : grids)
        out.insert(out.end(), g.sdf.begin(), g.sdf.end());
    return out;
}

std::vector<float> alpha_tested_render(Runtime& runtime, const std::vector<float>& sdf, int size,
                                       int width, int height) {
    return RenderPath(runtime).render(sdf, size, width, height);
}

} // namespace noc
