#include "noc/studio/studio_session.hpp"

#include "noc/eval/metrics.hpp"
#include "noc/feedback/edit_frame.hpp"
#include "noc/feedback/glyph_edit.hpp"
#include "noc/inference/pack_textures.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/render/rasterizer.hpp"
#include "noc/render/scene.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/runtime.hpp"
#include "noc/style/style_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <utility>

namespace noc::studio {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

[[noreturn]] void bad(const std::string& what) {
    throw Error(ErrorKind::InvalidArgument, what);
}

// Image nodes name files; a page may name only plain relative paths, read from the --style
// file's folder (the one place the command line named), and none without --style.
void check_image_files(const json& doc, bool have_folder) {
    const json* layers = doc.is_object() && doc.contains("layers") ? &doc["layers"] : nullptr;
    if (!layers || !layers->is_array()) return; // parse_style says what is wrong
    for (std::size_t l = 0; l < layers->size(); ++l) {
        const json& layer = (*layers)[l];
        if (!layer.is_object() || !layer.contains("nodes") || !layer["nodes"].is_array()) continue;
        const json& nodes = layer["nodes"];
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            if (!nodes[n].is_object() || !nodes[n].contains("file")) continue;
            const json& f = nodes[n]["file"];
            if (!f.is_string()) continue;
            const std::string where =
                "style: layer " + std::to_string(l + 1) + ", node " + std::to_string(n + 1);
            if (!have_folder)
                bad(where + ": image files need a --style file (they are read from its folder)");
            const fs::path p = fs::u8path(f.get<std::string>());
            bool up = false;
            for (const fs::path& part : p)
                up = up || part == "..";
            if (p.is_absolute() || up || p.has_root_name())
                bad(where + ": an image file must be a path inside the --style file's folder");
        }
    }
}

} // namespace

Session::Session(StudioConfig config) : config_(std::move(config)) {
    if (config_.pack.glyphs.empty()) bad(config_.pack_path + ": the pack has no glyphs");
    if (!config_.style_path.empty())
        style_dir_ = fs::u8path(config_.style_path).parent_path().u8string();
    if (!config_.style_path.empty() && style_dir_.empty()) style_dir_ = ".";
    pack_ = config_.pack;
    render_rt_ = std::make_unique<Runtime>(config_.device);
}

Session::~Session() = default;

NocPack Session::pack() const {
    std::lock_guard<std::mutex> lock(state_mu_);
    return pack_;
}

std::uint64_t Session::pack_generation() const {
    std::lock_guard<std::mutex> lock(state_mu_);
    return generation_;
}

StyleGraph Session::parse_page_style(const std::string& text) const {
    if (text.size() > kMaxStyleFileBytes)
        bad("style: larger than " + std::to_string(kMaxStyleFileBytes) + " bytes");
    // A first look for image files, before parse_style reads any; a document nlohmann cannot
    // read is left to parse_style's message (which names the byte).
    // (Nesting past 64 levels is dropped from this look; parse_style refuses it.)
    json::parser_callback_t depth = [](int d, json::parse_event_t, json&) { return d <= 64; };
    json doc = json::parse(text, depth, /*allow_exceptions=*/false);
    if (!doc.is_discarded()) check_image_files(doc, !style_dir_.empty());
    return parse_style(text, "style", style_dir_);
}

std::vector<std::string> Session::style_images() const {
    std::vector<std::string> names;
    if (style_dir_.empty()) return names;
    std::error_code ec;
    for (fs::directory_iterator it(fs::u8path(style_dir_), ec), end; !ec && it != end;
         it.increment(ec)) {
        std::string ext = it->path().extension().u8string();
        for (char& ch : ext)
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if ((ext == ".png" || ext == ".exr") && it->is_regular_file(ec))
            names.push_back(it->path().filename().u8string());
        if (names.size() >= kMaxListedImages) break;
    }
    std::sort(names.begin(), names.end());
    return names;
}

