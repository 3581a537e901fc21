// noc.atlas and noc.Atlas: an SDF glyph atlas of a pack (re-inferred) or a font (exact), its
// pages as NumPy arrays, its metadata as text, and its files as `noc atlas` writes them.
#include "noc/atlas/atlas_builder.hpp"
#include "noc/atlas/atlas_files.hpp"
#include "noc/atlas/atlas_metadata.hpp"
#include "noc/font/char_set.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/python/bindings.hpp"
#include "noc/runtime/errors.hpp"

#include <pybind11/stl.h>

#include <filesystem>

namespace noc::python {

namespace {

struct PyAtlas {
    std::shared_ptr<const Atlas> atlas;
};

YOrigin y_origin(const std::string& name) {
    if (name != "bottom" && name != "top")
        throw Error(ErrorKind::InvalidArgument, "yorigin '" + name + "' is not bottom or top");
    return name == "top" ? YOrigin::Top : YOrigin::Bottom;
}

// The pages' file names as noc atlas gives them for page 0 `image`.
std::vector<std::string> page_names(const Atlas& a, const std::string& image) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < a.layout.pages.size(); ++i)
        names.push_back(std::filesystem::path(atlas_page_path(image, i)).filename().string());
    return names;
}

AtlasFormat format_of(const std::optional<std::string>& format, const std::string& image) {
    std::string ext = std::filesystem::path(image).extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png" && ext != ".exr")
        throw Error(ErrorKind::InvalidArgument, "image: a .png or .exr file, not " + image);
    const std::string f = format ? *format : ext == ".exr" ? "exr" : "png8";
    if (f != "png8" && f != "png16" && f != "exr")
        throw Error(ErrorKind::InvalidArgument, "format takes png8, png16 or exr, not '" + f + "'");
    if ((f == "exr") != (ext == ".exr"))
        throw Error(ErrorKind::InvalidArgument, "format " + f + " does not match " + image);
    return f == "exr" ? AtlasFormat::Exr : f == "png16" ? AtlasFormat::Png16 : AtlasFormat::Png8;
}

PyAtlas make_atlas(const py::object& source, const std::optional<std::string>& chars_spec,
                   const AtlasOptions& options, const std::optional<std::string>& font_path,
                   int face, const std::string& backend, const std::optional<std::string>& device) {
    std::vector<char32_t> chars;
    if (chars_spec) {
        chars = parse_char_set(*chars_spec);
        if (chars.empty()) throw Error(ErrorKind::InvalidArgument, "chars is empty");
    }
    if (py::isinstance<Pack>(source)) {
        const Pack pack = source.cast<Pack>();
        const std::string font_option =
            font_path ? checked_path(*font_path, "font") : std::string();
        py::gil_scoped_release release;
        if (font_option.empty() && pack.pack->font_file.empty() && pack.path.empty())
            throw Error(ErrorKind::FileNotFound,
                        "the pack was baked without its font (embed_font=False); pass font=");
        const FontFace font = open_pack_font_face(
            *pack.pack, pack.path, find_pack_font(*pack.pack, pack.path, font_option), face);
        Device& d = device_of(device);
        std::lock_guard<std::mutex> hold(d.lock);
        return PyAtlas{std::make_shared<const Atlas>(
            atlas_from_pack(d.runtime, *pack.pack, font, chars, options,
                            parse_pool_backend(backend, d.runtime.info())))};
    }
    if (font_path) throw py::value_error("font= is for a Pack's atlas; give the font as source");
    const std::string path = checked_path(source.cast<std::string>(), "source");
    if (chars.empty()) chars = parse_char_set(" -~"); // printable ASCII, as noc atlas
    py::gil_scoped_release release;
    const FontFace font(path, face);
    Device& d = device_of(device);
    std::lock_guard<std::mutex> hold(d.lock);
    return PyAtlas{std::make_shared<const Atlas>(atlas_from_font(d.runtime, font, chars, options))};
}

} // namespace

