#include "support/test_helpers.hpp"

#include "noc/sdf/sdf_sampler.hpp"

#include <filesystem>

namespace noc::test {

Runtime& runtime() {
    static Runtime rt; // default device selection, as users get
    return rt;
}

std::string font_path(const std::string& file) {
    return std::string(NOC_FONT_DIR) + "/" + file;
}

std::string support_path(const std::string& file) {
    return (std::filesystem::path(__FILE__).parent_path() / file).string(); // beside this file
}

const std::vector<std::string>& dataset_fonts() {
    static const std::vector<std::string> fonts = {
        "Arimo-Regular.ttf", "EBGaramond-Regular.ttf", "CarterOne-Regular.ttf",
        "DancingScript-Regular.ttf", "Creepster-Regular.ttf"};
    return fonts;
}

std::vector<char32_t> dataset_chars() {
    std::vector<char32_t> c;
    for (char32_t x = 'A'; x <= 'Z'; ++x)
        c.push_back(x);
    for (char32_t x = 'a'; x <= 'z'; ++x)
        c.push_back(x);
    for (char32_t x = '0'; x <= '9'; ++x)
        c.push_back(x);
    return c;
}

std::vector<PreparedGlyph> prepared_glyphs(const std::string& font_file,
                                           const std::vector<char32_t>& chars) {
    FontFace font(font_path(font_file));
    std::vector<PreparedGlyph> glyphs;
    for (char32_t c : chars)
        glyphs.push_back(prepare_glyph(font, c));
    return glyphs;
}

std::vector<PreparedGlyph> dataset_glyphs(const std::string& font_file) {
    return prepared_glyphs(font_file, dataset_chars());
}

std::vector<const PreparedShape*> shapes_of(const std::vector<PreparedGlyph>& glyphs) {
    std::vector<const PreparedShape*> shapes;
    for (const PreparedGlyph& g : glyphs)
        shapes.push_back(&g.shape);
    return shapes;
}

std::vector<SdfGrid> exact_grids(Runtime& rt, const std::vector<PreparedGlyph>& glyphs, int size) {
    SdfSampler sampler(rt);
    return sampler.sample_grids(sampler.upload(shapes_of(glyphs)), size);
}

cl::Program test_program(const std::vector<std::string>& library_sources,
                         const std::vector<std::string>& test_sources, const std::string& options) {
    KernelSourceSet set = test_kernel_sources();
    std::vector<KernelSource> extra;
    for (const std::string& s : test_sources)
        extra.push_back({s.c_str(), set.find(s)});
    return runtime().program(library_sources, options, extra);
}

} // namespace noc::test
