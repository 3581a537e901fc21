// Style files: every node type and key lands in the graph, the defaults, lengths, stops, images
// (read once, converted to RGBA), and one clear error naming the file and the place for every
// kind of bad input.
#include "noc/image/image_io.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/style/style_file.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace noc;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
    fs::path d = fs::temp_directory_path() / "noc-style-file";
    fs::create_directories(d);
    return d;
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

StyleGraph parse(const std::string& text) {
    return parse_style(text, "x.json", temp_dir().string());
}

// A graph of one layer holding `nodes` (JSON objects, comma-separated).
std::string one_layer(const std::string& nodes) {
    return R"({"layers": [{"nodes": [)" + nodes + "]}]}";
}

const StyleNode& only_node(const StyleGraph& g) {
    REQUIRE(g.layers.size() == 1);
    REQUIRE(g.layers[0].nodes.size() == 1);
    return g.layers[0].nodes[0];
}

StyleNode node_of(const std::string& node) {
    return only_node(parse(one_layer(node)));
}

void check_rgba(const float* c, float r, float g, float b, float a) {
    CHECK(c[0] == Approx(r).margin(1e-6));
    CHECK(c[1] == Approx(g).margin(1e-6));
    CHECK(c[2] == Approx(b).margin(1e-6));
    CHECK(c[3] == Approx(a).margin(1e-6));
}

ErrorKind kind_of(const std::string& text) {
    try {
        parse(text);
    } catch (const Error& e) {
        return e.kind();
    }
    FAIL("no error");
    return ErrorKind::Io;
}

} // namespace

