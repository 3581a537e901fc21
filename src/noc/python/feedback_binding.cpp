// noc.edit and noc.refine: a pack's models fine-tuned towards a target image (edit feedback) or
// the exact coverage of its outlines (the image phase), each with the GIL released, its device's
// lock held and an optional progress callable.
#include "noc/feedback/edit_frame.hpp"
#include "noc/feedback/glyph_edit.hpp"
#include "noc/font/char_set.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/python/bindings.hpp"
#include "noc/runtime/errors.hpp"

#include <pybind11/stl.h>

namespace noc::python {

namespace {

// What noc.edit returns: the edited pack (cache mode) or render (texture mode), and the PSNRs
// and losses `noc edit --report` writes.
struct EditOutcome {
    py::object pack = py::none(), render = py::none();
    double psnr_before = 0, psnr_after = 0, first_loss = 0, last_loss = 0;
    double seconds = 0, seconds_per_step = 0;
};

// The target as coverage values, as `noc edit --target` reads a PNG: uint8 / 255, uint16 /
// 65535, floats as they are.
std::vector<float> target_values(const py::array& target) {
    if (target.ndim() != 2)
        throw py::value_error("target: a 2-D grayscale array (1 = ink), not " +
                              std::to_string(target.ndim()) + "-D");
    std::vector<float> out(std::size_t(target.size()));
    auto convert = [&](auto tag, float scale) {
        using T = decltype(tag);
        auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(target);
        for (std::size_t i = 0; i < out.size(); ++i)
            out[i] = scale == 1 ? float(a.data()[i]) : float(a.data()[i]) / scale;
    };
    const py::dtype dt = target.dtype();
    if (dt.is(py::dtype::of<std::uint8_t>()))
        convert(std::uint8_t{}, 255.0f);
    else if (dt.is(py::dtype::of<std::uint16_t>()))
        convert(std::uint16_t{}, 65535.0f);
    else if (dt.kind() == 'f')
        convert(float{}, 1.0f);
    else
        throw py::type_error("target: uint8, uint16 or float values");
    return out;
}

EditOutcome run_edit(const Pack& pack, const py::array& target,
                     const std::optional<std::string>& ch, const std::optional<long>& glyph_index,
                     EditSettings s, const std::string& mode,
                     const std::optional<std::string>& device,
                     const std::optional<py::function>& progress_fn) {
    if (ch.has_value() == glyph_index.has_value())
        throw py::value_error("give char= or glyph= (one of them)");
    char32_t codepoint = 0;
    if (ch) {
        const std::vector<char32_t> chars = parse_char_set(*ch);
        if (chars.size() != 1)
            throw py::value_error("char takes exactly one character, not '" + *ch + "'");
        codepoint = chars[0];
    }
    s.mode = parse_edit_mode(mode);
    s.validate();
    std::vector<float> values = target_values(target);
    const std::string label = pack.path.empty() ? std::string("the pack") : pack.path;
    NocPack edited = *pack.pack;
    const std::uint32_t glyph =
        find_edit_glyph(edited, codepoint, glyph_index ? *glyph_index : -1, label);
    if (target.shape(0) != s.render_size || target.shape(1) != s.render_size)
        throw Error(ErrorKind::Image, "target: " + std::to_string(target.shape(1)) + "x" +
                                          std::to_string(target.shape(0)) + ", the glyph's frame " +
                                          std::to_string(s.render_size) + "x" +
                                          std::to_string(s.render_size));
    PythonProgress progress(progress_fn);
    std::function<void(const EditProgress&)> report;
    if (progress)
        report = [&progress](const EditProgress& p) {
            progress.report(p, "at iteration " + std::to_string(p.iteration) + " of " +
                                   std::to_string(p.iterations));
        };
    std::vector<float> render;
    const EditResult r = progress.run([&] {
        Device& d = python::device(spec_of(device));
        std::lock_guard<std::mutex> hold(d.lock);
        EditResult result = edit_glyph(d.runtime, edited, glyph, values, s, report);
        if (s.mode == EditMode::Texture)
            render = render_edited_texture(d.runtime, edited, result.texture, s);
        return result;
    });
    EditOutcome out;
    if (s.mode == EditMode::Cache)
        out.pack = py::cast(Pack{std::make_shared<const NocPack>(std::move(edited)), pack.path});
    else
        out.render = to_array(std::move(render), {s.render_size, s.render_size});
    out.psnr_before = r.psnr_before;
    out.psnr_after = r.psnr_after;
    out.first_loss = r.first_loss;
    out.last_loss = r.last_loss;
    out.seconds = r.seconds;
    out.seconds_per_step = r.seconds_per_step;
    return out;
}

Pack run_refine(const Pack& pack, RefineOptions options, const std::string& target,
                const std::optional<std::string>& font_path,
                const std::optional<std::string>& device,
                const std::optional<py::function>& progress_fn) {
    if (target != "coverage" && target != "sdf")
        throw Error(ErrorKind::InvalidArgument,
                    "target '" + target + "' is not one of coverage, sdf");
    options.image.target = target == "sdf" ? ImageTarget::ExactSdf : ImageTarget::Coverage;
    const std::string font_option = font_path ? checked_path(*font_path, "font") : std::string();
    PythonProgress progress(progress_fn);
    return progress.run([&] {
        if (font_option.empty() && pack.pack->font_file.empty() && pack.path.empty())
            throw Error(ErrorKind::FileNotFound,
                        "the pack was baked without its font (embed_font=False); pass font=");
        const FontFace font = open_pack_font_face(
            *pack.pack, pack.path, find_pack_font(*pack.pack, pack.path, font_option));
        Device& d = python::device(spec_of(device));
        std::lock_guard<std::mutex> hold(d.lock);
        NocPack refined =
            refine_pack(d.runtime, *pack.pack, font, options, bake_progress(progress));
        return Pack{std::make_shared<const NocPack>(std::move(refined)), pack.path};
    });
}

} // namespace

void bind_feedback(py::module_& m) {
    py::class_<EditProgress>(m, "EditProgress",
                             "where an edit is: what its progress callable "
                             "receives")
        .def_readonly("iteration", &EditProgress::iteration)
        .def_readonly("iterations", &EditProgress::iterations)
        .def_readonly("loss", &EditProgress::loss)
        .def_readonly("image_loss", &EditProgress::image_loss)
        .def_readonly("rec_loss", &EditProgress::rec_loss)
        .def_readonly("anchor_loss", &EditProgress::anchor_loss)
        .def_readonly("elapsed_seconds", &EditProgress::elapsed_s);

    py::class_<EditOutcome>(m, "EditResult", "what noc.edit returns")
        .def_readonly("pack", &EditOutcome::pack, "cache mode: the edited Pack (else None)")
        .def_readonly("render", &EditOutcome::render,
                      "texture mode: float32 (512, 512), the edited render (else None)")
        .def_readonly("psnr_before", &EditOutcome::psnr_before)
        .def_readonly("psnr_after", &EditOutcome::psnr_after)
        .def_readonly("first_loss", &EditOutcome::first_loss)
        .def_readonly("last_loss", &EditOutcome::last_loss)
        .def_readonly("seconds", &EditOutcome::seconds)
        .def_readonly("seconds_per_step", &EditOutcome::seconds_per_step);

    const EditSettings e;
    m.def(
        "edit",
        [](const Pack& pack, const py::array& target, const std::optional<std::string>& ch,
           const std::optional<long>& glyph, const std::string& mode, int iterations,
           double image_weight, double rec_weight, double anchor_weight, double lr, int grid,
           const std::optional<std::string>& device, const std::optional<py::function>& progress) {
            EditSettings s;
            s.iterations = iterations;
            s.image_weight = image_weight;
            s.rec_weight = rec_weight;
            s.anchor_weight = anchor_weight;
            s.lr = lr;
            s.grid = grid;
            return run_edit(pack, target, ch, glyph, s, mode, device, progress);
        },
        py::arg("pack"), py::arg("target"), py::arg("char") = py::none(),
        py::arg("glyph") = py::none(), py::arg("mode") = "cache",
        py::arg("iterations") = e.iterations, py::arg("image_weight") = e.image_weight,
        py::arg("rec_weight") = e.rec_weight, py::arg("anchor_weight") = e.anchor_weight,
        py::arg("lr") = e.lr, py::arg("grid") = e.grid, py::arg("device") = py::none(),
        py::arg("progress") = py::none(),
        "fine-tunes one glyph (char= or glyph= index) so that its render matches `target`, a "
        "512x512 grayscale array (uint8, uint16 or float, 1 = ink) in the frame noc eval renders "
        "it in, as noc edit --target does; mode 'cache' edits the model (EditResult.pack), "
        "'texture' the texels (EditResult.render); progress(noc.EditProgress) as bake's");

    RefineOptions r;
    r.image.iterations = 1000; // noc refine's
    const ImagePhaseSettings& im = r.image;
    m.def(
        "refine",
        [](const Pack& pack, int iterations, double weight, double edge_weight, double edge_texels,
           double lr, double pixels, int size, int random_sizes, const std::string& target,
           int group, const std::optional<std::string>& font,
           const std::optional<std::string>& device, const std::optional<py::function>& progress) {
            RefineOptions o;
            o.image.iterations = iterations;
            o.image.weight = weight;
            o.image.edge_weight = edge_weight;
            o.image.edge_texels = edge_texels;
            o.image.lr = lr;
            o.image.frac_pixels = pixels;
            o.image.display_size = size;
            o.image.random_sizes = random_sizes;
            o.group = group;
            return run_refine(pack, o, target, font, device, progress);
        },
        py::arg("pack"), py::arg("iterations") = im.iterations, py::arg("weight") = im.weight,
        py::arg("edge_weight") = im.edge_weight, py::arg("edge_texels") = im.edge_texels,
        py::arg("lr") = im.lr, py::arg("pixels") = im.frac_pixels,
        py::arg("size") = im.display_size, py::arg("random_sizes") = im.random_sizes,
        py::arg("target") = "coverage", py::arg("group") = r.group, py::arg("font") = py::none(),
        py::arg("device") = py::none(), py::arg("progress") = py::none(),
        "the image phase on a baked pack, as noc refine runs it: a refined copy (font: the "
        "pack's embedded one unless given); progress(noc.BakeProgress) as bake's");
}

} // namespace noc::python