RenderResult Session::render(const RenderRequest& r) {
    if (r.text.empty()) bad("text: empty");
    if (r.text.size() > kMaxTextBytes)
        bad("text: longer than " + std::to_string(kMaxTextBytes) + " bytes");
    if (!(r.size >= 1 && r.size <= 512)) bad("size: must be in [1, 512] pixels");
    if (!(r.padding >= 0 && r.padding <= 256)) bad("padding: must be in [0, 256] pixels");
    for (int c = 0; c < 4; ++c)
        if (!(r.color[c] >= 0 && r.color[c] <= 1) ||
            !(r.background[c] >= 0 && r.background[c] <= 1))
            bad("color: components must be in [0, 1]");
    FrameStyle frame;
    if (!r.style_json.empty()) frame.style = parse_page_style(r.style_json);
    std::copy(r.background, r.background + 4, frame.background);
    frame.padding = r.padding;
    TextStyle style;
    style.size_px = r.size;
    std::copy(r.color, r.color + 4, style.color);

    std::lock_guard<std::mutex> lock(render_mu_);
    const std::uint64_t gen = pack_generation();
    if (!renderer_ || renderer_generation_ != gen) {
        NocPack p = pack();
        ShapingFont font = open_pack_font(p, config_.pack_path, config_.font_path, config_.face);
        std::vector<NocPack> packs;
        packs.push_back(std::move(p));
        renderer_.reset(); // the old one's textures freed first
        renderer_ = std::make_unique<TextRenderer>(*render_rt_, std::move(packs), std::move(font));
        renderer_generation_ = gen;
        renderer_override_ = 0;
    }
    {
        std::lock_guard<std::mutex> state(state_mu_);
        if (override_.version != renderer_override_ && override_.generation == gen) {
            renderer_->replace_texture(override_.glyph, override_.texels);
            renderer_override_ = override_.version;
        }
    }
    const std::size_t built = render_rt_->programs_built();
    const auto t0 = std::chrono::steady_clock::now();
    RenderResult out;
    out.image = renderer_->render(r.text, style, frame);
    out.render_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.frame_ms = renderer_->timings().frame.total_s * 1e3;
    out.programs_built = static_cast<int>(render_rt_->programs_built() - built);
    return out;
}

SceneResult Session::scene(const SceneRequest& r) {
    if (r.instances < 1 || r.instances > kMaxSceneInstances)
        bad("instances: must be in [1, " + std::to_string(kMaxSceneInstances) + "]");
    if (r.width < 16 || r.height < 16 || r.width > kMaxSceneSide || r.height > kMaxSceneSide)
        bad("width, height: must be in [16, " + std::to_string(kMaxSceneSide) + "] pixels");
    if (!(r.min_size >= 1 && r.min_size <= r.max_size && r.max_size <= 512))
        bad("min_size, max_size: 1 <= min <= max <= 512 pixels");
    Scene sc;
    {
        SceneSettings s;
        s.instances = r.instances;
        s.seed = r.seed;
        s.width = r.width;
        s.height = r.height;
        s.min_size = r.min_size;
        s.max_size = r.max_size;
        s.rotate = r.rotate;
        sc = generate_scene(s, static_cast<std::uint32_t>(pack().glyphs.size()));
    }
    if (!r.style_json.empty()) sc.styles = {parse_page_style(r.style_json)};

    std::lock_guard<std::mutex> lock(render_mu_);
    const PoolBackend backend = default_pool_backend(render_rt_->info());
    const std::uint64_t gen = pack_generation();
    if (!scene_textures_ || scene_generation_ != gen) {
        scene_textures_.reset();
        scene_pack_ = pack();
        const std::vector<const NocPack*> ptrs = {&scene_pack_};
        scene_textures_ =
            std::make_unique<PackTextures>(*render_rt_, ptrs, all_pack_glyphs(ptrs), 0, backend);
        scene_generation_ = gen;
        scene_override_ = 0;
    }
    {
        std::lock_guard<std::mutex> state(state_mu_);
        if (override_.version != scene_override_ && override_.generation == gen) {
            scene_textures_->pool().write(scene_textures_->slots()[override_.glyph],
                                          override_.texels);
            scene_override_ = override_.version;
        }
    }
    if (!scene_raster_)
        scene_raster_ = std::make_unique<Rasterizer>(
            *render_rt_, backend,
            backend == PoolBackend::Image ? FrameBackend::Image : FrameBackend::Buffer);
    // As noc scene: the packs' margin, each instance's texels per em from its glyph.
    sc.margin = static_cast<float>(scene_pack_.margin);
    for (GlyphInstance& g : sc.instances) {
        const double em = glyph_em_texels(scene_pack_, g.texture);
        if (em > 0) g.em_texels = static_cast<float>(em);
    }
    const std::size_t built = render_rt_->programs_built();
    const auto t0 = std::chrono::steady_clock::now();
    scene_raster_->set_scene(sc, scene_textures_->slots());
    const RasterTimings t = scene_raster_->render(scene_textures_->pool(), 0.5f,
                                                  static_cast<float>(scene_pack_.spread));
    SceneResult out;
    out.image = Rgba8Image{sc.width, sc.height, scene_raster_->read_frame()};
    out.render_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.frame_ms = t.total_s * 1e3;
    out.bin_ms = t.bin_s * 1e3;
    out.programs_built = static_cast<int>(render_rt_->programs_built() - built);
    return out;
}