TEST_CASE("style_file: every node type lands in the graph", "[style]") {
    const StyleGraph g = parse(R"({
      "$comment": "all of them",
      "name": "everything",
      "layers": [
        {"blend": "multiply", "opacity": 0.5, "comment": "fills", "nodes": [
          {"type": "solid", "color": "#FF800040"},
          {"type": "linear_gradient", "stops": [[0, "#000000"], [1, [1, 1, 1]]],
           "space": "screen", "scale": [2, 3], "offset": [4, 5], "rotation": 30},
          {"type": "radial_gradient", "stops": [[0.5, [0, 0, 1, 0.5]]], "scale": 2},
          {"type": "value_noise", "stops": [[0, "#000000"]], "seed": 7},
          {"type": "gradient_noise", "stops": [[0, "#000000"]], "seed": 4294967295},
          {"type": "checker", "color": [0.25, 0.5, 0.75], "color2": "#102030"}
        ]},
        {"blend": "screen", "nodes": [
          {"type": "fill"},
          {"type": "outline", "width": 2},
          {"type": "outer_glow", "radius": "0.25em"},
          {"type": "inner_glow", "radius": "3px"},
          {"type": "drop_shadow", "offset": [2, "-0.1em"], "softness": 4},
          {"type": "inner_shadow", "offset": ["1px", 1], "softness": "0.5 px"}
        ]},
        {"blend": "add", "nodes": [
          {"type": "edge_ramp", "stops": [[-2, "#FF0000"], [3, "#0000FF"]], "unit": "em"},
          {"type": "bevel", "depth": "0.1em", "light": [1, 2, 3], "ambient": 0.1,
           "specular": 2, "shininess": 64}
        ]}
      ]})");
    CHECK(g.name == "x.json");
    REQUIRE(g.layers.size() == 3);
    CHECK(g.images.empty());
    const StyleLayer& fills = g.layers[0];
    CHECK(fills.blend == BlendMode::Multiply);
    CHECK(fills.opacity == 0.5f);
    REQUIRE(fills.nodes.size() == 6);
    CHECK(fills.nodes[0].kind == NodeKind::Solid);
    CHECK(fills.nodes[0].label == "layer 1, node 1 (solid)");
    check_rgba(fills.nodes[0].color, 1, 128 / 255.0f, 0, 64 / 255.0f);

    const StyleNode& lin = fills.nodes[1];
    CHECK(lin.kind == NodeKind::LinearGradient);
    REQUIRE(lin.stops.size() == 2);
    CHECK(lin.stops[1].position == 1);
    check_rgba(lin.stops[1].color, 1, 1, 1, 1);
    CHECK(lin.space == FillSpace::Screen);
    CHECK(lin.scale[0] == 2);
    CHECK(lin.scale[1] == 3);
    CHECK(lin.offset[0] == 4);
    CHECK(lin.offset[1] == 5);
    CHECK(lin.rotation == 30);

    const StyleNode& rad = fills.nodes[2];
    CHECK(rad.kind == NodeKind::RadialGradient);
    CHECK(rad.scale[0] == 2);
    CHECK(rad.scale[1] == 2);
    REQUIRE(rad.stops.size() == 1);
    CHECK(rad.stops[0].position == 0.5f);
    check_rgba(rad.stops[0].color, 0, 0, 1, 0.5f);
    CHECK(fills.nodes[3].kind == NodeKind::ValueNoise);
    CHECK(fills.nodes[3].seed == 7u);
    CHECK(fills.nodes[4].kind == NodeKind::GradientNoise);
    CHECK(fills.nodes[4].seed == 4294967295u);
    const StyleNode& checker = fills.nodes[5];
    CHECK(checker.kind == NodeKind::Checker);
    check_rgba(checker.color, 0.25f, 0.5f, 0.75f, 1);
    check_rgba(checker.color2, 16 / 255.0f, 32 / 255.0f, 48 / 255.0f, 1);

    const StyleLayer& bands = g.layers[1];
    CHECK(bands.blend == BlendMode::Screen);
    CHECK(bands.opacity == 1);
    REQUIRE(bands.nodes.size() == 6);
    CHECK(bands.nodes[0].kind == NodeKind::Fill);
    CHECK(bands.nodes[1].kind == NodeKind::Outline);
    CHECK(bands.nodes[1].label == "layer 2, node 2 (outline)");
    CHECK(bands.nodes[1].width.value == 2);
    CHECK(bands.nodes[1].width.unit == StyleUnit::Pixels);
    CHECK(bands.nodes[2].kind == NodeKind::OuterGlow);
    CHECK(bands.nodes[2].width.value == 0.25f);
    CHECK(bands.nodes[2].width.unit == StyleUnit::Em);
    CHECK(bands.nodes[3].kind == NodeKind::InnerGlow);
    CHECK(bands.nodes[3].width.value == 3);
    CHECK(bands.nodes[3].width.unit == StyleUnit::Pixels);
    const StyleNode& drop = bands.nodes[4];
    CHECK(drop.kind == NodeKind::DropShadow);
    CHECK(drop.shift[0].value == 2);
    CHECK(drop.shift[0].unit == StyleUnit::Pixels);
    CHECK(drop.shift[1].value == -0.1f);
    CHECK(drop.shift[1].unit == StyleUnit::Em);
    CHECK(drop.width.value == 4);
    const StyleNode& inner = bands.nodes[5];
    CHECK(inner.kind == NodeKind::InnerShadow);
    CHECK(inner.shift[0].value == 1);
    CHECK(inner.shift[1].value == 1);
    CHECK(inner.width.value == 0.5f);
    CHECK(inner.width.unit == StyleUnit::Pixels);

    const StyleLayer& light = g.layers[2];
    CHECK(light.blend == BlendMode::Add);
    REQUIRE(light.nodes.size() == 2);
    const StyleNode& ramp = light.nodes[0];
    CHECK(ramp.kind == NodeKind::EdgeRamp);
    CHECK(ramp.width.unit == StyleUnit::Em);
    CHECK(ramp.width.value == 0);
    REQUIRE(ramp.stops.size() == 2);
    CHECK(ramp.stops[0].position == -2);
    CHECK(ramp.stops[1].position == 3);
    const StyleNode& bevel = light.nodes[1];
    CHECK(bevel.kind == NodeKind::Bevel);
    CHECK(bevel.width.value == 0.1f);
    CHECK(bevel.width.unit == StyleUnit::Em);
    CHECK(bevel.light[0] == 1);
    CHECK(bevel.light[1] == 2);
    CHECK(bevel.light[2] == 3);
    CHECK(bevel.ambient == 0.1f);
    CHECK(bevel.specular == 2);
    CHECK(bevel.shininess == 64);
}

