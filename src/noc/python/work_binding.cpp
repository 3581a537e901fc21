// noc.bake, noc.infer, noc.exact_sdf, noc.Renderer and noc.render: the device work, each with
// the GIL released and its device's lock held.
#include "noc/font/char_set.hpp"
#include "noc/font/font_face.hpp"
#include "noc/font/glyph_ranges.hpp"
#include "noc/pack/pack_shards.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/bake_job.hpp"
#include "noc/pipeline/exact_sdf.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/python/bindings.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/style/style_file.hpp"

#include <pybind11/stl.h>

#include <array>
#include <optional>

namespace noc::python {

namespace {

using Color = std::array<float, 4>;

std::vector<char32_t> chars_arg(const std::string& spec) {
    std::vector<char32_t> chars = parse_char_set(spec); // "A-Z" ranges, as noc bake --chars
    if (chars.empty()) throw Error(ErrorKind::InvalidArgument, "no characters in '" + spec + "'");
    if (chars.size() > kMaxBakeGlyphs)
        throw Error(ErrorKind::InvalidArgument,
                    "more than " + std::to_string(kMaxBakeGlyphs) + " characters");
    return chars;
}

Pack bake_pack(const std::string& font_path, const std::string& chars, BakeOptions options,
               const std::string& model, int face, const std::string& spec,
               const BakeProgressFn& progress) {
    const ModelChoice choice = parse_model_choice(model);
    options.training.validate();
    const std::vector<char32_t> codepoints = chars_arg(chars);
    FontFace font(font_path, face);
    const std::vector<PreparedGlyph> glyphs = prepare_glyphs(font, codepoints);
    options.model = resolve_model(choice, options.model, mean_outline_length(glyphs));
    Device& d = device(spec);
    std::lock_guard<std::mutex> hold(d.lock);
    return Pack{
        std::make_shared<const NocPack>(bake(d.runtime, font, glyphs, options, progress).pack), {}};
}

// A pack's text renderer: its textures inferred once on a device, then any text drawn.
class Renderer {
  public:
    Renderer(const Pack& pack, const std::string& font_path, const std::string& spec)
        : device_(&device(spec)) {
        checked_path(font_path, "font");
        // A baked pack has no file to look beside (not the working directory).
        if (font_path.empty() && pack.pack->font_file.empty() && pack.path.empty())
            throw Error(ErrorKind::FileNotFound,
                        "the pack was baked without its font (embed_font=False); pass font=");
        const std::string font = find_pack_font(*pack.pack, pack.path, font_path);
        ShapingFont shaping = open_pack_font(*pack.pack, pack.path, font);
        std::lock_guard<std::mutex> hold(device_->lock);
        renderer_ = std::make_unique<TextRenderer>(
            device_->runtime, std::vector<NocPack>{*pack.pack}, std::move(shaping));
    }

    // RGBA8 (height, width, 4), top row first.
    py::array_t<std::uint8_t> render(const std::string& text, float px, const Color& color,
                                     const Color& background, float padding,
                                     const std::optional<std::string>& style_file) {
        if (!(px >= 1 && px <= 4096))
            throw Error(ErrorKind::InvalidArgument, "pixel size outside 1..4096");
        for (int c = 0; c < 4; ++c)
            if (!(color[c] >= 0 && color[c] <= 1 && background[c] >= 0 && background[c] <= 1))
                throw Error(ErrorKind::InvalidArgument, "colour channel outside 0..1");
        TextStyle style;
        style.size_px = px;
        std::copy(color.begin(), color.end(), style.color);
        FrameStyle frame;
        std::copy(background.begin(), background.end(), frame.background);
        frame.padding = padding;
        if (style_file) frame.style = read_style_file(*style_file); // before any device work
        Rgba8Image image;
        {
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> hold(device_->lock);
            image = renderer_->render(text, style, frame);
        }
        std::vector<std::uint8_t> bytes(image.pixels.size() * 4);
        for (std::size_t i = 0; i < image.pixels.size(); ++i)
            for (int c = 0; c < 4; ++c) // R in the low byte
                bytes[4 * i + c] = std::uint8_t(image.pixels[i] >> (8 * c));
        return to_array(std::move(bytes), {image.height, image.width, 4});
    }

