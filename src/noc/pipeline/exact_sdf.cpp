#include "noc/pipeline/exact_sdf.hpp"

#include "noc/font/glyph_ranges.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <string>

namespace noc {

std::vector<float> exact_sdf(Runtime& runtime, const FontFace& font,
                             const std::vector<char32_t>& chars, int size) {
    if (size < kMinExactSdfSize || size > kMaxExactSdfSize)
        throw Error(ErrorKind::InvalidArgument,
                    "exact SDF size " + std::to_string(size) + " is outside " +
                        std::to_string(kMinExactSdfSize) + ".." + std::to_string(kMaxExactSdfSize));
    if (chars.empty()) throw Error(ErrorKind::InvalidArgument, "exact SDF: no characters");
    if (chars.size() > kMaxBakeGlyphs ||
        double(chars.size()) * size * size * sizeof(float) > double(kMaxExactSdfBytes))
        throw Error(ErrorKind::InvalidArgument,
                    "exact SDF: " + std::to_string(chars.size()) + " characters at size " +
                        std::to_string(size) + " exceed " + std::to_string(kMaxBakeGlyphs) +
                        " glyphs or " + std::to_string(kMaxExactSdfBytes >> 20) + " MiB");
    std::vector<PreparedGlyph> glyphs;
    glyphs.reserve(chars.size());
    for (char32_t c : chars)
        glyphs.push_back(prepare_glyph(font, c, size));
    std::vector<const PreparedShape*> shapes;
    for (const PreparedGlyph& g : glyphs)
        shapes.push_back(&g.shape);
    SdfSampler sampler(runtime);
    const std::vector<SdfGrid> grids = sampler.sample_grids(sampler.upload(shapes), size);
    std::vector<float> out;
    out.reserve(chars.size() * std::size_t(size) * size);
    for (const SdfGrid& g : grids)
        out.insert(out.end(), g.sdf.begin(), g.sdf.end());
    return out;
}

} // namespace noc
