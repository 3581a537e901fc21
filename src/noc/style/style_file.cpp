#include "noc/style/style_file.hpp"

#include "noc/image/image_io.hpp"
#include "noc/runtime/bounded_file.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/text_checks.hpp"
#include "noc/style/bevel_limits.hpp"
#include "noc/style/style_codegen.hpp"
#include "noc/style/style_json.hpp"
#include "noc/style/style_schema.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace noc {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string quoted(const std::string& s) {
    return "'" + printable(s) + "'";
}

struct NodeType {
    const char* name;
    NodeKind kind;
};

constexpr NodeType kNodeTypes[] = {
    {"solid", NodeKind::Solid},
    {"linear_gradient", NodeKind::LinearGradient},
    {"radial_gradient", NodeKind::RadialGradient},
    {"value_noise", NodeKind::ValueNoise},
    {"gradient_noise", NodeKind::GradientNoise},
    {"checker", NodeKind::Checker},
    {"image", NodeKind::Image},
    {"fill", NodeKind::Fill},
    {"outline", NodeKind::Outline},
    {"outer_glow", NodeKind::OuterGlow},
    {"inner_glow", NodeKind::InnerGlow},
    {"drop_shadow", NodeKind::DropShadow},
    {"inner_shadow", NodeKind::InnerShadow},
    {"edge_ramp", NodeKind::EdgeRamp},
    {"bevel", NodeKind::Bevel},
};

// The parameters a node of `kind` takes besides "type" (and comments), with their JSON types,
// ranges and defaults: the reader's key check and the schema (style_schema_json, which the
// studio's controls are made from) both come from this table, and the ranges are
// StyleGraph::validate's own constants.
struct ParamSpec {
    const char* key;
    const char* type;        // color, stops, file, length, offset (2 signed lengths), unit, number,
                             // scale (a number or 2), vec2, vec3, seed, space
    double min = 0, max = 0; // what the reader and StyleGraph::validate accept (lengths: px)
    double value = 0;        // the default (lengths: pixels)
    double lo = 0, hi = 0;   // a slider's range within [min, max] (0, 0: min and max)
};

std::vector<ParamSpec> own_params(NodeKind kind) {
    switch (kind) {
    case NodeKind::Solid:
        return {{"color", "color"}};
    case NodeKind::LinearGradient:
    case NodeKind::RadialGradient:
    case NodeKind::ValueNoise:
    case NodeKind::GradientNoise:
        return {{"stops", "stops"}};
    case NodeKind::Checker:
        return {{"color", "color"}, {"color2", "color"}};
    case NodeKind::Image:
        return {{"file", "file"}};
    case NodeKind::Fill:
        return {};
    case NodeKind::Outline:
        return {{"width", "length", 0, kMaxStylePixels, 2, 0, 32}};
    case NodeKind::OuterGlow:
    case NodeKind::InnerGlow:
        return {{"radius", "length", 0, kMaxStylePixels, 4, 0, 64}};
    case NodeKind::DropShadow:
    case NodeKind::InnerShadow:
        return {{"offset", "offset", -kMaxStylePixels, kMaxStylePixels, 0, -32, 32},
                {"softness", "length", 0, kMaxStylePixels, 1, 0, 32}};
    case NodeKind::EdgeRamp:
        return {{"stops", "stops"}, {"unit", "unit"}};
    case NodeKind::Bevel:
        return {{"depth", "length", 0, kMaxStylePixels, 3, 0, 32},
                {"light", "vec3", -1e6, 1e6, 0, -2, 2},
                {"ambient", "number", 0, kMaxBevelAmbient, 0.3},
                {"specular", "number", 0, kMaxBevelSpecular, 0.5},
                {"shininess", "number", kMinBevelShininess, kMaxBevelShininess, 16}};
    }
    return {};
}

std::vector<ParamSpec> node_params(NodeKind kind) {
    std::vector<ParamSpec> p = own_params(kind);
    if (is_fill_source(kind)) {
        p.push_back({"space", "space"});
        p.push_back({"scale", "scale", -1e6, 1e6, 1, 0, 16});
        p.push_back({"offset", "vec2", -1e6, 1e6, 0, -1, 1});
        p.push_back({"rotation", "number", -1e6, 1e6, 0, -180, 180});
        p.push_back({"seed", "seed", 0, 4294967295.0, 0, 0, 1000});
    }
    return p;
}