    // float32 (glyphs, S, S): what the renderer draws.
    py::array_t<float> textures() {
        std::vector<float> t;
        {
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> hold(device_->lock);
            t = renderer_->textures();
        }
        const py::ssize_t g = py::ssize_t(renderer_->glyphs().glyphs.size()),
                          s = py::ssize_t(renderer_->glyphs().texture_size);
        return to_array(std::move(t), {g, s, s});
    }

    void set_textures(const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
        const py::ssize_t g = py::ssize_t(renderer_->glyphs().glyphs.size()),
                          s = py::ssize_t(renderer_->glyphs().texture_size);
        if (a.ndim() != 3 || a.shape(0) != g || a.shape(1) != s || a.shape(2) != s)
            throw py::value_error("textures: a float32 array of shape (" + std::to_string(g) +
                                  ", " + std::to_string(s) + ", " + std::to_string(s) + ")");
        std::vector<float> t(a.data(), a.data() + a.size());
        py::gil_scoped_release release;
        std::lock_guard<std::mutex> hold(device_->lock);
        renderer_->set_textures(t);
    }

  private:
    Device* device_;
    std::unique_ptr<TextRenderer> renderer_;
};

} // namespace

std::string spec_of(const std::optional<std::string>& device) {
    return device ? *device : std::string();
}

BakeProgressFn bake_progress(PythonProgress& progress) {
    if (!progress) return {};
    return [&progress](const BakeProgress& b) {
        progress.report(b, "at step " + std::to_string(b.training.iteration) + " of " +
                               std::to_string(b.training.iterations) + " of glyphs " +
                               std::to_string(b.first + 1) + ".." + std::to_string(b.last) +
                               " of " + std::to_string(b.glyphs));
    };
}

void bind_work(py::module_& m) {
    py::class_<BakeProgress>(m, "BakeProgress",
                             "where a bake (or refine) is: what its progress callable receives")
        .def_property_readonly("glyphs", [](const BakeProgress& b) { return b.glyphs; })
        .def_property_readonly("groups", [](const BakeProgress& b) { return b.groups; })
        .def_property_readonly(
            "group", [](const BakeProgress& b) { return b.group; },
            "this group's index among the groups")
        .def_property_readonly(
            "group_first", [](const BakeProgress& b) { return b.first; },
            "the group's glyphs: [group_first, group_last)")
        .def_property_readonly("group_last", [](const BakeProgress& b) { return b.last; })
        .def_property_readonly(
            "step", [](const BakeProgress& b) { return b.training.iteration; },
            "the group's steps done (0: the report before any work)")
        .def_property_readonly("steps", [](const BakeProgress& b) { return b.training.iterations; })
        .def_property_readonly("loss", [](const BakeProgress& b) { return b.training.loss; })
        .def_property_readonly(
            "fraction", [](const BakeProgress& b) { return b.fraction(); },
            "of the whole bake's steps, done: 0 .. 1")
        .def_property_readonly("elapsed_seconds", [](const BakeProgress& b) { return b.elapsed_s; })
        .def_property_readonly(
            "estimated_seconds", [](const BakeProgress& b) { return b.estimate_s; },
            "the whole bake's estimated seconds (0: no estimate yet)")
        .def("__repr__", [](const BakeProgress& b) {
            return "<noc.BakeProgress glyphs " + std::to_string(b.first + 1) + ".." +
                   std::to_string(b.last) + " of " + std::to_string(b.glyphs) + ", step " +
                   std::to_string(b.training.iteration) + "/" +
                   std::to_string(b.training.iterations) + ">";
        });

    const BakeOptions defaults;
    // The keyword arguments both bakes share, as the library's options.
    auto bake_options = [](int iterations, int batch, double lr, std::uint64_t seed,
                           int near_samples, int band_samples, int group, bool embed_font) {
        BakeOptions o;
        o.training.iterations = iterations;
        o.training.batch = batch;
        o.training.lr = lr;
        o.training.seed = seed;
        o.training.samples.near = near_samples;
        o.training.samples.band = band_samples;
        o.group = group;
        o.embed_font = embed_font;
        o.measure_accuracy = false;
        return o;
    };
    m.def(
        "bake",
        [bake_options](const std::string& font, const std::string& chars, int iterations, int batch,
                       double lr, std::uint64_t seed, int near_samples, int band_samples, int group,
                       const std::string& model, int face, bool embed_font,
                       const std::optional<std::string>& device,
                       const std::optional<py::function>& progress_fn) {
            checked_path(font, "font");
            const BakeOptions o = bake_options(iterations, batch, lr, seed, near_samples,
                                               band_samples, group, embed_font);
            PythonProgress progress(progress_fn);
            return progress.run([&] {
                return bake_pack(font, chars, o, model, face, spec_of(device),
                                 bake_progress(progress));
            });
        },
        py::arg("font"), py::arg("chars"), py::arg("iterations") = defaults.training.iterations,
        py::arg("batch") = defaults.training.batch, py::arg("lr") = defaults.training.lr,
        py::arg("seed") = defaults.training.seed,
        py::arg("near_samples") = defaults.training.samples.near,
        py::arg("band_samples") = defaults.training.samples.band, py::arg("group") = defaults.group,
        py::arg("model") = "default", py::arg("face") = 0,
        py::arg("embed_font") = defaults.embed_font, py::arg("device") = py::none(),
        py::arg("progress") = py::none(),
        "bakes the characters of `chars` (UTF-8, \"A-Z\" ranges) from a font file into a Pack; "
        "progress(noc.BakeProgress) is called before the work and as it trains: returning True "
        "(or raising) stops the bake (noc.Cancelled, or that exception); it runs while the bake "
        "holds its device, so it must not start noc work on that device itself");

    m.def(
        "bake_to_file",
        [bake_options](const std::string& font, const std::string& out, const std::string& chars,
                       int iterations, int batch, double lr, std::uint64_t seed, int near_samples,
                       int band_samples, int group, const std::string& model, int face,
                       bool embed_font, bool resume, const std::optional<std::string>& shard,
                       const std::string& precision, bool compress,
                       const std::optional<std::string>& device,
                       const std::optional<py::function>& progress_fn) {
            BakeJob job;
            job.font = checked_path(font, "font");
            job.out = checked_path(out, "out");
            job.face = face;
            job.glyphs.chars = chars_arg(chars);
            job.options = bake_options(iterations, batch, lr, seed, near_samples, band_samples,
                                       group, embed_font);
            job.model = parse_model_choice(model);
            job.resume = resume;
            if (shard) job.shard = parse_pack_shard(*shard);
            job.storage.precision = parse_param_precision(precision);
            job.storage.compressed = compress;
            const std::string spec = spec_of(device);
            PythonProgress progress(progress_fn);
            return progress.run([&] {
                std::unique_lock<std::mutex> hold;
                const BakeJobResult r = bake_to_file(
                    job,
                    [&]() -> Runtime& {
                        Device& d = noc::python::device(spec);
                        hold = std::unique_lock<std::mutex>(d.lock);
                        return d.runtime;
                    },
                    {}, bake_progress(progress));
                return r.glyphs;
            });
        },
        py::arg("font"), py::arg("out"), py::arg("chars"),
        py::arg("iterations") = defaults.training.iterations,
        py::arg("batch") = defaults.training.batch, py::arg("lr") = defaults.training.lr,
        py::arg("seed") = defaults.training.seed,
        py::arg("near_samples") = defaults.training.samples.near,
        py::arg("band_samples") = defaults.training.samples.band, py::arg("group") = defaults.group,
        py::arg("model") = "default", py::arg("face") = 0,
        py::arg("embed_font") = defaults.embed_font, py::arg("resume") = false,
        py::arg("shard") = py::none(), py::arg("precision") = "fp32", py::arg("compress") = false,
        py::arg("device") = py::none(), py::arg("progress") = py::none(),
        "bakes into the pack file `out` as noc bake -o does (returns the glyphs written): the "
        "file reserved first and never over the font, a grouped bake's OUT.partial after each "
        "group (resume=True goes on from it), shard=\"K/N\" for the K-th slice (noc merge joins "
        "them), precision fp32 or fp16, compress for zlib; progress as bake's. On any error or "
        "cancel an existing `out` is left as it was");

    m.def(
        "infer",
        [](const Pack& pack, int size, const std::optional<std::string>& device) {
            InferredTextures t;
            {
                py::gil_scoped_release release;
                check_infer_size(*pack.pack, size);
                Device& d = python::device(spec_of(device));
                std::lock_guard<std::mutex> hold(d.lock);
                t = infer(d.runtime, *pack.pack, size);
            }
            const py::ssize_t g = py::ssize_t(t.count), s = t.size;
            return to_array(std::move(t.texels), {g, s, s});
        },
        py::arg("pack"), py::arg("size") = 0, py::arg("device") = py::none(),
        "float32 (glyphs, size, size): each glyph's SDF texture by batch-fused inference, as "
        "noc infer writes it (size 0: the pack's)");

    m.def(
        "exact_sdf",
        [](const std::string& font, const std::string& chars, int size, int face,
           const std::optional<std::string>& device) {
            checked_path(font, "font");
            std::vector<float> t;
            std::size_t n = 0;
            {
                py::gil_scoped_release release;
                const std::vector<char32_t> codepoints = chars_arg(chars);
                n = codepoints.size();
                FontFace f(font, face);
                Device& d = python::device(spec_of(device));
                std::lock_guard<std::mutex> hold(d.lock);
                t = exact_sdf(d.runtime, f, codepoints, size);
            }
            return to_array(std::move(t), {py::ssize_t(n), size, size});
        },
        py::arg("font"), py::arg("chars"), py::arg("size") = 64, py::arg("face") = 0,
        py::arg("device") = py::none(),
        "float32 (glyphs, size, size): the exact SDF of each character, as noc sdf writes it");

    py::class_<Renderer>(m, "Renderer", "a pack's textures on a device, ready to draw text")
        .def(py::init([](const Pack& pack, const std::optional<std::string>& font,
                         const std::optional<std::string>& device) {
                 py::gil_scoped_release release;
                 return std::make_unique<Renderer>(pack, font ? *font : std::string(),
                                                   spec_of(device));
             }),
             py::arg("pack"), py::arg("font") = py::none(), py::arg("device") = py::none())
        .def("render", &Renderer::render, py::arg("text"), py::arg("px") = 64.0f,
             py::arg("color") = Color{1, 1, 1, 1}, py::arg("background") = Color{0, 0, 0, 1},
             py::arg("padding") = 16.0f, py::arg("style") = py::none(),
             "uint8 (height, width, 4): straight RGBA, top row first; style: a style graph's "
             "JSON file (docs/style-graphs.md)")
        .def_property_readonly("textures", &Renderer::textures,
                               "float32 (glyphs, S, S): the textures it draws, as inferred "
                               "(noc.infer's) or as set")
        .def("set_textures", &Renderer::set_textures, py::arg("textures"),
             "draws these textures instead: float32 (glyphs, S, S) in the pack's glyph order, "
             "0.5 on the outline (an edit's, noc.infer's of another pack, arrays made "
             "elsewhere)");

    m.def(
        "render",
        [](const Pack& pack, const std::string& text, float px,
           const std::optional<std::string>& font, const Color& color, const Color& background,
           float padding, const std::optional<std::string>& style,
           const std::optional<std::string>& device) {
            std::unique_ptr<Renderer> r;
            {
                py::gil_scoped_release release;
                r = std::make_unique<Renderer>(pack, font ? *font : std::string(), spec_of(device));
            }
            return r->render(text, px, color, background, padding, style);
        },
        py::arg("pack"), py::arg("text"), py::arg("px") = 64.0f, py::arg("font") = py::none(),
        py::arg("color") = Color{1, 1, 1, 1}, py::arg("background") = Color{0, 0, 0, 1},
        py::arg("padding") = 16.0f, py::arg("style") = py::none(), py::arg("device") = py::none(),
        "renders UTF-8 text with the pack (font: the pack's embedded one unless given; style: a "
        "style graph's JSON file)");
}

} // namespace noc::python