TEST_CASE("style_file: defaults", "[style]") {
    CHECK(parse(R"({"layers": []})").empty());
    const StyleGraph g = parse(R"({"layers": [{"nodes": []}]})");
    REQUIRE(g.layers.size() == 1);
    CHECK(g.layers[0].blend == BlendMode::Over);
    CHECK(g.layers[0].opacity == 1);
    CHECK(g.layers[0].nodes.empty());

    const StyleNode solid = node_of(R"({"type": "solid"})");
    check_rgba(solid.color, 1, 1, 1, 1);
    CHECK(solid.space == FillSpace::Glyph);
    CHECK(solid.scale[0] == 1);
    CHECK(solid.scale[1] == 1);
    CHECK(solid.offset[0] == 0);
    CHECK(solid.offset[1] == 0);
    CHECK(solid.rotation == 0);
    CHECK(solid.seed == 0u);
    CHECK(solid.image == -1);

    const StyleNode checker = node_of(R"({"type": "checker"})");
    check_rgba(checker.color, 1, 1, 1, 1);
    check_rgba(checker.color2, 0, 0, 0, 1);

    const StyleNode shadow = node_of(R"({"type": "drop_shadow"})");
    CHECK(shadow.shift[0].value == 0);
    CHECK(shadow.shift[1].value == 0);
    CHECK(shadow.width.value == 1);
    CHECK(shadow.width.unit == StyleUnit::Pixels);

    const StyleNode ramp = node_of(R"({"type": "edge_ramp", "stops": [[0, "#000000"]]})");
    CHECK(ramp.width.unit == StyleUnit::Pixels);

    const StyleNode bevel = node_of(R"({"type": "bevel"})");
    CHECK(bevel.width.value == 3);
    CHECK(bevel.width.unit == StyleUnit::Pixels);
    CHECK(bevel.light[0] == -1);
    CHECK(bevel.light[1] == -1);
    CHECK(bevel.light[2] == 1);
    CHECK(bevel.ambient == 0.3f);
    CHECK(bevel.specular == 0.5f);
    CHECK(bevel.shininess == 16);
}

TEST_CASE("style_file: lengths in px and em", "[style]") {
    auto width = [](const std::string& w) {
        return node_of(R"({"type": "outline", "width": )" + w + "}").width;
    };
    CHECK(width("2").value == 2);
    CHECK(width("2").unit == StyleUnit::Pixels);
    CHECK(width("1.5e1").value == 15);
    CHECK(width("\"2px\"").value == 2);
    CHECK(width("\"2.5 px\"").value == 2.5f);
    CHECK(width("\"2.5 px\"").unit == StyleUnit::Pixels);
    CHECK(width("\"0.05em\"").value == 0.05f);
    CHECK(width("\"0.05em\"").unit == StyleUnit::Em);
    CHECK(width("\"1e-1em\"").value == 0.1f);
    CHECK(width("\"3  em\"").unit == StyleUnit::Em);
    for (const char* bad :
         {"\"2\"", "\"px\"", "\"2pt\"", "\"2 px \"", "\" 2px\"", "\"+2px\"", "\"inf px\"",
          "\"nan em\"", "\"0x10px\"", "\"1e39px\"", "true", "null", "[2]", "{}"}) {
        INFO(bad);
        REQUIRE_THROWS_WITH(width(bad), Catch::StartsWith("x.json: layer 1, node 1 (outline): "
                                                          "'width' must be a number or a string "
                                                          "like \"2px\" / \"0.05em\""));
    }
    // In range for validate(): [0, 1024] pixels, [0, 16] em.
    REQUIRE_THROWS_WITH(width("\"17em\""), Catch::Contains("x.json: layer 1, node 1 (outline)") &&
                                               Catch::Contains("16] em"));
    REQUIRE_THROWS_WITH(width("-1"), Catch::Contains("layer 1, node 1 (outline)"));
}

TEST_CASE("style_file: both stop syntaxes", "[style]") {
    const StyleNode n = node_of(R"({"type": "linear_gradient", "stops": [
        [0, "#FF0000"],
        {"at": 0.25, "color": [0, 1, 0], "$comment": "green"},
        {"color": "#0000FF80", "at": 1}]})");
    REQUIRE(n.stops.size() == 3);
    CHECK(n.stops[0].position == 0);
    check_rgba(n.stops[0].color, 1, 0, 0, 1);
    CHECK(n.stops[1].position == 0.25f);
    check_rgba(n.stops[1].color, 0, 1, 0, 1);
    CHECK(n.stops[2].position == 1);
    check_rgba(n.stops[2].color, 0, 0, 1, 128 / 255.0f);

    const std::string where = "x.json: layer 1, node 1 (linear_gradient)";
    auto stops = [](const std::string& s) {
        return parse(one_layer(R"({"type": "linear_gradient", "stops": )" + s + "}"));
    };
    REQUIRE_THROWS_WITH(stops(R"([{"at": 0}])"), Catch::Contains(where + ", stop 1: needs 'at'"));
    REQUIRE_THROWS_WITH(stops(R"([[0, "#000000"], {"at": 1, "colour": "#000000"}])"),
                        Catch::Contains(where + ", stop 2: unknown key 'colour'"));
    REQUIRE_THROWS_WITH(stops(R"([[0, "#000000", 1]])"),
                        Catch::Contains(where + ", stop 1: must be [position, colour]"));
    REQUIRE_THROWS_WITH(stops(R"([["0", "#000000"]])"),
                        Catch::Contains(where + ", stop 1: 'position' must be a number"));
    REQUIRE_THROWS_WITH(stops("[]"), Catch::Contains(where + ": 'stops' must be a non-empty"));
    REQUIRE_THROWS_WITH(stops(R"({"at": 0})"), Catch::Contains(where + ": 'stops' must be"));
    // Out of order: validate() names the node.
    REQUIRE_THROWS_WITH(stops(R"([[1, "#000000"], [0, "#000000"]])"),
                        Catch::Contains(where + ": stops must be finite and in increasing"));
}

TEST_CASE("style_file: images are read relative to the file, once each, as RGBA", "[style]") {
    const fs::path dir = temp_dir() / "images";
    fs::create_directories(dir / "sub");
    // 8-bit samples k/255 come back exactly.
    const std::vector<float> gray = {0, 51 / 255.0f, 102 / 255.0f, 1}; // 2×2
    const std::vector<float> gray_alpha = {51 / 255.0f, 102 / 255.0f}; // 1×1
    const std::vector<float> rgb = {1, 0, 51 / 255.0f, 0, 1, 0};       // 2×1
    const std::vector<float> rgba = {0, 0, 1, 102 / 255.0f};           // 1×1
    write_png((dir / "gray.png").string(), gray.data(), 2, 2, 1, PngDepth::Bits8);
    write_png((dir / "sub" / "ga.png").string(), gray_alpha.data(), 1, 1, 2, PngDepth::Bits8);
    write_png((dir / "rgb.png").string(), rgb.data(), 2, 1, 3, PngDepth::Bits8);
    write_png((dir / "rgba.png").string(), rgba.data(), 1, 1, 4, PngDepth::Bits8);
    write_text(dir / "style.json", one_layer(R"(
        {"type": "image", "file": "gray.png", "scale": 2},
        {"type": "image", "file": "sub/ga.png"},
        {"type": "image", "file": "./gray.png"},
        {"type": "image", "file": "rgb.png", "space": "screen"},
        {"type": "image", "file": "rgba.png"})"));
    const StyleGraph g = read_style_file((dir / "style.json").string());
    CHECK(g.name == (dir / "style.json").string());
    REQUIRE(g.images.size() == 4); // gray.png once
    const std::vector<StyleNode>& n = g.layers.at(0).nodes;
    REQUIRE(n.size() == 5);
    CHECK(n[0].image == 0);
    CHECK(n[0].scale[0] == 2);
    CHECK(n[1].image == 1);
    CHECK(n[2].image == 0);
    CHECK(n[3].image == 2);
    CHECK(n[3].space == FillSpace::Screen);
    CHECK(n[4].image == 3);

    const StyleImage& g1 = g.images[0];
    CHECK(g1.name == "gray.png");
    // The file read, for the command's check that no output overwrites it.
    CHECK(g1.path == (dir / "gray.png").lexically_normal().string());
    CHECK(g.images[1].path == (dir / "sub" / "ga.png").lexically_normal().string());
    CHECK(g1.width == 2);
    CHECK(g1.height == 2);
    REQUIRE(g1.rgba.size() == 16);
    check_rgba(&g1.rgba[4], 51 / 255.0f, 51 / 255.0f, 51 / 255.0f, 1);
    check_rgba(&g1.rgba[12], 1, 1, 1, 1);
    const StyleImage& g2 = g.images[1];
    REQUIRE(g2.rgba.size() == 4);
    check_rgba(g2.rgba.data(), 51 / 255.0f, 51 / 255.0f, 51 / 255.0f, 102 / 255.0f);
    const StyleImage& g3 = g.images[2];
    CHECK(g3.width == 2);
    CHECK(g3.height == 1);
    REQUIRE(g3.rgba.size() == 8);
    check_rgba(&g3.rgba[0], 1, 0, 51 / 255.0f, 1);
    check_rgba(&g3.rgba[4], 0, 1, 0, 1);
    const StyleImage& g4 = g.images[3];
    REQUIRE(g4.rgba.size() == 4);
    check_rgba(g4.rgba.data(), 0, 0, 1, 102 / 255.0f);

    // parse_style takes images from base_dir.
    CHECK(parse_style(one_layer(R"({"type": "image", "file": "rgb.png"})"), "y.json", dir.string())
              .images.size() == 1);
}

TEST_CASE("style_file: image errors name the file, the node and the image", "[style]") {
    const fs::path dir = temp_dir() / "image-errors";
    fs::create_directories(dir);
    const std::string where = "x.json: layer 1, node 1 (image): ";
    auto in_dir = [&](const std::string& text) {
        return parse_style(text, "x.json", dir.string());
    };

    REQUIRE_THROWS_WITH(in_dir(one_layer(R"({"type": "image", "file": "missing.png"})")),
                        Catch::StartsWith(where + "cannot read image 'missing.png': "));
    try {
        in_dir(one_layer(R"({"type": "image", "file": "missing.png"})"));
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::FileNotFound);
    }
    write_text(dir / "junk.png", "not an image at all");
    REQUIRE_THROWS_WITH(in_dir(one_layer(R"({"type": "image", "file": "junk.png"})")),
                        Catch::StartsWith(where + "cannot read image 'junk.png': "));
    REQUIRE_THROWS_WITH(in_dir(one_layer(R"({"type": "image"})")),
                        Catch::Contains(where + "missing key 'file'"));
    REQUIRE_THROWS_WITH(in_dir(one_layer(R"({"type": "image", "file": 3})")),
                        Catch::Contains(where + "'file' must be a path"));

    // Too wide: refused from the PNG header.
    const std::vector<float> row(kMaxStyleImageSide + 1, 0.5f);
    write_png((dir / "wide.png").string(), row.data(), kMaxStyleImageSide + 1, 1, 1,
              PngDepth::Bits8);
    REQUIRE_THROWS_WITH(in_dir(one_layer(R"({"type": "image", "file": "wide.png"})")),
                        Catch::Contains(where + "cannot read image 'wide.png': the image is "
                                                "larger than 4096 pixels a side"));

    // One image more than kMaxStyleImages.
    std::string nodes;
    const float px[1] = {1};
    for (int i = 0; i <= kMaxStyleImages; ++i) {
        const std::string file = "i" + std::to_string(i) + ".png";
        write_png((dir / file).string(), px, 1, 1, 1, PngDepth::Bits8);
        nodes += std::string(i ? "," : "") + R"({"type": "image", "file": ")" + file + "\"}";
    }
    REQUIRE_THROWS_WITH(in_dir(one_layer(nodes)),
                        Catch::Contains("x.json: layer 1, node 9 (image): more than 8 images"));
}

TEST_CASE("style_file: errors name the file and the place", "[style]") {
    const std::string node1 = "x.json: layer 1, node 1";
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "fill"}, {"type": "fill"},
                                           {"type": "sparkle"})")),
                        Catch::StartsWith("x.json: layer 1, node 3: unknown node type 'sparkle'"));
    REQUIRE_THROWS_WITH(
        parse(R"({"layers": [{"nodes": []}, {"nodes": [{"type": "outer_glow", "radus": 2}]}]})"),
        Catch::StartsWith("x.json: layer 2, node 1 (outer_glow): unknown key 'radus'"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "fill", "color": "#000000"})")),
                        Catch::StartsWith(node1 + " (fill): unknown key 'color'"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"color": "#000000"})")),
                        Catch::StartsWith(node1 + ": missing key 'type'"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": 3})")),
                        Catch::StartsWith(node1 + ": 'type' must be a string"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"("fill")")),
                        Catch::StartsWith(node1 + ": must be an object"));
    // Wrong types.
    REQUIRE_THROWS_WITH(parse(R"({"layers": [{"opacity": "high", "nodes": []}]})"),
                        Catch::StartsWith("x.json: layer 1: 'opacity' must be a number"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "outline", "width": "wide"})")),
                        Catch::StartsWith(node1 + " (outline): 'width' must be a number or a "
                                                  "string like \"2px\" / \"0.05em\""));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "bevel", "ambient": "0.3"})")),
                        Catch::StartsWith(node1 + " (bevel): 'ambient' must be a number"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "bevel", "light": [1, 2]})")),
                        Catch::StartsWith(node1 + " (bevel): 'light' must be an array of 3"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "solid", "offset": 3})")),
                        Catch::StartsWith(node1 + " (solid): 'offset' must be an array of 2"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "solid", "scale": "big"})")),
                        Catch::StartsWith(node1 + " (solid): 'scale' must be a number or"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "drop_shadow", "offset": [1]})")),
                        Catch::StartsWith(node1 + " (drop_shadow): 'offset' must be an array of "
                                                  "2 lengths"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "solid", "space": "world"})")),
                        Catch::StartsWith(node1 + " (solid): 'space' must be one of glyph, "
                                                  "screen"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": [{"blend": "overlay", "nodes": []}]})"),
                        Catch::StartsWith("x.json: layer 1: 'blend' must be one of over, "
                                          "multiply, screen, add"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "edge_ramp", "stops": [[0, "#000000"]],
                                           "unit": "pt"})")),
                        Catch::StartsWith(node1 + " (edge_ramp): 'unit' must be one of px, em"));
    for (const char* seed : {"-1", "1.5", "4294967296", "\"7\""}) {
        INFO(seed);
        REQUIRE_THROWS_WITH(
            parse(one_layer(R"({"type": "value_noise", "stops": [[0, "#000000"]], "seed": )" +
                            std::string(seed) + "}")),
            Catch::StartsWith(node1 + " (value_noise): 'seed' must be an integer"));
    }
    CHECK(node_of(R"({"type": "value_noise", "stops": [[0, "#000000"]], "seed": 7.0})").seed == 7u);
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "fill", "comment": 3})")),
                        Catch::StartsWith(node1 + " (fill): 'comment' must be a string"));
    // Missing required keys.
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "outline"})")),
                        Catch::StartsWith(node1 + " (outline): missing key 'width'"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "outer_glow"})")),
                        Catch::StartsWith(node1 + " (outer_glow): missing key 'radius'"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "radial_gradient"})")),
                        Catch::StartsWith(node1 + " (radial_gradient): missing key 'stops'"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": [{}]})"),
                        Catch::StartsWith("x.json: layer 1: missing key 'nodes'"));
    REQUIRE_THROWS_WITH(parse(R"({})"), Catch::StartsWith("x.json: missing key 'layers'"));
    // The top level and layers.
    REQUIRE_THROWS_WITH(parse(R"([])"), Catch::StartsWith("x.json: the top level must be"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": {}})"),
                        Catch::StartsWith("x.json: 'layers' must be an array"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": [], "version": 2})"),
                        Catch::StartsWith("x.json: unknown key 'version'"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": [], "name": 2})"),
                        Catch::StartsWith("x.json: 'name' must be a string"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": [3]})"),
                        Catch::StartsWith("x.json: layer 1: must be an object"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": [{"nodes": [], "node": []}]})"),
                        Catch::StartsWith("x.json: layer 1: unknown key 'node'"));
    // Keys are printed safely.
    REQUIRE_THROWS_WITH(parse(R"({"layers": [], "\u001b[31m": 1})"),
                        Catch::Contains("unknown key '\\x1B[31m'"));
}

