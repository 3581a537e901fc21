// noc render: text in a baked font through the real-time renderer; noc scene: a benchmark
// scene of many instances. Both infer the packs' textures with batch-fused inference into the
// texture pool, then rasterize with the tiled renderer into an RGBA8 PNG.
#include "args.hpp"
#include "commands.hpp"
#include "noc/batch_fused_inference.hpp"
#include "noc/image_io.hpp"
#include "noc/rasterizer.hpp"
#include "noc/text_layout.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace noc::cli {

namespace {

// "#RRGGBB", "#RRGGBBAA" or "r,g,b[,a]" with components in [0, 1].
void parse_color(const std::string& s, float out[4], const char* what) {
    auto bad = [&] {
        Args::fail(std::string("noc: ") + what + " '" + s + "': expected #RRGGBB[AA] or r,g,b[,a]");
    };
    out[3] = 1.0f;
    if (!s.empty() && s[0] == '#') {
        if (s.size() != 7 && s.size() != 9) bad();
        for (std::size_t i = 1; i < s.size(); ++i)
            if (!std::isxdigit(static_cast<unsigned char>(s[i]))) bad();
        for (std::size_t c = 0; c < (s.size() - 1) / 2; ++c)
            out[c] = static_cast<float>(std::stoul(s.substr(1 + 2 * c, 2), nullptr, 16)) / 255.0f;
        return;
    }
    float v[4] = {0, 0, 0, 1};
    int n = std::sscanf(s.c_str(), "%f,%f,%f,%f", &v[0], &v[1], &v[2], &v[3]);
    if (n < 3) bad();
    for (int c = 0; c < 4; ++c) {
        if (!(v[c] >= 0 && v[c] <= 1)) bad();
        out[c] = v[c];
    }
}

// Comma-separated numbers, then an optional colour (anything from the first '#' or the
// (count + 1)-th field on): "1.5,#000000", "2,-1,0.5,0,0,0,0.6".
void parse_effect(const std::string& s, int numbers, int optional, float* values, float color[4],
                  const char* what) {
    auto bad = [&] {
        Args::fail(std::string("noc render: ") + what + " '" + s + "': expected " +
                   std::to_string(numbers) +
                   (optional ? " to " + std::to_string(numbers + optional) : "") +
                   " numbers, then an optional #RRGGBB[AA]");
    };
    std::size_t hash = s.find('#');
    std::string head = s.substr(0, hash), tail = hash == std::string::npos ? "" : s.substr(hash);
    if (!head.empty() && head.back() == ',') head.pop_back();
    std::vector<float> v;
    std::size_t at = 0;
    while (at <= head.size() && !head.empty()) {
        std::size_t comma = head.find(',', at);
        std::string tok =
            head.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        char* end = nullptr;
        float x = std::strtof(tok.c_str(), &end);
        if (tok.empty() || *end != '\0' || !std::isfinite(x)) bad();
        v.push_back(x);
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    if (v.size() < std::size_t(numbers) || v.size() > std::size_t(numbers + optional)) bad();
    std::copy(v.begin(), v.end(), values);
    if (!tail.empty()) parse_color(tail, color, what);
}

struct Loaded {
    std::vector<NocPack> packs;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> textures; // (pack, glyph) per texture
};

Loaded load_packs(const std::vector<std::string>& paths) {
    Loaded l;
    for (const std::string& p : paths)
        l.packs.push_back(read_nocpack(p));
    for (std::uint32_t p = 0; p < l.packs.size(); ++p) {
        if (l.packs[p].config != l.packs[0].config ||
            l.packs[p].texture_size != l.packs[0].texture_size)
            throw Error(ErrorKind::InvalidArgument, paths[p] +
                                                        ": a different model configuration "
                                                        "than " +
                                                        paths[0]);
        for (std::uint32_t g = 0; g < l.packs[p].glyphs.size(); ++g)
            l.textures.push_back({p, g});
    }
    return l;
}

// Infers every texture of the packs into a fresh pool; returns the pool slots in texture order.
std::vector<PoolSlot> infer_into(Runtime& rt, const Loaded& l, TexturePool& pool, double* seconds) {
    const NocPack& first = l.packs[0];
    std::vector<CacheBufferLayout> layouts;
    for (const NocPack& p : l.packs)
        layouts.emplace_back(p.config, static_cast<std::uint32_t>(p.glyphs.size()));
    std::uint32_t N = static_cast<std::uint32_t>(l.textures.size());
    std::vector<float> scratch;
    CacheBuffer cache(rt, first.config, N, [&](std::uint32_t i) -> const std::vector<float>& {
        scratch = layouts[l.textures[i].first].gather_model(l.textures[i].second,
                                                            l.packs[l.textures[i].first].params);
        return scratch;
    });
    std::size_t n = std::size_t(first.texture_size) * first.texture_size;
    std::vector<std::uint8_t> masks;
    for (const auto& t : l.textures) {
        const auto& m = l.packs[t.first].masks;
        masks.insert(masks.end(), m.begin() + t.second * n, m.begin() + (t.second + 1) * n);
    }
    std::vector<PoolSlot> slots = pool.allocate(N);
    if (slots.back().page != 0)
        throw Error(ErrorKind::InvalidArgument, "noc: " + std::to_string(N) +
                                                    " glyphs do not fit one texture pool page (" +
                                                    std::to_string(pool.slots_per_page()) + ")");
    BatchFusedInference bfi(rt, first.config, pool.backend(), default_bfi_options(rt.info()));
    *seconds =
        bfi.run(bfi.plan(cache, masks, static_cast<int>(first.texture_size), slots), cache, pool)
            .seconds;
    return slots;
}

void write_frame(const std::string& path, const std::vector<std::uint32_t>& frame, int w, int h) {
    std::vector<float> rgba(frame.size() * 4);
    for (std::size_t i = 0; i < frame.size(); ++i)
        for (int c = 0; c < 4; ++c)
            rgba[4 * i + c] = float((frame[i] >> (8 * c)) & 255) / 255.0f;
    write_png(path, rgba.data(), w, h, 4, PngDepth::Bits8);
}

std::string find_font(const std::string& pack_path, const std::string& name) {
    namespace fs = std::filesystem;
    for (const fs::path& dir : {fs::path(pack_path).parent_path(), fs::path(NOC_FONT_DIR)})
        for (const char* ext : {".ttf", ".otf", ".ttc"}) {
            fs::path p = dir / (name + ext);
            std::error_code ec;
            if (fs::exists(p, ec)) return p.string();
        }
    throw Error(ErrorKind::FileNotFound, "noc render: cannot find the font file of " + name +
                                             " for shaping; pass --font FILE");
}

} // namespace

int cmd_render(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"--text", "--size", "--color", "--background", "-o", "--out", "--font", "--face",
               "--padding", "--features", "--device", "--backend", "--outline", "--glow",
               "--shadow"},
              {});
    if (args.positional().empty()) Args::fail("noc render: give at least one PACK");
    if (!args.has("--text")) Args::fail("noc render: --text is required");
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc render: -o FILE.png is required");
    TextStyle style;
    style.size_px = static_cast<float>(args.get_int("--size", 64, 1, 4096));
    parse_color(args.get("--color", "#FFFFFF"), style.color, "--color");
    style.features = args.get("--features");
    Scene sc;
    parse_color(args.get("--background", "#000000"), sc.background, "--background");
    float padding = static_cast<float>(args.get_int("--padding", 16, 0, 4096));
    EffectStyle& fx = sc.effects;
    if (args.has("--outline"))
        parse_effect(args.get("--outline"), 1, 0, &fx.outline_width, fx.outline_color,
                     "--outline WIDTH[,#color]");
    if (args.has("--glow"))
        parse_effect(args.get("--glow"), 1, 0, &fx.glow_radius, fx.glow_color,
                     "--glow RADIUS[,#color]");
    if (args.has("--shadow")) {
        float v[3] = {0, 0, 0};
        fx.shadow_color[3] = 0.6f; // a default shadow: black at 60 %
        parse_effect(args.get("--shadow"), 2, 1, v, fx.shadow_color,
                     "--shadow DX,DY[,SOFT][,#color]");
        fx.shadow_offset[0] = v[0], fx.shadow_offset[1] = v[1], fx.shadow_softness = v[2];
    }
    fx.validate();

    Loaded l = load_packs(args.positional());
    const NocPack& pk = l.packs[0];
    std::string font =
        args.has("--font") ? args.get("--font") : find_font(args.positional()[0], pk.font_name);
    int face = static_cast<int>(args.get_int("--face", 0, 0, 65535));
    for (const NocPack& p : l.packs)
        if (p.font_name != pk.font_name)
            Args::fail("noc render: the packs hold different fonts (" + pk.font_name + ", " +
                       p.font_name + "); text is shaped with one font");
    // Shape against the union of the packs: texture t is glyph g of pack p.
    NocPack all = pk;
    all.glyphs.clear();
    for (const auto& t : l.textures)
        all.glyphs.push_back(l.packs[t.first].glyphs[t.second]);
    TextLayout lay = layout_text(font, face, all, args.get("--text"), style);
    if (lay.instances.empty()) Args::fail("noc render: the text has no visible glyph");
    double w = std::ceil(lay.x1 - lay.x0) + 2 * padding,
           h = std::ceil(lay.y1 - lay.y0) + 2 * padding;
    if (w > 16384 || h > 16384) Args::fail("noc render: the text is larger than 16384 pixels");
    sc.width = static_cast<int>(w);
    sc.height = static_cast<int>(h);
    for (GlyphInstance& g : lay.instances) {
        g.x += padding - lay.x0;
        g.y += padding - lay.y0;
    }
    sc.instances = lay.instances;

    Runtime rt(args.get("--device"));
    PoolBackend pb = parse_pool_backend(args.get("--backend"), rt.info());
    TexturePool pool(rt, static_cast<int>(pk.texture_size), pb);
    double warm = 0;
    std::vector<PoolSlot> slots = infer_into(rt, l, pool, &warm);
    Rasterizer raster(rt, pb,
                      pb == PoolBackend::Image ? FrameBackend::Image : FrameBackend::Buffer);
    raster.set_scene(sc, slots);
    RasterTimings t = raster.render(pool, 0.5f, static_cast<float>(pk.spread));
    write_frame(out, raster.read_frame(), sc.width, sc.height);
    std::printf("device: %s\n%zu glyphs, %dx%d -> %s (inference %.1f ms, frame %.1f ms)\n",
                rt.info().name.c_str(), sc.instances.size(), sc.width, sc.height, out.c_str(),
                warm * 1e3, t.total_s * 1e3);
    return 0;
}

