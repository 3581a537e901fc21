// Style graphs bounded by the code they generate (style_codegen.hpp, kMaxStyleCodeCost): the
// counts of layers and nodes allowed a graph whose build took minutes (32 layers of 16 bevels:
// not done in 600 s on PoCL), so a graph, and a scene's set of graphs, are measured by their
// generated code and refused when reading the style file, before anything is built.
#include "noc/runtime/errors.hpp"
#include "noc/style/style_codegen.hpp"
#include "noc/style/style_file.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace noc;

namespace {

// `layers` layers of `nodes` nodes of JSON object `node` each (plus the last layer's `extra`).
std::string graph_json(int layers, int nodes, const std::string& node, int extra = 0) {
    std::string text = R"({"layers": [)";
    for (int l = 0; l < layers; ++l) {
        text += std::string(l ? "," : "") + R"({"nodes": [)";
        const int n = l + 1 == layers ? extra : nodes;
        for (int i = 0; i < n; ++i)
            text += std::string(i ? "," : "") + node;
        text += "]}";
    }
    return text + "]}";
}

const std::string kBevel = R"({"type": "bevel", "depth": "2px"})";
const std::string kShadow = R"({"type": "drop_shadow", "offset": [2, 3], "softness": "3px"})";

} // namespace

TEST_CASE("style graphs are measured by the code they generate", "[style][limits]") {
    // A bevel samples the SDF 4 times in each of the two shading shapes, a drop shadow once.
    const StyleGraph one = parse_style(graph_json(1, 1, kBevel, 1), "b.json", "");
    const StyleGraph two = parse_style(graph_json(1, 1, kBevel, 2), "b.json", "");
    const StyleCodeSize a = style_code_size({one}), b = style_code_size({two});
    CHECK(b.samples - a.samples == 8);
    CHECK(b.bytes > a.bytes);
    CHECK(a.cost() == a.bytes + a.samples * kStyleSampleBytes);
    const StyleGraph shadow = parse_style(graph_json(1, 1, kShadow, 1), "s.json", "");
    CHECK(style_code_size({shadow}).samples == 2);
}

TEST_CASE("a style graph too large to build is refused when read, naming the file",
          "[style][limits][errors]") {
    // 32 layers of 16 bevels: within every count, 4,096 samples.
    REQUIRE_THROWS_AS(parse_style(graph_json(32, 16, kBevel, 16), "big.json", ""), Error);
    try {
        parse_style(graph_json(32, 16, kBevel, 16), "big.json", "");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
        const std::string m = e.what();
        CHECK(m.rfind("big.json: the shading code generated for it is too large", 0) == 0);
        CHECK(m.find("4096 SDF samples") != std::string::npos);
        CHECK(m.find("use fewer layers or nodes") != std::string::npos);
    }
    // The bound lies between 56 bevels (accepted: 448 samples) and 64 (512, refused).
    CHECK_NOTHROW(parse_style(graph_json(4, 16, kBevel, 8), "ok.json", ""));
    CHECK_THROWS_WITH(parse_style(graph_json(4, 16, kBevel, 16), "no.json", ""),
                      Catch::StartsWith("no.json: the shading code"));
    // Code without samples counts by its bytes: 32 layers of 16 noise fills of 16 stops.
    std::string stops;
    for (int i = 0; i < 16; ++i)
        stops += std::string(i ? "," : "") + "[" + std::to_string(i / 15.0) + ", \"#808080\"]";
    const std::string noise =
        R"({"type": "value_noise", "scale": 3, "seed": 1, "stops": [)" + stops + "]}";
    CHECK_THROWS_WITH(parse_style(graph_json(32, 16, noise, 16), "noise.json", ""),
                      Catch::Contains("MiB of code"));
}

TEST_CASE("a scene's set of graphs is bounded as one program", "[style][limits][errors]") {
    // 40 bevels each (320 samples): one builds, four together would be one program of 1,280.
    const StyleGraph g = parse_style(graph_json(3, 16, kBevel, 8), "g.json", "");
    CHECK_NOTHROW(check_style_code_size({g}, "g.json"));
    const std::vector<StyleGraph> set(4, g);
    CHECK_THROWS_WITH(check_style_code_size(set, "the 4 --style graphs"),
                      Catch::StartsWith("the 4 --style graphs: the shading code"));
    // The rasterizer's source generation refuses the same set before generating it.
    CHECK_THROWS_WITH(style_program_source(set, 4),
                      Catch::StartsWith("the 4 style graphs: the shading code"));
    CHECK_NOTHROW(style_program_source({g}, 4));
}