TEST_CASE("style_file: colours", "[style]") {
    auto solid = [](const std::string& c) {
        return node_of(R"({"type": "solid", "color": )" + c + "}");
    };
    check_rgba(solid("\"#ff8000\"").color, 1, 128 / 255.0f, 0, 1);
    check_rgba(solid("[0, 0.5, 1]").color, 0, 0.5f, 1, 1);
    check_rgba(solid("[0, 0.5, 1, 0.25]").color, 0, 0.5f, 1, 0.25f);
    const std::string where = "x.json: layer 1, node 1 (solid): 'color' must ";
    for (const char* bad : {"\"#12345G\"", "\"#1234\"", "\"123456\"", "\"#+12345\"", "\"red\"",
                            "[1, 1]", "[1, 1, 1, 1, 1]", "[\"1\", 1, 1]", "3", "null"}) {
        INFO(bad);
        REQUIRE_THROWS_WITH(solid(bad), Catch::StartsWith(where + "be a string \"#RRGGBB\""));
    }
    REQUIRE_THROWS_WITH(solid("[1.5, 0, 0]"),
                        Catch::StartsWith(where + "have components in [0, 1]"));
    REQUIRE_THROWS_WITH(solid("[0, -0.1, 0]"),
                        Catch::StartsWith(where + "have components in [0, 1]"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "checker", "color2": [0, 0, 2]})")),
                        Catch::StartsWith("x.json: layer 1, node 1 (checker): 'color2' must "
                                          "have components in [0, 1]"));
}