std::vector<std::string> node_keys(NodeKind kind) {
    std::vector<std::string> keys;
    for (const ParamSpec& p : node_params(kind))
        keys.push_back(p.key);
    return keys;
}

std::string joined(const std::vector<std::string>& words) {
    std::string s;
    for (const std::string& w : words)
        s += (s.empty() ? "" : ", ") + w;
    return s;
}

bool is_comment_key(const std::string& key) {
    return key == "$comment" || key == "comment";
}

// A PNG's size from its header, so that an image too large is refused before it is decoded;
// false for other formats (read_image bounds those itself).
bool png_size(const std::string& path, std::uint32_t& width, std::uint32_t& height) {
    unsigned char h[24] = {};
    std::ifstream in(path, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return false;
    static const unsigned char sig[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (!std::equal(sig, sig + 8, h) || !std::equal(h + 12, h + 16, "IHDR")) return false;
    auto be32 = [](const unsigned char* p) {
        return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
               std::uint32_t(p[3]);
    };
    width = be32(h + 16);
    height = be32(h + 20);
    return true;
}

// Straight RGBA in [0, 1] from 1 (gray), 2 (gray, alpha), 3 (RGB) or 4 (RGBA) channels.
std::vector<float> to_rgba(const ImageData& im) {
    const std::size_t n = std::size_t(im.width) * std::size_t(im.height);
    std::vector<float> rgba(n * 4);
    auto clamp01 = [](float v) { return v >= 0 ? (v <= 1 ? v : 1.0f) : 0.0f; }; // NaN to 0
    const int c = im.channels;
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = &im.pixels[i * std::size_t(c)];
        float* q = &rgba[i * 4];
        const bool gray = c <= 2;
        q[0] = clamp01(p[0]);
        q[1] = clamp01(gray ? p[0] : p[1]);
        q[2] = clamp01(gray ? p[0] : p[2]);
        q[3] = c == 2 ? clamp01(p[1]) : c == 4 ? clamp01(p[3]) : 1.0f;
    }
    return rgba;
}

// Builds the graph from the parsed document; `where` strings name the place ("layer 2, node 1
// (outline)") in every message.
class StyleReader {
  public:
    StyleReader(std::string name, std::string base_dir)
        : name_(std::move(name)), base_dir_(std::move(base_dir)) {
        graph_.name = name_;
    }

    StyleGraph read(const json& doc) {
        if (!doc.is_object()) fail("", "the top level must be an object with \"layers\"");
        check_keys(doc, "", {"layers", "name"});
        if (const json* n = find(doc, "name"); n && !n->is_string())
            fail("", "'name' must be a string");
        const json* layers = find(doc, "layers");
        if (!layers) fail("", "missing key 'layers'");
        if (!layers->is_array()) fail("", "'layers' must be an array");
        if (layers->size() > std::size_t(kMaxStyleLayers))
            fail("", "more than " + std::to_string(kMaxStyleLayers) + " layers");
        graph_.layers.reserve(layers->size());
        for (std::size_t i = 0; i < layers->size(); ++i)
            graph_.layers.push_back(read_layer((*layers)[i], "layer " + std::to_string(i + 1)));
        return std::move(graph_);
    }

  private:
    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw Error(ErrorKind::InvalidArgument,
                    name_ + ": " + (where.empty() ? "" : where + ": ") + what);
    }

    static const json* find(const json& obj, const char* key) {
        const auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }

    // Every key of `obj` is in `allowed` or a comment (a string, ignored).
    void check_keys(const json& obj, const std::string& where,
                    const std::vector<std::string>& allowed) const {
        for (auto it = obj.begin(); it != obj.end(); ++it) {
            const std::string& key = it.key();
            if (is_comment_key(key)) {
                if (!it->is_string()) fail(where, quoted(key) + " must be a string");
            } else if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
                fail(where, "unknown key " + quoted(key) +
                                (allowed.empty() ? " (it takes none)"
                                                 : " (it takes " + joined(allowed) + ")"));
            }
        }
    }

    // A finite number that fits a float.
    float number(const json& v, const std::string& where, const std::string& key) const {
        if (!v.is_number()) fail(where, quoted(key) + " must be a number");
        const double d = v.get<double>();
        if (!(std::fabs(d) <= double(std::numeric_limits<float>::max())))
            fail(where, quoted(key) + " must be a finite number within a float's range");
        return static_cast<float>(d);
    }

    // An array of exactly `n` numbers.
    void numbers(const json& v, const std::string& where, const std::string& key, float* out,
                 std::size_t n) const {
        if (!v.is_array() || v.size() != n)
            fail(where, quoted(key) + " must be an array of " + std::to_string(n) + " numbers");
        for (std::size_t i = 0; i < n; ++i)
            out[i] = number(v[i], where, key);
    }

    void color(const json& v, const std::string& where, const std::string& key,
               float out[4]) const {
        const std::string expected = quoted(key) +
                                     " must be a string \"#RRGGBB\" / \"#RRGGBBAA\" or an array "
                                     "of 3 or 4 numbers in [0, 1]";
        out[3] = 1;
        if (v.is_string()) {
            const std::string& s = v.get_ref<const std::string&>();
            if ((s.size() != 7 && s.size() != 9) || s[0] != '#') fail(where, expected);
            for (std::size_t c = 0; c < (s.size() - 1) / 2; ++c) {
                unsigned byte = 0;
                const char* first = s.data() + 1 + 2 * c;
                const auto r = std::from_chars(first, first + 2, byte, 16);
                if (r.ec != std::errc() || r.ptr != first + 2) fail(where, expected);
                out[c] = static_cast<float>(byte) / 255.0f;
            }
            return;
        }
        if (!v.is_array() || v.size() < 3 || v.size() > 4) fail(where, expected);
        for (std::size_t c = 0; c < v.size(); ++c) {
            if (!v[c].is_number()) fail(where, expected);
            const double d = v[c].get<double>();
            if (!(d >= 0 && d <= 1)) fail(where, quoted(key) + " must have components in [0, 1]");
            out[c] = static_cast<float>(d);
        }
    }

    // A number (pixels) or a string "2px", "2.5 px", "0.05em".
    StyleLength length(const json& v, const std::string& where, const std::string& key) const {
        const std::string expected =
            quoted(key) + " must be a number or a string like \"2px\" / \"0.05em\"";
        StyleLength l;
        if (v.is_number()) {
            l.value = number(v, where, key);
            return l;
        }
        if (!v.is_string()) fail(where, expected);
        const std::string& s = v.get_ref<const std::string&>();
        double d = 0;
        const char* end = s.data() + s.size();
        // from_chars: no locale, no leading '+' or spaces, no hex.
        const auto r = std::from_chars(s.data(), end, d, std::chars_format::general);
        if (r.ec != std::errc() || !(std::fabs(d) <= double(std::numeric_limits<float>::max())))
            fail(where, expected);
        std::string unit(r.ptr, end);
        unit.erase(0, unit.find_first_not_of(' '));
        if (unit == "px")
            l.unit = StyleUnit::Pixels;
        else if (unit == "em")
            l.unit = StyleUnit::Em;
        else
            fail(where, expected);
        l.value = static_cast<float>(d);
        return l;
    }

    // One of `names`, as its index.
    int choice(const json& v, const std::string& where, const std::string& key,
               const std::vector<std::string>& names) const {
        if (v.is_string()) {
            const auto it = std::find(names.begin(), names.end(), v.get_ref<const std::string&>());
            if (it != names.end()) return int(it - names.begin());
        }
        fail(where, quoted(key) + " must be one of " + joined(names));
    }

    std::vector<ColorStop> stops(const json& v, const std::string& where) const {
        if (!v.is_array() || v.empty())
            fail(where, "'stops' must be a non-empty array of [position, colour] or "
                        "{\"at\": position, \"color\": colour}");
        if (v.size() > std::size_t(kMaxColorStops))
            fail(where, "more than " + std::to_string(kMaxColorStops) + " stops");
        std::vector<ColorStop> out(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) {
            const json& s = v[i];
            const std::string sw = where + ", stop " + std::to_string(i + 1);
            if (s.is_array() && s.size() == 2) {
                out[i].position = number(s[0], sw, "position");
                color(s[1], sw, "color", out[i].color);
            } else if (s.is_object()) {
                check_keys(s, sw, {"at", "color"});
                const json* at = find(s, "at");
                const json* c = find(s, "color");
                if (!at || !c) fail(sw, "needs 'at' and 'color'");
                out[i].position = number(*at, sw, "at");
                color(*c, sw, "color", out[i].color);
            } else {
                fail(sw, "must be [position, colour] or {\"at\": position, \"color\": colour}");
            }
        }
        return out;
    }

    StyleLayer read_layer(const json& v, const std::string& where) {
        if (!v.is_object()) fail(where, "must be an object");
        check_keys(v, where, {"blend", "opacity", "nodes"});
        StyleLayer layer;
        if (const json* b = find(v, "blend"))
            layer.blend =
                BlendMode(choice(*b, where, "blend", {"over", "multiply", "screen", "add"}));
        if (const json* o = find(v, "opacity")) layer.opacity = number(*o, where, "opacity");
        const json* nodes = find(v, "nodes");
        if (!nodes) fail(where, "missing key 'nodes'");
        if (!nodes->is_array()) fail(where, "'nodes' must be an array");
        if (nodes->size() > std::size_t(kMaxLayerNodes))
            fail(where, "more than " + std::to_string(kMaxLayerNodes) + " nodes");
        layer.nodes.reserve(nodes->size());
        for (std::size_t i = 0; i < nodes->size(); ++i)
            layer.nodes.push_back(
                read_node((*nodes)[i], where + ", node " + std::to_string(i + 1)));
        return layer;
    }

    NodeKind node_kind(const json& v, const std::string& where) const {
        if (!v.is_object()) fail(where, "must be an object with a \"type\"");
        const json* t = find(v, "type");
        if (!t) fail(where, "missing key 'type'");
        if (!t->is_string()) fail(where, "'type' must be a string");
        const std::string& type = t->get_ref<const std::string&>();
        for (const NodeType& nt : kNodeTypes)
            if (type == nt.name) return nt.kind;
        std::vector<std::string> names;
        for (const NodeType& nt : kNodeTypes)
            names.push_back(nt.name);
        fail(where, "unknown node type " + quoted(type) + " (one of " + joined(names) + ")");
    }

    StyleNode read_node(const json& v, const std::string& node_where) {
        StyleNode n;
        n.kind = node_kind(v, node_where);
        const std::string where = node_where + " (" + node_kind_name(n.kind) + ")";
        n.label = where;
        std::vector<std::string> keys = node_keys(n.kind);
        keys.insert(keys.begin(), "type");
        check_keys(v, where, keys);
        auto required = [&](const char* key) -> const json& {
            const json* k = find(v, key);
            if (!k) fail(where, std::string("missing key '") + key + "'");
            return *k;
        };
        if (is_fill_source(n.kind)) read_transform(v, where, n);
        switch (n.kind) {
        case NodeKind::Solid:
            if (const json* c = find(v, "color")) color(*c, where, "color", n.color);
            break;
        case NodeKind::LinearGradient:
        case NodeKind::RadialGradient:
        case NodeKind::ValueNoise:
        case NodeKind::GradientNoise:
            n.stops = stops(required("stops"), where);
            break;
        case NodeKind::Checker:
            if (const json* c = find(v, "color")) color(*c, where, "color", n.color);
            if (const json* c = find(v, "color2")) color(*c, where, "color2", n.color2);
            break;
        case NodeKind::Image:
            n.image = image(required("file"), where);
            break;
        case NodeKind::Fill:
            break;
        case NodeKind::Outline:
            n.width = length(required("width"), where, "width");
            break;
        case NodeKind::OuterGlow:
        case NodeKind::InnerGlow:
            n.width = length(required("radius"), where, "radius");
            break;
        case NodeKind::DropShadow:
        case NodeKind::InnerShadow:
            read_shadow(v, where, n);
            break;
        case NodeKind::EdgeRamp:
            n.stops = stops(required("stops"), where);
            if (const json* u = find(v, "unit"))
                n.width.unit = StyleUnit(choice(*u, where, "unit", {"px", "em"}));
            break;
        case NodeKind::Bevel:
            read_bevel(v, where, n);
            break;
        }
        return n;
    }

    void read_transform(const json& v, const std::string& where, StyleNode& n) const {
        if (const json* s = find(v, "space"))
            n.space = FillSpace(choice(*s, where, "space", {"glyph", "screen"}));
        if (const json* s = find(v, "scale")) {
            if (s->is_number())
                n.scale[0] = n.scale[1] = number(*s, where, "scale");
            else if (s->is_array())
                numbers(*s, where, "scale", n.scale, 2);
            else
                fail(where, "'scale' must be a number or an array of 2 numbers");
        }
        if (const json* o = find(v, "offset")) numbers(*o, where, "offset", n.offset, 2);
        if (const json* r = find(v, "rotation")) n.rotation = number(*r, where, "rotation");
        if (const json* s = find(v, "seed")) n.seed = seed(*s, where);
    }

    std::uint32_t seed(const json& v, const std::string& where) const {
        const char* expected = "'seed' must be an integer in [0, 4294967295]";
        if (v.is_number_unsigned()) {
            const auto u = v.get<std::uint64_t>();
            if (u > 0xFFFFFFFFu) fail(where, expected);
            return std::uint32_t(u);
        }
        // A whole float ("7.0") is taken; negative integers and fractions are not.
        if (v.is_number_float()) {
            const double d = v.get<double>();
            if (d >= 0 && d <= 4294967295.0 && d == std::floor(d)) return std::uint32_t(d);
        }
        fail(where, expected);
    }

    void read_shadow(const json& v, const std::string& where, StyleNode& n) const {
        if (const json* o = find(v, "offset")) {
            if (!o->is_array() || o->size() != 2)
                fail(where, "'offset' must be an array of 2 lengths [right, down]");
            n.shift[0] = length((*o)[0], where, "offset");
            n.shift[1] = length((*o)[1], where, "offset");
        }
        n.width = StyleLength{1, StyleUnit::Pixels};
        if (const json* s = find(v, "softness")) n.width = length(*s, where, "softness");
    }

    void read_bevel(const json& v, const std::string& where, StyleNode& n) const {
        n.width = StyleLength{3, StyleUnit::Pixels};
        if (const json* d = find(v, "depth")) n.width = length(*d, where, "depth");
        if (const json* l = find(v, "light")) numbers(*l, where, "light", n.light, 3);
        if (const json* a = find(v, "ambient")) n.ambient = number(*a, where, "ambient");
        if (const json* s = find(v, "specular")) n.specular = number(*s, where, "specular");
        if (const json* s = find(v, "shininess")) n.shininess = number(*s, where, "shininess");
    }

    // The index in graph_.images of the image `v` names, reading it the first time.
    int image(const json& v, const std::string& where) {
        if (!v.is_string() || v.get_ref<const std::string&>().empty())
            fail(where, "'file' must be a path (a string)");
        const std::string& file = v.get_ref<const std::string&>();
        fs::path p = fs::u8path(file);
        if (p.is_relative() && !base_dir_.empty()) p = fs::u8path(base_dir_) / p;
        const std::string path = p.lexically_normal().string();
        if (const auto it = image_index_.find(path); it != image_index_.end()) return it->second;
        if (graph_.images.size() >= std::size_t(kMaxStyleImages))
            fail(where, "more than " + std::to_string(kMaxStyleImages) + " images");
        const std::string cannot = "cannot read image " + quoted(file) + ": ";
        std::error_code ec;
        if (!fs::exists(path, ec))
            throw Error(ErrorKind::FileNotFound,
                        name_ + ": " + where + ": " + cannot + printable(path) + " not found");
        // Not a FIFO or a device, whose open or read would block forever.
        if (!fs::is_regular_file(path, ec))
            fail(where, cannot + printable(path) + " is not a regular file");
        const std::string side =
            "the image is larger than " + std::to_string(kMaxStyleImageSide) + " pixels a side";
        std::uint32_t w = 0, h = 0;
        if (png_size(path, w, h) &&
            (w > std::uint32_t(kMaxStyleImageSide) || h > std::uint32_t(kMaxStyleImageSide)))
            fail(where, cannot + side);
        ImageData data;
        try {
            data = read_image(path);
        } catch (const Error& e) {
            throw Error(e.kind(), name_ + ": " + where + ": " + cannot + e.what());
        }
        if (data.width > kMaxStyleImageSide || data.height > kMaxStyleImageSide)
            fail(where, cannot + side);
        if (data.width < 1 || data.height < 1 || data.channels < 1 || data.channels > 4 ||
            data.pixels.size() != std::size_t(data.width) * data.height * data.channels)
            fail(where, cannot + "unexpected image layout");
        StyleImage im;
        im.name = file;
        im.path = path;
        im.width = data.width;
        im.height = data.height;
        im.rgba = to_rgba(data);
        graph_.images.push_back(std::move(im));
        const int index = int(graph_.images.size()) - 1;
        image_index_.emplace(path, index);
        return index;
    }

    std::string name_, base_dir_;
    StyleGraph graph_;
    std::map<std::string, int> image_index_; // by the path read
};

} // namespace

