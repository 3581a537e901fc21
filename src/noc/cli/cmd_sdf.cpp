// noc sdf: exact SDF textures of glyphs, and optionally their alpha-tested renders and the
// vector (exact coverage) reference.
#include "noc/cli/commands.hpp"
#include "noc/cli/options.hpp"
#include "noc/cli/profiled_runtime.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pipeline/exact_sdf.hpp"
#include "noc/runtime/atomic_file.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace noc::cli {

namespace {

struct SdfArgs {
    std::vector<std::string> fonts;
    std::string chars, out, device;
    int size = kDefaultTextureSize, render = 0, face = 0;
};

int run_sdf(const SdfArgs& a) {
    const int size = a.size, render = a.render, face = a.face;
    std::vector<char32_t> chars = parse_char_set(a.chars);
    if (chars.empty()) fail("--chars is empty");
    const std::string& out_dir = a.out;

    // Load every font and glyph before any output, so bad input fails before writing.
    struct FontJob {
        std::string stem;
        std::vector<PreparedGlyph> glyphs;
    };
    std::vector<FontJob> jobs;
    for (const std::string& path : a.fonts) {
        FontFace font(path, face);
        for (const FontJob& other : jobs)
            if (other.stem == font.stem())
                fail("two fonts named " + font.stem() +
                     " would write the same folder; give them different file names");
        FontJob job{font.stem(), {}};
        for (char32_t c : chars)
            job.glyphs.push_back(prepare_glyph(font, c, size));
        jobs.push_back(std::move(job));
    }

    for (const FontJob& job : jobs)
        check_output_folder((std::filesystem::path(out_dir) / job.stem).string());

    // The work, said before it starts.
    std::printf(
        "sdf: %zu font%s x %zu glyphs, %dx%d textures%s\n", jobs.size(),
        jobs.size() == 1 ? "" : "s", chars.size(), size, size,
        render > 0
            ? (", renders of " + std::to_string(render) + "x" + std::to_string(render)).c_str()
            : "");
    std::fflush(stdout);
    ProfiledRuntime rt(a.device);
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());

    for (const FontJob& job : jobs) {
        auto t0 = std::chrono::steady_clock::now();
        const std::vector<float> sdf = exact_sdf(rt, job.glyphs, size);
        const std::size_t texels = std::size_t(size) * size;
        std::filesystem::path dir = std::filesystem::path(out_dir) / job.stem;
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec)
            throw Error(ErrorKind::Io, dir.string() + ": cannot create directory: " + ec.message());
        for (std::size_t i = 0; i < job.glyphs.size(); ++i) {
            const PreparedGlyph& g = job.glyphs[i];
            std::string base = (dir / codepoint_label(g.outline.codepoint)).string();
            const std::vector<float> tex(sdf.begin() + std::ptrdiff_t(i * texels),
                                         sdf.begin() + std::ptrdiff_t((i + 1) * texels));
            write_png(base + ".png", tex.data(), size, size, 1, PngDepth::Bits16);
            write_exr(base + ".exr", tex.data(), size, size, 1);
            if (render > 0) {
                std::vector<float> img = alpha_tested_render(rt, tex, size, render, render);
                write_png(base + ".render.png", img.data(), render, render, 1, PngDepth::Bits16);
                std::vector<float> vec = coverage_reference(g.shape, size, render, render);
                write_png(base + ".vector.png", vec.data(), render, render, 1, PngDepth::Bits16);
            }
        }
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%s: %zu glyphs -> %s (%.2f s)\n", job.stem.c_str(), job.glyphs.size(),
                    dir.string().c_str(), s);
    }
    return 0;
}

} // namespace

Command sdf_command() {
    return {
        "sdf", "exact SDF textures (and renders) of glyphs",
        "Writes per glyph DIR/<font stem>/U+XXXX.png (16-bit normalised SDF, top row first) and\n"
        ".exr; with --render also .render.png (alpha-tested) and .vector.png (exact coverage).\n",
        [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<SdfArgs>();
            app.add_option("FONT", a->fonts, "font files")->required();
            add_out(app, a->out, "DIR", "the folder to write into (made if missing)");
            add_text(app, "--chars", a->chars,
                     "characters: UTF-8 and ranges such as A-Z (a hyphen at either end is "
                     "literal)",
                     "CHARS")
                ->required();
            add_int(app, "--size", a->size, 16, 1024, "texture size in texels");
            add_int(app, "--render", a->render, 0, 8192,
                    "also an alpha-tested render and the vector reference, N x N (0: none)");
            add_face(app, a->face);
            add_device(app, a->device);
            add_profile(app);
            return [a] { return run_sdf(*a); };
        }};
}

} // namespace noc::cli