std::vector<float> Session::glyph_frame(std::uint32_t glyph) {
    const NocPack p = pack();
    if (glyph >= p.glyphs.size())
        bad("glyph: " + std::to_string(glyph) + " is past the pack's " +
            std::to_string(p.glyphs.size()) + " glyphs");
    std::lock_guard<std::mutex> lock(render_mu_);
    return render_pack_glyph(*render_rt_, p, glyph, kEditFrame, kEditFrame);
}

std::uint64_t Session::start_edit(EditRequest req) {
    const std::size_t glyphs = pack().glyphs.size();
    if (req.glyph >= glyphs)
        bad("glyph: " + std::to_string(req.glyph) + " is past the pack's " +
            std::to_string(glyphs) + " glyphs");
    if (req.target.size() != std::size_t(kEditFrame) * kEditFrame)
        bad("target: " + std::to_string(req.target.size()) + " values, not " +
            std::to_string(kEditFrame) + "²");
    if (req.iterations < 1 || req.iterations > kMaxEditIterations)
        bad("iterations: must be in [1, " + std::to_string(kMaxEditIterations) + "]");
    EditSettings s;
    s.mode = req.mode;
    s.iterations = req.iterations;
    s.report_every = std::max(1, std::min(10, req.iterations / 20));
    // Texture mode edits the texture the text samples: at the pack's texture size.
    if (req.mode == EditMode::Texture) s.grid = static_cast<int>(pack().texture_size);
    s.validate();
    return jobs_.submit("edit", [this, req = std::move(req), s](JobControl& control) {
        if (!edit_rt_) edit_rt_ = std::make_unique<Runtime>(config_.device);
        NocPack p = pack();
        const std::uint64_t from = pack_generation();
        // The PSNR before, shown while the edit runs: the glyph's frame as the edit renders it.
        control.start(
            psnr(render_pack_glyph(*edit_rt_, p, req.glyph, s.grid, s.render_size), req.target));
        const EditResult r =
            edit_glyph(*edit_rt_, p, req.glyph, req.target, s, [&](const EditProgress& e) {
                control.progress(e.iteration, e.iterations, e.loss);
            });
        if (s.mode == EditMode::Texture) {
            std::vector<float> render = render_edited_texture(*edit_rt_, p, r.texture, s);
            std::lock_guard<std::mutex> lock(state_mu_);
            texture_result_ = std::move(render);
            override_.glyph = req.glyph;
            override_.texels = r.texture;
            override_.generation = from;
            ++override_.version;
        } else {
            std::lock_guard<std::mutex> lock(state_mu_);
            pack_ = std::move(p);
            ++generation_;
        }
        control.finish(r.psnr_before, r.psnr_after, r.seconds);
    });
}

std::vector<float> Session::texture_result() const {
    std::lock_guard<std::mutex> lock(state_mu_);
    return texture_result_;
}

std::string Session::save_pack() {
    if (config_.pack_out.empty())
        throw Error(ErrorKind::Io, "no -o OUT.nocpack was given to noc studio: nowhere to save");
    std::lock_guard<std::mutex> lock(save_mu_);
    PendingOutput out(config_.pack_out, config_.inputs);
    write_nocpack(out, pack());
    return config_.pack_out;
}

std::string Session::save_style(const std::string& text) {
    if (config_.style_out.empty())
        throw Error(ErrorKind::Io, "no --style-out FILE was given to noc studio: nowhere to save");
    parse_page_style(text); // what is saved reads back
    std::lock_guard<std::mutex> lock(save_mu_);
    PendingOutput out(config_.style_out, config_.inputs);
    out.commit(text.data(), text.size());
    return config_.style_out;
}

} // namespace noc::studio
