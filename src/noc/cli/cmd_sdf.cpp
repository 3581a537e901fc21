// noc sdf: exact SDF textures of glyphs, and optionally their alpha-tested renders and the
// vector (exact coverage) reference.
#include "noc/cli/args.hpp"
#include "noc/cli/commands.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/font/char_set.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/image/image_io.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace noc::cli {

int cmd_sdf(int argc, char** argv) {
    Args args(argc, argv, 2, {"--chars", "--out", "--size", "--render", "--face", "--device"}, {});
    if (args.positional().empty()) Args::fail("noc sdf: give at least one FONT file");
    if (!args.has("--chars")) Args::fail("noc sdf: --chars is required (e.g. --chars A-Z)");
    if (!args.has("--out")) Args::fail("noc sdf: --out DIR is required");
    int size = static_cast<int>(args.get_int("--size", kDefaultTextureSize, 16, 1024));
    int render = static_cast<int>(args.get_int("--render", 0, 0, 8192));
    int face = static_cast<int>(args.get_int("--face", 0, 0, 65535));
    std::vector<char32_t> chars = parse_char_set(args.get("--chars"));
    if (chars.empty()) Args::fail("noc sdf: --chars is empty");
    std::string out_dir = args.get("--out");

    // Load every font and glyph before any output, so bad input fails before writing.
    struct FontJob {
        std::string stem;
        std::vector<PreparedGlyph> glyphs;
    };
    std::vector<FontJob> jobs;
    for (const std::string& path : args.positional()) {
        FontFace font(path, face);
        for (const FontJob& other : jobs)
            if (other.stem == font.stem())
                Args::fail("noc sdf: two fonts named " + font.stem() +
                           " would write the same folder; give them different file names");
        FontJob job{font.stem(), {}};
        for (char32_t c : chars)
            job.glyphs.push_back(prepare_glyph(font, c, size));
        jobs.push_back(std::move(job));
    }

    for (const FontJob& job : jobs)
        check_output_folder((std::filesystem::path(out_dir) / job.stem).string());

    Runtime rt(args.get("--device"));
    std::printf("device: %s (%s)\n", rt.info().name.c_str(), rt.info().platform.c_str());
    SdfSampler sampler(rt);
    std::unique_ptr<RenderPath> renderer;
    if (render > 0) renderer = std::make_unique<RenderPath>(rt);

    for (const FontJob& job : jobs) {
        auto t0 = std::chrono::steady_clock::now();
        std::vector<const PreparedShape*> shapes;
        for (const PreparedGlyph& g : job.glyphs)
            shapes.push_back(&g.shape);
        std::vector<SdfGrid> grids = sampler.sample_grids(sampler.upload(shapes), size);
        std::filesystem::path dir = std::filesystem::path(out_dir) / job.stem;
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec)
            throw Error(ErrorKind::Io, dir.string() + ": cannot create directory: " + ec.message());
        for (std::size_t i = 0; i < job.glyphs.size(); ++i) {
            const PreparedGlyph& g = job.glyphs[i];
            std::string base = (dir / codepoint_label(g.outline.codepoint)).string();
            write_png(base + ".png", grids[i].sdf.data(), size, size, 1, PngDepth::Bits16);
            write_exr(base + ".exr", grids[i].sdf.data(), size, size, 1);
            if (renderer) {
                std::vector<float> img = renderer->render(grids[i].sdf, size, render, render);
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

} // namespace noc::cli
