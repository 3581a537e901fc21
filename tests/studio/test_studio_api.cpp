// noc studio's JSON API through handle_api, as the server calls it: the schema from the style
// library's tables, renders equal to TextRenderer's, one-line errors for bad styles and
// requests, image files only from the --style folder, saves only to the named outputs.
#include "support/test_helpers.hpp"

#include "noc/pipeline/text_renderer.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/studio/studio_api.hpp"
#include "noc/style/bevel_limits.hpp"
#include "noc/style/style_file.hpp"
#include "noc/style/style_schema.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace noc;
using namespace noc::studio;
using json = nlohmann::json;

namespace {

const std::string kFont = "Arimo-Regular.ttf";

NocPack small_pack() {
    return test::random_glyph_pack(kFont, test::prepared_glyphs(kFont, {U'a', U'b', U'o'}), 7);
}

StudioConfig config(const NocPack& pack) {
    StudioConfig c;
    c.pack_path = "test.nocpack";
    c.pack = pack;
    c.font_path = test::font_path(kFont);
    return c;
}

ApiResponse call(Session& s, const std::string& method, const std::string& path,
                 const std::string& body = "", std::map<std::string, std::string> query = {}) {
    ApiRequest r;
    r.method = method;
    r.path = path;
    r.body = body;
    r.query = std::move(query);
    return handle_api(s, r);
}

std::string error_of(const ApiResponse& r) {
    return json::parse(r.body).value("error", std::string());
}

std::string render_body(const std::string& text, const std::string& style) {
    return json{{"text", text}, {"size", 40},    {"color", "#FFCC22"}, {"background", "#102030"},
                {"padding", 6}, {"style", style}}
        .dump();
}

const char* kOutline = R"({"layers": [{"nodes": [{"type": "solid", "color": "#FF0000"},
    {"type": "outline", "width": "1px"}]}, {"nodes": [{"type": "solid", "color": "#FFFFFF"}]}]})";

} // namespace

TEST_CASE("studio API: the style schema lists every node kind the reader takes", "[studio]") {
    const json schema = json::parse(style_schema_json());
    std::vector<std::string> types;
    for (const json& n : schema["nodes"])
        types.push_back(n["type"]);
    for (int k = 0; k <= int(NodeKind::Bevel); ++k)
        CHECK(std::find(types.begin(), types.end(), node_kind_name(NodeKind(k))) != types.end());
    CHECK(types.size() == std::size_t(NodeKind::Bevel) + 1);
    CHECK(schema["max_layers"] == kMaxStyleLayers);
    // Every parameter the schema names is one the reader takes: a node with each at its default
    // (the reader's own error otherwise says "unknown key").
    for (const json& n : schema["nodes"]) {
        json node = {{"type", n["type"]}};
        for (const json& p : n["params"]) {
            const std::string t = p["type"];
            if (t == "number" || t == "seed") node[p["key"].get<std::string>()] = p["default"];
            if (t == "length")
                node[p["key"].get<std::string>()] =
                    std::to_string(p["default"].get<double>()) + "px";
            if (t == "stops")
                node[p["key"].get<std::string>()] = json::array({json::array({0, "#FFFFFF"})});
            if (t == "unit" || t == "space") node[p["key"].get<std::string>()] = p["values"][0];
        }
        if (n["type"] == "image") continue; // needs a file
        const std::string doc = json{{"layers", {{{"nodes", {node}}}}}}.dump();
        INFO(doc);
        CHECK_NOTHROW(parse_style(doc, "schema", ""));
    }
    // The ranges are validate()'s: a bevel's specular at the schema's maximum reads, past it not.
    for (const json& n : schema["nodes"])
        if (n["type"] == "bevel")
            for (const json& p : n["params"])
                if (p["key"] == "specular") {
                    const double hi = p["max"];
                    CHECK(hi == Approx(kMaxBevelSpecular));
                    auto doc = [](double v) {
                        return json{
                            {"layers", {{{"nodes", {{{"type", "bevel"}, {"specular", v}}}}}}}}
                            .dump();
                    };
                    CHECK_NOTHROW(parse_style(doc(hi), "s", ""));
                    CHECK_THROWS_AS(parse_style(doc(hi * 1.01), "s", ""), Error);
                }
}