StyleGraph parse_style(const std::string& json_text, const std::string& name,
                       const std::string& base_dir) {
    const std::string label = name.empty() ? std::string("style") : name;
    if (json_text.size() > kMaxStyleFileBytes)
        throw Error(ErrorKind::InvalidArgument, label + ": style file larger than " +
                                                    std::to_string(kMaxStyleFileBytes) + " bytes");
    const json doc = parse_bounded_json(json_text, label);
    StyleGraph graph = StyleReader(label, base_dir).read(doc);
    graph.validate();
    check_style_code_size(graph, label); // counts and lengths bound nothing of its build time
    return graph;
}

std::string style_schema_json() {
    json kinds = json::array();
    for (const NodeType& nt : kNodeTypes) {
        json params = json::array();
        for (const ParamSpec& p : node_params(nt.kind)) {
            const std::string type = p.type;
            const std::string key = p.key;
            // What read_node takes with required(): ramps' stops, an image's file, an outline's
            // width and a glow's radius.
            const bool required =
                type == "stops" || type == "file" || key == "width" || key == "radius";
            json q = {{"key", p.key}, {"type", p.type}, {"required", required}};
            if (type == "number" || type == "length" || type == "offset" || type == "scale" ||
                type == "vec2" || type == "vec3" || type == "seed")
                q.update({{"min", p.min},
                          {"max", p.max},
                          {"default", p.value},
                          {"slider", {p.lo == p.hi ? p.min : p.lo, p.lo == p.hi ? p.max : p.hi}}});
            if (type == "length" || type == "offset") q.update({{"max_em", double(kMaxStyleEms)}});
            if (type == "unit") q["values"] = {"px", "em"};
            if (type == "space") q["values"] = {"glyph", "screen"};
            params.push_back(std::move(q));
        }
        const char* role = is_fill_source(nt.kind)         ? "source"
                           : is_band(nt.kind)              ? "band"
                           : nt.kind == NodeKind::EdgeRamp ? "ramp"
                                                           : "light";
        kinds.push_back({{"type", nt.name}, {"role", role}, {"params", std::move(params)}});
    }
    json blends = json::array();
    for (BlendMode m : {BlendMode::Over, BlendMode::Multiply, BlendMode::Screen, BlendMode::Add})
        blends.push_back(blend_mode_name(m));
    json doc = {{"nodes", std::move(kinds)},
                {"blend", std::move(blends)},
                {"opacity", {{"min", 0}, {"max", 1}, {"default", 1}}},
                {"max_layers", kMaxStyleLayers},
                {"max_nodes", kMaxLayerNodes},
                {"max_stops", kMaxColorStops},
                {"max_images", kMaxStyleImages},
                {"max_bytes", kMaxStyleFileBytes}};
    return doc.dump();
}

StyleGraph read_style_file(const std::string& path) {
    const std::string text = read_bounded_file(path, kMaxStyleFileBytes, "style file");
    return parse_style(text, path, fs::u8path(path).parent_path().u8string());
}

} // namespace noc
