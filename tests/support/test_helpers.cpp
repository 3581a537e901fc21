#include "support/test_helpers.hpp"

#include "support/random_model.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/runtime/loop_limit.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace noc::test {

Runtime& runtime() {
    static Runtime rt; // default device selection, as users get
    return rt;
}

std::string missing(Need need) {
    const DeviceInfo& d = runtime().info();
    switch (need) {
    case Need::Images:
        if (!d.image_support) return "the device has no image support";
        if (d.image_max_array_size == 0) return "the device has no image arrays";
        return {};
    case Need::UnlimitedLoops:
        if (std::uint64_t limit = loop_iteration_limit(runtime()))
            return "the device ends a work-item's loops after " + std::to_string(limit) +
                   " iterations (training kernels are refused there)";
        return {};
    }
    return {};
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
    return build_program(runtime(), library_sources, options, extra);
}

NocPack random_glyph_pack(const std::string& font_file, const std::vector<PreparedGlyph>& glyphs,
                          std::uint64_t seed) {
    FontFace font(font_path(font_file));
    std::vector<SdfGrid> grids = exact_grids(runtime(), glyphs, 64);
    NocPack p;
    p.font_name = font.stem();
    p.units_per_em = font.units_per_em();
    CacheBufferLayout layout(p.config, static_cast<std::uint32_t>(glyphs.size()));
    p.params.assign(layout.total_floats(), 0.0f);
    for (std::uint32_t g = 0; g < glyphs.size(); ++g) {
        PackGlyph pg;
        pg.codepoint = glyphs[g].outline.codepoint;
        pg.glyph_index = glyphs[g].outline.glyph_index;
        pg.fit_scale = glyphs[g].fit.scale;
        pg.fit_offset_x = glyphs[g].fit.offset.x;
        pg.fit_offset_y = glyphs[g].fit.offset.y;
        pg.advance = glyphs[g].outline.metrics.advance;
        p.glyphs.push_back(pg);
        p.masks.insert(p.masks.end(), grids[g].mask.begin(), grids[g].mask.end());
        layout.scatter_model(g, random_model(p.config, seed + g, 0.2), p.params);
    }
    return p;
}

NocPack quick_bake(const std::string& font_file, const std::vector<char32_t>& chars,
                   std::uint64_t seed) {
    BakeOptions o;
    o.training.iterations = 400;
    o.training.batch = 4096;
    o.training.seed = seed;
    o.measure_accuracy = false;
    FontFace font(font_path(font_file));
    return bake(runtime(), font, chars, o).pack;
}

std::string file_contents(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::filesystem::path scratch_dir(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() /
                       ("noc-tests-" + std::to_string(static_cast<long>(getpid()))) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

} // namespace noc::test