TEST_CASE("studio API: a render is TextRenderer's frame, byte for byte", "[studio]") {
    const NocPack pack = small_pack();
    Session s(config(pack));
    const ApiResponse r = call(s, "POST", "/api/render", render_body("ab oa", kOutline));
    REQUIRE(r.status == 200);
    int w = 0, h = 0;
    for (const auto& [k, v] : r.headers) {
        if (k == "X-Noc-Width") w = std::stoi(v);
        if (k == "X-Noc-Height") h = std::stoi(v);
    }
    TextRenderer direct(test::runtime(), {pack}, test::font_path(kFont));
    TextStyle style;
    style.size_px = 40;
    parse_hex_color("#FFCC22", style.color, "c");
    FrameStyle frame;
    parse_hex_color("#102030", frame.background, "b");
    frame.padding = 6;
    frame.style = parse_style(kOutline, "style", "");
    const Rgba8Image im = direct.render("ab oa", style, frame);
    REQUIRE(w == im.width);
    REQUIRE(h == im.height);
    REQUIRE(r.body.size() == im.pixels.size() * 4);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < im.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            differ += static_cast<unsigned char>(r.body[4 * i + c]) !=
                      static_cast<unsigned char>(im.pixels[i] >> (8 * c));
    CHECK(differ == 0);
    // Another outline width is the same shape of graph: no program is built for it, and its
    // frame is TextRenderer's of that style.
    std::string wider = kOutline;
    wider.replace(wider.find("1px"), 3, "2px");
    const ApiResponse again = call(s, "POST", "/api/render", render_body("ab oa", wider));
    REQUIRE(again.status == 200);
    std::string built;
    for (const auto& [k, v] : again.headers)
        if (k == "X-Noc-Built") built = v;
    CHECK(built == "0");
    frame.style = parse_style(wider, "style", "");
    const Rgba8Image im2 = direct.render("ab oa", style, frame);
    REQUIRE(again.body.size() == im2.pixels.size() * 4);
    differ = 0;
    for (std::size_t i = 0; i < im2.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            differ += static_cast<unsigned char>(again.body[4 * i + c]) !=
                      static_cast<unsigned char>(im2.pixels[i] >> (8 * c));
    CHECK(differ == 0);
    CHECK(again.body != r.body);
}

TEST_CASE("studio API: bad styles and requests are one-line errors", "[studio]") {
    Session s(config(small_pack()));
    const ApiResponse bad_width =
        call(s, "POST", "/api/style/check",
             R"({"layers": [{"nodes": [{"type": "outline", "width": "-2px"}]}]})");
    CHECK(bad_width.status == 400);
    CHECK(error_of(bad_width).rfind("style: layer 1, node 1 (outline): ", 0) == 0);
    CHECK(error_of(bad_width).find('\n') == std::string::npos);
    const ApiResponse bad_json =
        call(s, "POST", "/api/render", render_body("ab", "{\"layers\": ["));
    CHECK(bad_json.status == 400);
    CHECK(error_of(bad_json).find("invalid JSON") != std::string::npos);
    CHECK(call(s, "POST", "/api/style/check", kOutline).status == 200);
    CHECK(call(s, "POST", "/api/render", "not json").status == 400);
    CHECK(call(s, "POST", "/api/render", json{{"text", "ab"}, {"color", "red"}}.dump()).status ==
          400);
    CHECK(call(s, "POST", "/api/render", json{{"text", "ab"}, {"size", 1e9}}.dump()).status == 400);
    CHECK(call(s, "POST", "/api/render", json{{"text", "xyz"}}.dump()).status == 400);
    CHECK(call(s, "GET", "/api/nothing").status == 404);
    CHECK(call(s, "POST", "/api/info").status == 404);
    // An edit's target must be the frame's size.
    const ApiResponse short_target =
        call(s, "POST", "/api/edit", std::string(100, '\0'), {{"glyph", "0"}});
    CHECK(short_target.status == 400);
    CHECK(error_of(short_target).find("512x512") != std::string::npos);
    CHECK(call(s, "POST", "/api/edit", std::string(512 * 512, '\0'), {{"glyph", "9"}}).status ==
          400);
    CHECK(call(s, "POST", "/api/edit", std::string(512 * 512, '\0'),
               {{"glyph", "0"}, {"mode", "paint"}})
              .status == 400);
    CHECK(json::parse(call(s, "GET", "/api/job").body)["state"] == "none");
    // Scenes are bounded; a small one is its frame's RGBA.
    CHECK(call(s, "POST", "/api/scene", json{{"instances", 0}}.dump()).status == 400);
    CHECK(call(s, "POST", "/api/scene", json{{"width", 100000}}.dump()).status == 400);
    CHECK(call(s, "POST", "/api/scene", json{{"min_size", 70}, {"max_size", 60}}.dump()).status ==
          400);
    const ApiResponse scene =
        call(s, "POST", "/api/scene",
             json{{"instances", 40}, {"width", 64}, {"height", 48}, {"style", kOutline}}.dump());
    REQUIRE(scene.status == 200);
    CHECK(scene.body.size() == std::size_t(64) * 48 * 4);
}

TEST_CASE("studio API: image files only from the --style file's folder", "[studio]") {
    const std::filesystem::path dir = test::scratch_dir("studio-images");
    std::filesystem::copy_file(NOC_EXAMPLE_STYLE_DIR "/canvas.png", dir / "canvas.png");
    std::filesystem::copy_file(NOC_EXAMPLE_STYLE_DIR "/canvas.json", dir / "canvas.json");
    const char* image_style = R"({"layers": [{"nodes": [{"type": "image", "file": "%s"}]}]})";
    auto with_file = [&](const std::string& f) {
        std::string s = image_style;
        s.replace(s.find("%s"), 2, f);
        return s;
    };
    {
        Session s(config(small_pack())); // no --style: no image files at all
        const ApiResponse r = call(s, "POST", "/api/style/check", with_file("canvas.png"));
        CHECK(r.status == 400);
        CHECK(error_of(r).find("--style") != std::string::npos);
    }
    StudioConfig c = config(small_pack());
    c.style_path = (dir / "canvas.json").string();
    Session s(std::move(c));
    CHECK(call(s, "POST", "/api/style/check", with_file("canvas.png")).status == 200);
    CHECK(json::parse(call(s, "GET", "/api/style/images").body)["images"] ==
          json::array({"canvas.png"}));
    for (const std::string& f : {std::string("../canvas.png"), (dir / "canvas.png").string(),
                                 std::string("sub/../../x.png")}) {
        INFO(f);
        const ApiResponse r = call(s, "POST", "/api/style/check", with_file(f));
        CHECK(r.status == 400);
        CHECK(error_of(r).find("inside the --style file's folder") != std::string::npos);
    }
}

TEST_CASE("studio API: saves go only to the named outputs, never over an input", "[studio]") {
    const std::filesystem::path dir = test::scratch_dir("studio-saves");
    const NocPack pack = small_pack();
    write_nocpack((dir / "in.nocpack").string(), pack);
    {
        StudioConfig c = config(pack);
        c.pack_path = (dir / "in.nocpack").string();
        Session s(std::move(c));
        CHECK(call(s, "POST", "/api/save/pack").status == 409);
        CHECK(call(s, "POST", "/api/save/style", kOutline).status == 409);
    }
    StudioConfig c = config(pack);
    c.pack_path = (dir / "in.nocpack").string();
    c.inputs = {c.pack_path};
    c.pack_out = (dir / "out.nocpack").string();
    c.style_out = (dir / "out.json").string();
    Session s(std::move(c));
    const ApiResponse saved = call(s, "POST", "/api/save/pack");
    REQUIRE(saved.status == 200);
    CHECK(read_nocpack((dir / "out.nocpack").string()).glyphs.size() == pack.glyphs.size());
    // A bad style is not saved, a good one reads back.
    CHECK(call(s, "POST", "/api/save/style", "{\"layers\": 3}").status == 400);
    CHECK_FALSE(std::filesystem::exists(dir / "out.json"));
    REQUIRE(call(s, "POST", "/api/save/style", kOutline).status == 200);
    CHECK(read_style_file((dir / "out.json").string()).layers.size() == 2);
    // An output that is an input (here: one a script could reach through a link) is refused.
    std::filesystem::create_symlink(dir / "in.nocpack", dir / "link.nocpack");
    StudioConfig d = config(pack);
    d.inputs = {(dir / "in.nocpack").string()};
    d.pack_out = (dir / "link.nocpack").string();
    Session s2(std::move(d));
    CHECK(call(s2, "POST", "/api/save/pack").status == 409);
}

TEST_CASE("studio API: info lists the pack's glyphs, the page has the token", "[studio]") {
    Session s(config(small_pack()));
    const json info = json::parse(call(s, "GET", "/api/info").body);
    REQUIRE(info["glyphs"].size() == 3);
    CHECK(info["glyphs"][0]["text"] == "a");
    CHECK(info["edit_frame"] == kEditFrame);
    const std::string page = studio_page("0123abcd");
    CHECK(page.find("<canvas id=\"frame\"") != std::string::npos);
    CHECK(page.find("/*STUDIO_JS*/") == std::string::npos); // the script is written in
    CHECK(page.find("X-Noc-Token") != std::string::npos);
}

TEST_CASE("studio API: edits run on the worker; cache mode changes the pack and a cancel does not",
          "[studio]") {
    const NocPack pack = small_pack();
    Session s(config(pack));
    // A target: the glyph's own frame with a square of ink beside it.
    const std::vector<float> own = s.glyph_frame(0);
    std::string target(std::size_t(kEditFrame) * kEditFrame, '\0');
    for (std::size_t i = 0; i < own.size(); ++i)
        target[i] = static_cast<char>(static_cast<unsigned char>(
            std::lround(std::min(1.0f, std::max(0.0f, own[i])) * 255.0f)));
    for (int y = 240; y < 272; ++y)
        for (int x = 440; x < 472; ++x)
            target[std::size_t(y) * kEditFrame + x] = static_cast<char>(255);
    const std::uint64_t generation = s.pack_generation();

    // Texture mode: a render of the edited texture, the pack as it was, and the text drawn with
    // the edited texture.
    const std::string text_body = json{{"text", "a"}, {"size", 64}}.dump();
    const ApiResponse text_before = call(s, "POST", "/api/render", text_body);
    ApiResponse r = call(s, "POST", "/api/edit", target,
                         {{"glyph", "0"}, {"mode", "texture"}, {"iterations", "4"}});
    REQUIRE(r.status == 202);
    s.jobs().wait_idle();
    json job = json::parse(call(s, "GET", "/api/job").body);
    CHECK(job["state"] == "done");
    CHECK(job["psnr_after"].get<double>() > 0);
    CHECK(call(s, "GET", "/api/job/texture").body.size() == own.size());
    CHECK(s.pack_generation() == generation);
    const ApiResponse text_after = call(s, "POST", "/api/render", text_body);
    REQUIRE(text_after.status == 200);
    CHECK(text_after.body != text_before.body);

    // A long edit cancelled while it runs leaves the pack as it was.
    r = call(s, "POST", "/api/edit", target, {{"glyph", "0"}, {"iterations", "5000"}});
    REQUIRE(r.status == 202);
    const std::uint64_t id = json::parse(r.body)["job"];
    while (s.jobs().status(id).iteration == 0 && s.jobs().status(id).state != "failed")
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    // The PSNR before is known while it runs (checked below against the end of an edit of the
    // same pack and target).
    const double early_psnr_before = s.jobs().status(id).psnr_before;
    CHECK(json::parse(call(s, "POST", "/api/job/cancel").body)["cancelled"] == true);
    s.jobs().wait_idle();
    CHECK(s.jobs().status(id).state == "cancelled");
    CHECK(s.pack_generation() == generation);
    CHECK(s.pack().params == pack.params);

    // Cache mode: the pack the session renders is the edited one.
    r = call(s, "POST", "/api/edit", target, {{"glyph", "0"}, {"iterations", "4"}});
    REQUIRE(r.status == 202);
    s.jobs().wait_idle();
    CHECK(s.jobs().status().state == "done");
    CHECK(s.jobs().status().psnr_before == Approx(early_psnr_before).epsilon(1e-6));
    CHECK(s.pack_generation() == generation + 1);
    CHECK(s.pack().params != pack.params);
    CHECK(s.pack().glyphs.size() == pack.glyphs.size());
}