int cmd_scene(int argc, char** argv) {
    Args args(argc, argv, 2,
              {"--packs", "--instances", "--seed", "--min-size", "--max-size", "--width",
               "--height", "-o", "--out", "--device", "--backend", "--frames"},
              {"--no-rotation"}, {"--packs"});
    std::vector<std::string> packs = args.all("--packs");
    for (const std::string& p : args.positional())
        packs.push_back(p);
    if (packs.empty()) Args::fail("noc scene: --packs PACK... is required");
    std::string out = args.has("-o") ? args.get("-o") : args.get("--out");
    if (out.empty()) Args::fail("noc scene: -o FILE.png is required");
    SceneSettings s;
    s.instances = static_cast<std::uint32_t>(args.get_int("--instances", 5000, 0, 1 << 24));
    s.seed = static_cast<std::uint64_t>(args.get_int("--seed", 1, 0, 0x7FFFFFFF));
    s.min_size = static_cast<float>(args.get_int("--min-size", 8, 1, 4096));
    s.max_size = static_cast<float>(args.get_int("--max-size", 64, 1, 4096));
    s.width = static_cast<int>(args.get_int("--width", 1920, 1, 16384));
    s.height = static_cast<int>(args.get_int("--height", 1080, 1, 16384));
    s.rotate = !args.flag("--no-rotation");
    int frames = static_cast<int>(args.get_int("--frames", 1, 1, 100000));
    Loaded l = load_packs(packs);
    Scene sc = generate_scene(s, static_cast<std::uint32_t>(l.textures.size()));
    Runtime rt(args.get("--device"));
    PoolBackend pb = parse_pool_backend(args.get("--backend"), rt.info());
    TexturePool pool(rt, static_cast<int>(l.packs[0].texture_size), pb);
    double warm = 0;
    std::vector<PoolSlot> slots = infer_into(rt, l, pool, &warm);
    Rasterizer raster(rt, pb,
                      pb == PoolBackend::Image ? FrameBackend::Image : FrameBackend::Buffer);
    raster.set_scene(sc, slots);
    RasterTimings t;
    for (int f = 0; f < frames; ++f)
        t = raster.render(pool, 0.5f, static_cast<float>(l.packs[0].spread));
    write_frame(out, raster.read_frame(), sc.width, sc.height);
    std::printf("device: %s\n%u instances of %zu glyphs, %dx%d -> %s\nwarm-up (BFI) %.1f ms; last "
                "frame %.1f ms (binning %.1f ms, shading %.1f ms)\n",
                rt.info().name.c_str(), s.instances, l.textures.size(), sc.width, sc.height,
                out.c_str(), warm * 1e3, t.total_s * 1e3, t.bin_s * 1e3, t.shade_s * 1e3);
    return 0;
}

} // namespace noc::cli