void bind_atlas(py::module_& m) {
    py::class_<PyAtlas>(m, "Atlas", "an SDF glyph atlas: pages, layout, metrics and kerning")
        .def_property_readonly(
            "pages",
            [](const PyAtlas& a) {
                py::list out;
                for (std::size_t i = 0; i < a.atlas->layout.pages.size(); ++i) {
                    std::vector<float> v = a.atlas->images.pages[i];
                    const AtlasPage& page = a.atlas->layout.pages[i];
                    const int channels = a.atlas->images.channels;
                    out.append(channels == 1
                                   ? to_array(std::move(v), {page.height, page.width})
                                   : to_array(std::move(v), {page.height, page.width, channels}));
                }
                return out;
            },
            "float32 per page, top row first: (height, width) for sdf and psdf, (height, width, "
            "3) for msdf, (height, width, 4) for mtsdf; msdf-atlas-gen's encoding, 0.5 on the "
            "outline")
        .def_property_readonly("glyph_count",
                               [](const PyAtlas& a) { return a.atlas->layout.glyphs.size(); })
        .def_property_readonly("kerning_pairs",
                               [](const PyAtlas& a) { return a.atlas->kerning.size(); })
        .def(
            "json",
            [](const PyAtlas& a, const std::string& image, const std::string& yorigin) {
                return msdf_atlas_json(*a.atlas, y_origin(yorigin), page_names(*a.atlas, image));
            },
            py::arg("image") = "atlas.png", py::arg("yorigin") = "bottom",
            "msdf-atlas-gen's JSON, naming the pages as save(image) writes them")
        .def(
            "fnt",
            [](const PyAtlas& a, const std::string& image) {
                return bmfont_text(*a.atlas, page_names(*a.atlas, image));
            },
            py::arg("image") = "atlas.png", "BMFont text")
        .def(
            "bmfont_json",
            [](const PyAtlas& a, const std::string& image) {
                return bmfont_json(*a.atlas, page_names(*a.atlas, image));
            },
            py::arg("image") = "atlas.png", "BMFont JSON")
        .def(
            "save",
            [](const PyAtlas& a, const std::string& image, const std::optional<std::string>& json,
               const std::optional<std::string>& fnt,
               const std::optional<std::string>& bmfont_json_path,
               const std::optional<std::string>& format, const std::string& yorigin) {
                AtlasFileNames names;
                names.image = checked_path(image, "image");
                names.json = json ? checked_path(*json, "json") : std::string();
                names.fnt = fnt ? checked_path(*fnt, "fnt") : std::string();
                names.bmfont_json =
                    bmfont_json_path ? checked_path(*bmfont_json_path, "bmfont_json") : "";
                names.format = format_of(format, image);
                names.y_origin = y_origin(yorigin);
                py::gil_scoped_release release;
                AtlasOutputs files(names);
                files.write(*a.atlas);
            },
            py::arg("image"), py::arg("json") = py::none(), py::arg("fnt") = py::none(),
            py::arg("bmfont_json") = py::none(), py::arg("format") = py::none(),
            py::arg("yorigin") = "bottom",
            "writes the pages (image; page i > 0 beside it as <stem>-<i><ext>) and the metadata "
            "asked for, as noc atlas -o image --json ... does; format png8 (default for .png), "
            "png16 or exr")
        .def("__repr__", [](const PyAtlas& a) {
            return "<noc.Atlas " + std::to_string(a.atlas->layout.glyphs.size()) + " glyphs, " +
                   std::to_string(a.atlas->layout.pages.size()) + " page(s)>";
        });

    const AtlasOptions d;
    m.def(
        "atlas",
        [](const py::object& source, const std::optional<std::string>& chars, double size,
           double pxrange, int padding, int max_page, bool kerning,
           const std::optional<std::string>& font, int face, const std::string& backend,
           const std::optional<std::string>& device, const std::string& type) {
            AtlasOptions o;
            o.settings.type = parse_atlas_type(type);
            o.settings.size = size;
            o.settings.pxrange = pxrange;
            o.settings.padding = padding;
            o.settings.max_page = max_page;
            o.kerning = kerning;
            return make_atlas(source, chars, o, font, face, backend, device);
        },
        py::arg("source"), py::arg("chars") = py::none(), py::arg("size") = d.settings.size,
        py::arg("pxrange") = d.settings.pxrange, py::arg("padding") = d.settings.padding,
        py::arg("max_page") = d.settings.max_page, py::arg("kerning") = d.kerning,
        py::arg("font") = py::none(), py::arg("face") = 0, py::arg("backend") = "auto",
        py::arg("device") = py::none(), py::arg("type") = atlas_type_name(d.settings.type),
        "the atlas noc atlas makes of a Pack (its glyphs re-inferred; font: the pack's unless "
        "given) or of a font file (the exact SDF); chars: a pack's glyphs, a font's printable "
        "ASCII unless given; type: sdf, psdf, msdf or mtsdf, as noc atlas --type");
}

} // namespace noc::python
