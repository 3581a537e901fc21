// noc.Pack and noc.read_pack: a pack's glyphs, characters, model configuration, masks and
// parameters as Python values and NumPy arrays (copies: the pack stays as it was read).
#include "noc/python/bindings.hpp"

#include <pybind11/stl.h>

#include <optional>

namespace noc::python {

namespace {

// A Python str of UCS-4 code points (a code point Python refuses raises its ValueError).
py::str text_of(const std::u32string& s) {
    PyObject* text =
        PyUnicode_FromKindAndData(PyUnicode_4BYTE_KIND, s.data(), py::ssize_t(s.size()));
    if (!text) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(text);
}

py::object char_of(std::uint32_t codepoint) {
    if (codepoint == kNoCodepoint) return py::none();
    return text_of(std::u32string(1, char32_t(codepoint)));
}

py::dict config_dict(const ModelConfig& c) {
    py::dict d;
    d["levels"] = c.levels;
    d["features"] = c.features;
    d["base_resolution"] = c.base_resolution;
    d["per_level_scale"] = c.per_level_scale;
    d["log2_table_size"] = c.log2_table_size;
    d["hidden"] = c.hidden;
    d["hidden_layers"] = c.hidden_layers;
    d["parameters_per_glyph"] = c.total_params();
    return d;
}

py::list glyph_list(const NocPack& p) {
    py::list out;
    for (const PackGlyph& g : p.glyphs) {
        py::dict d;
        d["codepoint"] = g.codepoint == kNoCodepoint ? py::object(py::none())
                                                     : py::object(py::int_(g.codepoint));
        d["char"] = char_of(g.codepoint);
        d["glyph_index"] = g.glyph_index;
        d["advance"] = g.advance;
        d["bearing_x"] = g.bearing_x;
        d["bearing_y"] = g.bearing_y;
        d["width"] = g.width;
        d["height"] = g.height;
        d["fit"] = py::make_tuple(g.fit_scale, g.fit_offset_x, g.fit_offset_y);
        out.append(d);
    }
    return out;
}

py::str chars_of(const NocPack& p) {
    std::u32string s;
    for (const PackGlyph& g : p.glyphs)
        if (g.codepoint != kNoCodepoint) s.push_back(char32_t(g.codepoint));
    return text_of(s);
}

// Pack.from_arrays: `like` with the parameters and masks given (each as it was when None),
// checked as the writer checks a pack.
Pack with_arrays(
    const Pack& like,
    const std::optional<py::array_t<float, py::array::c_style | py::array::forcecast>>& params,
    const std::optional<py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>>&
        masks) {
    NocPack p = *like.pack;
    if (params) {
        if (params->ndim() != 1)
            throw py::value_error("params: a 1-D float32 array (the cache buffer layout)");
        p.params.assign(params->data(), params->data() + params->size());
    }
    if (masks) {
        const py::ssize_t g = py::ssize_t(p.glyphs.size()), s = py::ssize_t(p.texture_size);
        if (masks->ndim() != 3 || masks->shape(0) != g || masks->shape(1) != s ||
            masks->shape(2) != s)
            throw py::value_error("masks: a uint8 array of shape (" + std::to_string(g) + ", " +
                                  std::to_string(s) + ", " + std::to_string(s) + ")");
        p.masks.assign(masks->data(), masks->data() + masks->size());
    }
    check_nocpack(p, "Pack.from_arrays");
    return Pack{std::make_shared<const NocPack>(std::move(p)), like.path};
}

// noc.convert: the pack with its parameters stored otherwise (noc convert), its parameters
// those the written file holds (fp16 rounds each one).
Pack converted(const Pack& pack, const std::optional<std::string>& precision,
               std::optional<bool> compress) {
    NocPack p = *pack.pack;
    if (precision) p.storage.precision = parse_param_precision(*precision);
    if (compress) p.storage.compressed = *compress;
    p.params = stored_params(p.params, p.storage.precision);
    check_nocpack(p, "convert");
    return Pack{std::make_shared<const NocPack>(std::move(p)), pack.path};
}

} // namespace

void bind_pack(py::module_& m) {
    py::class_<Pack>(m, "Pack", "A baked font: one neural outline cache per glyph (.nocpack)")
        .def_property_readonly("glyph_count", [](const Pack& p) { return p.pack->glyphs.size(); })
        .def("__len__", [](const Pack& p) { return p.pack->glyphs.size(); })
        .def_property_readonly(
            "glyphs", [](const Pack& p) { return glyph_list(*p.pack); },
            "per glyph: codepoint (None for none), char, glyph_index, "
            "metrics in font units, fit (scale, offset x, offset y)")
        .def_property_readonly(
            "chars", [](const Pack& p) { return chars_of(*p.pack); },
            "the glyphs' characters in pack order (glyphs without one left out)")
        .def_property_readonly(
            "codepoints",
            [](const Pack& p) {
                std::vector<std::uint32_t> v;
                for (const PackGlyph& g : p.pack->glyphs)
                    v.push_back(g.codepoint);
                const py::ssize_t n = py::ssize_t(v.size());
                return to_array(std::move(v), {n});
            },
            "uint32 per glyph, 0xFFFFFFFF for a glyph without a code point")
        .def_property_readonly("config", [](const Pack& p) { return config_dict(p.pack->config); })
        .def_property_readonly(
            "params",
            [](const Pack& p) {
                std::vector<float> v = p.pack->params;
                const py::ssize_t n = py::ssize_t(v.size());
                return to_array(std::move(v), {n});
            },
            "float32: every glyph's model in the cache buffer layout (docs/design.md)")
        .def_property_readonly(
            "masks",
            [](const Pack& p) {
                std::vector<std::uint8_t> v = p.pack->masks;
                const py::ssize_t g = py::ssize_t(p.pack->glyphs.size()),
                                  s = py::ssize_t(p.pack->texture_size);
                return to_array(std::move(v), {g, s, s});
            },
            "uint8 (glyphs, S, S): 0 exterior, 1 band, 2 interior, top row first")
        .def_property_readonly(
            "storage", [](const Pack& p) { return param_storage_name(p.pack->storage); },
            "how save() stores the parameters: fp32, fp16, fp32+zlib or fp16+zlib")
        .def_static("from_arrays", &with_arrays, py::arg("like"), py::arg("params") = py::none(),
                    py::arg("masks") = py::none(),
                    "a copy of `like` with these parameters (float32, the cache buffer layout, "
                    "as Pack.params) and masks (uint8 (glyphs, S, S), as Pack.masks), checked "
                    "as save() checks a pack")
        .def_property_readonly("texture_size", [](const Pack& p) { return p.pack->texture_size; })
        .def_property_readonly("spread", [](const Pack& p) { return p.pack->spread; })
        .def_property_readonly("units_per_em", [](const Pack& p) { return p.pack->units_per_em; })
        .def_property_readonly("font_name", [](const Pack& p) { return p.pack->font_name; })
        .def_property_readonly("font_family", [](const Pack& p) { return p.pack->font_family; })
        .def_property_readonly("embeds_font",
                               [](const Pack& p) { return !p.pack->font_file.empty(); })
        .def(
            "save",
            [](const Pack& p, const std::string& path) {
                checked_path(path, "path");
                py::gil_scoped_release release;
                write_nocpack(path, *p.pack);
            },
            py::arg("path"), "writes the pack atomically (a temporary file, then a rename)")
        .def("__repr__", [](const Pack& p) {
            return "<noc.Pack " + p.pack->font_name + ": " + std::to_string(p.pack->glyphs.size()) +
                   " glyphs, " + std::to_string(p.pack->texture_size) + "x" +
                   std::to_string(p.pack->texture_size) + ">";
        });

    m.def("convert", &converted, py::arg("pack"), py::arg("precision") = py::none(),
          py::arg("compress") = py::none(),
          "the pack with its parameters stored otherwise, as noc convert writes it: precision "
          "'fp32' or 'fp16' (rounds each parameter), compress True (zlib) or False; None keeps "
          "what the pack has. Nothing is retrained.");

    m.def(
        "read_pack",
        [](const std::string& path) {
            checked_path(path, "path");
            py::gil_scoped_release release;
            return Pack{std::make_shared<const NocPack>(read_nocpack(path)), path};
        },
        py::arg("path"), "reads and validates a .nocpack file");
}

} // namespace noc::python