TEST_CASE("style_file: limits and numbers out of range", "[style]") {
    std::string layers;
    for (int i = 0; i <= kMaxStyleLayers; ++i)
        layers += std::string(i ? "," : "") + "{\"nodes\": []}";
    REQUIRE_THROWS_WITH(parse("{\"layers\": [" + layers + "]}"),
                        Catch::StartsWith("x.json: more than 32 layers"));
    std::string nodes;
    for (int i = 0; i <= kMaxLayerNodes; ++i)
        nodes += std::string(i ? "," : "") + "{\"type\": \"fill\"}";
    REQUIRE_THROWS_WITH(parse(one_layer(nodes)),
                        Catch::StartsWith("x.json: layer 1: more than 16 nodes"));
    std::string stops;
    for (int i = 0; i <= kMaxColorStops; ++i)
        stops += std::string(i ? "," : "") + "[" + std::to_string(i) + ", \"#000000\"]";
    REQUIRE_THROWS_WITH(
        parse(one_layer(R"({"type": "linear_gradient", "stops": [)" + stops + "]}")),
        Catch::StartsWith("x.json: layer 1, node 1 (linear_gradient): more than "
                          "16 stops"));
    // A huge array is refused by its count, before anything is built from it.
    std::string many = "[";
    for (int i = 0; i < 100000; ++i)
        many += i ? ",0" : "0";
    REQUIRE_THROWS_WITH(parse("{\"layers\": " + many + "]}"),
                        Catch::StartsWith("x.json: more than 32 layers"));

    // nlohmann refuses a number past a double's range; a float's range is checked here.
    REQUIRE_THROWS_WITH(parse(R"({"layers": [{"opacity": 1e999, "nodes": []}]})"),
                        Catch::StartsWith("x.json: invalid JSON: number overflow parsing "
                                          "'1e999'"));
    REQUIRE_THROWS_WITH(parse(R"({"layers": [{"opacity": 1e300, "nodes": []}]})"),
                        Catch::StartsWith("x.json: layer 1: 'opacity' must be a finite number"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "solid", "rotation": -1e39})")),
                        Catch::StartsWith("x.json: layer 1, node 1 (solid): 'rotation' must be "
                                          "a finite number"));
    // Ranges validate() checks, named by the node.
    REQUIRE_THROWS_WITH(parse(R"({"layers": [{"opacity": 1.5, "nodes": []}]})"),
                        Catch::StartsWith("x.json: layer 1: opacity must be in [0, 1]"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "bevel", "shininess": 0})")),
                        Catch::StartsWith("x.json: layer 1, node 1 (bevel): ambient in"));
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "bevel", "light": [0, 0, 0]})")),
                        Catch::StartsWith("x.json: layer 1, node 1 (bevel): light must not be "
                                          "zero"));
}

