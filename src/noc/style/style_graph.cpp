#include "noc/style/style_graph.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/style/bevel_limits.hpp"

#include <cmath>
#include <string>

namespace noc {

const char* node_kind_name(NodeKind k) {
    switch (k) {
    case NodeKind::Solid:
        return "solid";
    case NodeKind::LinearGradient:
        return "linear_gradient";
    case NodeKind::RadialGradient:
        return "radial_gradient";
    case NodeKind::ValueNoise:
        return "value_noise";
    case NodeKind::GradientNoise:
        return "gradient_noise";
    case NodeKind::Checker:
        return "checker";
    case NodeKind::Image:
        return "image";
    case NodeKind::Fill:
        return "fill";
    case NodeKind::Outline:
        return "outline";
    case NodeKind::OuterGlow:
        return "outer_glow";
    case NodeKind::InnerGlow:
        return "inner_glow";
    case NodeKind::DropShadow:
        return "drop_shadow";
    case NodeKind::InnerShadow:
        return "inner_shadow";
    case NodeKind::EdgeRamp:
        return "edge_ramp";
    case NodeKind::Bevel:
        return "bevel";
    }
    return "?";
}

bool is_fill_source(NodeKind k) {
    return k <= NodeKind::Image;
}

bool is_band(NodeKind k) {
    return k >= NodeKind::Fill && k <= NodeKind::InnerShadow;
}

const char* blend_mode_name(BlendMode m) {
    switch (m) {
    case BlendMode::Over:
        return "over";
    case BlendMode::Multiply:
        return "multiply";
    case BlendMode::Screen:
        return "screen";
    case BlendMode::Add:
        return "add";
    }
    return "?";
}

namespace {

bool finite(float x) {
    return std::isfinite(x);
}

void check_color(const float* c, const std::string& where, const char* what) {
    for (int i = 0; i < 4; ++i)
        if (!(c[i] >= 0 && c[i] <= 1))
            throw Error(ErrorKind::InvalidArgument,
                        where + ": " + what + " must have components in [0, 1]");
}

void check_length(const StyleLength& l, const std::string& where, const char* what,
                  bool signed_ok) {
    const float limit = l.unit == StyleUnit::Em ? kMaxStyleEms : kMaxStylePixels;
    const float v = signed_ok ? std::fabs(l.value) : l.value;
    if (!(v >= 0 && v <= limit)) {
        const std::string l_s = std::to_string(int(limit));
        throw Error(ErrorKind::InvalidArgument,
                    where + ": " + what + " must be in [" + (signed_ok ? "-" + l_s : "0") + ", " +
                        l_s + (l.unit == StyleUnit::Em ? "] em" : "] pixels"));
    }
}

} // namespace

void StyleGraph::validate() const {
    const std::string graph = name.empty() ? std::string("style") : name;
    auto bad = [&](const std::string& where, const std::string& what) {
        throw Error(ErrorKind::InvalidArgument, graph + ": " + where + ": " + what);
    };
    if (layers.size() > std::size_t(kMaxStyleLayers))
        bad("layers", "more than " + std::to_string(kMaxStyleLayers));
    if (images.size() > std::size_t(kMaxStyleImages))
        bad("images", "more than " + std::to_string(kMaxStyleImages));
    for (const StyleImage& im : images)
        if (im.width < 1 || im.height < 1 || im.width > kMaxStyleImageSide ||
            im.height > kMaxStyleImageSide ||
            im.rgba.size() != std::size_t(im.width) * std::size_t(im.height) * 4)
            bad("image " + im.name, "its size is out of range or does not match its pixels");
    for (std::size_t li = 0; li < layers.size(); ++li) {
        const StyleLayer& layer = layers[li];
        const std::string lw = "layer " + std::to_string(li + 1);
        if (!(layer.opacity >= 0 && layer.opacity <= 1)) bad(lw, "opacity must be in [0, 1]");
        if (layer.nodes.size() > std::size_t(kMaxLayerNodes))
            bad(lw, "more than " + std::to_string(kMaxLayerNodes) + " nodes");
        for (std::size_t ni = 0; ni < layer.nodes.size(); ++ni) {
            const StyleNode& n = layer.nodes[ni];
            const std::string where = graph + ": " + lw + ", node " + std::to_string(ni + 1) +
                                      " (" + node_kind_name(n.kind) + ")";
            check_color(n.color, where, "color");
            check_color(n.color2, where, "color2");
            if (n.stops.size() > std::size_t(kMaxColorStops))
                throw Error(ErrorKind::InvalidArgument,
                            where + ": more than " + std::to_string(kMaxColorStops) + " stops");
            for (std::size_t s = 0; s < n.stops.size(); ++s) {
                check_color(n.stops[s].color, where, "a stop's colour");
                if (!finite(n.stops[s].position) || std::fabs(n.stops[s].position) > 1e4f ||
                    (s > 0 && n.stops[s].position < n.stops[s - 1].position))
                    throw Error(ErrorKind::InvalidArgument,
                                where + ": stops must be finite and in increasing position");
            }
            const bool ramp = n.kind == NodeKind::LinearGradient ||
                              n.kind == NodeKind::RadialGradient ||
                              n.kind == NodeKind::ValueNoise || n.kind == NodeKind::GradientNoise ||
                              n.kind == NodeKind::EdgeRamp;
            if (ramp && n.stops.empty())
                throw Error(ErrorKind::InvalidArgument, where + ": needs at least one stop");
            for (float v : {n.scale[0], n.scale[1], n.offset[0], n.offset[1], n.rotation})
                if (!finite(v) || std::fabs(v) > 1e6f)
                    throw Error(ErrorKind::InvalidArgument,
                                where + ": scale, offset and rotation must be finite");
            if (n.kind == NodeKind::Image && (n.image < 0 || std::size_t(n.image) >= images.size()))
                throw Error(ErrorKind::InvalidArgument, where + ": names no image");
            if (n.kind != NodeKind::EdgeRamp) check_length(n.width, where, "its size", false);
            check_length(n.shift[0], where, "its offset", true);
            check_length(n.shift[1], where, "its offset", true);
            for (float v : n.light)
                if (!finite(v) || std::fabs(v) > 1e6f)
                    throw Error(ErrorKind::InvalidArgument, where + ": light must be finite");
            if (n.kind == NodeKind::Bevel &&
                (n.light[0] == 0 && n.light[1] == 0 && n.light[2] == 0))
                throw Error(ErrorKind::InvalidArgument, where + ": light must not be zero");
            if (!(n.ambient >= 0 && n.ambient <= kMaxBevelAmbient) ||
                !(n.specular >= 0 && n.specular <= kMaxBevelSpecular) ||
                !(n.shininess >= kMinBevelShininess && n.shininess <= kMaxBevelShininess))
                throw Error(ErrorKind::InvalidArgument,
                            where + ": ambient in [0, 1], specular in [0, 4], shininess in "
                                    "[1, 512]");
        }
    }
}

} // namespace noc