TEST_CASE("style_file: invalid JSON and files", "[style]") {
    REQUIRE_THROWS_WITH(parse(R"({"layers": [})"),
                        Catch::StartsWith("x.json: invalid JSON (byte 13): ") &&
                            Catch::Contains("line 1, column 13"));
    REQUIRE_THROWS_WITH(parse(""), Catch::StartsWith("x.json: invalid JSON (byte 1)"));
    REQUIRE_THROWS_WITH(parse("{\"layers\": []} // note"),
                        Catch::StartsWith("x.json: invalid JSON"));
    REQUIRE_THROWS_WITH(parse("{\"layers\": [], \"name\": \"\xff\"}"),
                        Catch::StartsWith("x.json: invalid JSON"));
    CHECK(kind_of("{") == ErrorKind::InvalidArgument);
    // Duplicate keys would let the last one win silently.
    REQUIRE_THROWS_WITH(parse(one_layer(R"({"type": "solid", "color": "#000000",
                                           "color": "#FFFFFF"})")),
                        Catch::StartsWith("x.json: duplicate key 'color'"));
    // Nesting is bounded while parsing.
    REQUIRE_THROWS_WITH(parse(std::string(100000, '[') + std::string(100000, ']')),
                        Catch::StartsWith("x.json: JSON nested deeper than 16 levels"));
    REQUIRE_THROWS_WITH(
        parse(R"({"layers": [], "$comment": [[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]})"),
        Catch::StartsWith("x.json: JSON nested deeper"));
    // A UTF-8 byte order mark is fine.
    CHECK(parse("\xEF\xBB\xBF{\"layers\": []}").empty());

    const fs::path dir = temp_dir();
    const std::string missing = (dir / "no-such-style.json").string();
    REQUIRE_THROWS_WITH(read_style_file(missing),
                        Catch::StartsWith(missing + ": style file not found"));
    try {
        read_style_file(missing);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::FileNotFound);
    }
    REQUIRE_THROWS_WITH(read_style_file(dir.string()), Catch::Contains("not a regular file"));
    const fs::path big = dir / "big.json";
    write_text(big, "{\"layers\": []" + std::string(kMaxStyleFileBytes, ' ') + "}");
    REQUIRE_THROWS_WITH(read_style_file(big.string()),
                        Catch::StartsWith(big.string() + ": style file larger than 1048576 bytes"));
    REQUIRE_THROWS_WITH(parse_style(std::string(kMaxStyleFileBytes + 1, ' '), "x.json", ""),
                        Catch::StartsWith("x.json: style file larger than 1048576 bytes"));
    const fs::path bad = dir / "bad.json";
    write_text(bad, one_layer(R"({"type": "sparkle"})"));
    REQUIRE_THROWS_WITH(read_style_file(bad.string()),
                        Catch::StartsWith(bad.string() + ": layer 1, node 1: unknown node type"));
}

TEST_CASE("style_file: an image that is a FIFO is refused, not waited on", "[style][errors]") {
    const fs::path dir = temp_dir() / "fifo";
    fs::create_directories(dir);
    const fs::path fifo = dir / "pipe.png";
    fs::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    write_text(dir / "style.json", one_layer(R"({"type": "image", "file": "pipe.png"})"));
    // Before: the header probe's open blocked forever on the FIFO with no writer.
    CHECK_THROWS_WITH(read_style_file((dir / "style.json").string()),
                      Catch::Contains("pipe.png") && Catch::Contains("is not a regular file"));
    fs::remove(fifo);
}

TEST_CASE("style_file: mangled files give a noc::Error, never a crash", "[style]") {
    const std::string good = R"({"layers": [
        {"blend": "add", "opacity": 0.5, "nodes": [
          {"type": "linear_gradient", "stops": [[0, "#FF0000"], {"at": 1, "color": [0, 0, 1]}],
           "scale": [2, 1], "offset": [0, 1], "rotation": 45, "seed": 3},
          {"type": "outline", "width": "0.05em"}]},
        {"nodes": [{"type": "drop_shadow", "offset": [2, "1px"], "softness": 3},
                   {"type": "bevel", "light": [1, 1, 1]},
                   {"type": "edge_ramp", "stops": [[-1, "#000000"], [1, "#FFFFFF"]]}]}]})";
    REQUIRE_NOTHROW(parse(good));
    const std::string alphabet = "{}[],:\"0123456789.-+eE#ptxy \\u";
    std::mt19937 rng(1234);
    int refused = 0;
    for (int i = 0; i < 3000; ++i) {
        std::string s = good;
        const int edits = 1 + int(rng() % 4);
        for (int e = 0; e < edits && !s.empty(); ++e) {
            const std::size_t at = rng() % s.size();
            switch (rng() % 4) {
            case 0:
                s[at] = alphabet[rng() % alphabet.size()];
                break;
            case 1:
                s.erase(at, 1 + rng() % 8);
                break;
            case 2:
                s.insert(at, 1, alphabet[rng() % alphabet.size()]);
                break;
            case 3:
                s.resize(at);
                break;
            }
        }
        try {
            parse(s);
        } catch (const Error&) {
            ++refused;
        }
    }
    CHECK(refused > 0);
}
