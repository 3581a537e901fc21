#include "noc/studio/studio_api.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/kernel_sources.hpp"
#include "noc/studio/web_files.hpp"
#include "noc/style/style_schema.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace noc::studio {

namespace {

using json = nlohmann::json;

[[noreturn]] void bad(const std::string& what) {
    throw Error(ErrorKind::InvalidArgument, what);
}

ApiResponse json_answer(const json& j, int status = 200) {
    ApiResponse r;
    r.status = status;
    r.body = j.dump();
    return r;
}

ApiResponse error_answer(int status, const std::string& what) {
    // One line: the page shows it beside the control.
    std::string line = what;
    for (char& c : line)
        if (c == '\n' || c == '\r') c = ' ';
    return json_answer({{"error", line}}, status);
}

int status_of(const Error& e) {
    switch (e.kind()) {
    case ErrorKind::InvalidArgument:
    case ErrorKind::MissingGlyph:
    case ErrorKind::Image:
        return 400;
    case ErrorKind::FileNotFound:
        return 404;
    case ErrorKind::Io:
        return 409;
    default:
        return 500;
    }
}

// The body as a JSON object, nesting at most a few levels (the API's requests are flat; a
// style travels as a string).
json body_object(const std::string& body) {
    json::parser_callback_t shallow = [](int depth, json::parse_event_t, json&) {
        if (depth > 4) bad("request: JSON nested deeper than 4 levels");
        return true;
    };
    json j;
    try {
        j = json::parse(body, shallow);
    } catch (const json::exception& e) {
        bad(std::string("request: invalid JSON: ") + e.what());
    }
    if (!j.is_object()) bad("request: the body must be a JSON object");
    return j;
}

std::string string_field(const json& j, const char* key, const std::string& fallback) {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_string()) bad(std::string(key) + ": must be a string");
    return j[key].get<std::string>();
}

double number_field(const json& j, const char* key, double fallback) {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_number()) bad(std::string(key) + ": must be a number");
    return j[key].get<double>();
}

long query_int(const ApiRequest& r, const char* key, long fallback, long lo, long hi) {
    const auto it = r.query.find(key);
    if (it == r.query.end()) return fallback;
    char* end = nullptr;
    const long v = std::strtol(it->second.c_str(), &end, 10);
    if (it->second.empty() || *end != '\0' || v < lo || v > hi)
        bad(std::string(key) + ": '" + it->second + "' is not an integer in [" +
            std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

std::string codepoint_text(std::uint32_t cp) {
    if (cp == kNoCodepoint || cp < 0x20 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return "";
    std::string s;
    if (cp < 0x80) {
        s += char(cp);
    } else if (cp < 0x800) {
        s += char(0xC0 | (cp >> 6));
        s += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        s += char(0xE0 | (cp >> 12));
        s += char(0x80 | ((cp >> 6) & 0x3F));
        s += char(0x80 | (cp & 0x3F));
    } else {
        s += char(0xF0 | (cp >> 18));
        s += char(0x80 | ((cp >> 12) & 0x3F));
        s += char(0x80 | ((cp >> 6) & 0x3F));
        s += char(0x80 | (cp & 0x3F));
    }
    return s;
}

ApiResponse info(Session& s) {
    const StudioConfig& c = s.config();
    const NocPack pack = s.pack();
    json glyphs = json::array();
    for (std::size_t i = 0; i < pack.glyphs.size(); ++i) {
        const PackGlyph& g = pack.glyphs[i];
        glyphs.push_back({{"index", i},
                          {"glyph_index", g.glyph_index},
                          {"codepoint", g.codepoint == kNoCodepoint ? -1 : long(g.codepoint)},
                          {"text", codepoint_text(g.codepoint)}});
    }
    return json_answer({{"pack", c.pack_path},
                        {"font", c.font_path.empty() ? "(embedded in the pack)" : c.font_path},
                        {"style", c.style_path},
                        {"pack_out", c.pack_out},
                        {"style_out", c.style_out},
                        {"glyphs", glyphs},
                        {"generation", s.pack_generation()},
                        {"edit_frame", kEditFrame},
                        {"max_text_bytes", kMaxTextBytes},
                        {"max_iterations", kMaxEditIterations}});
}

ApiResponse render(Session& s, const ApiRequest& req) {
    const json j = body_object(req.body);
    RenderRequest r;
    r.text = string_field(j, "text", "");
    r.size = static_cast<float>(number_field(j, "size", 64));
    r.padding = static_cast<float>(number_field(j, "padding", 16));
    parse_hex_color(string_field(j, "color", "#FFFFFF"), r.color, "color");
    parse_hex_color(string_field(j, "background", "#000000"), r.background, "background");
    r.style_json = string_field(j, "style", "");
    RenderResult out = s.render(r);
    ApiResponse a;
    const Rgba8Image& im = out.image;
    // Raw RGBA8, top row first: what a canvas's putImageData takes, exactly as rendered.
    a.content_type = "application/octet-stream";
    a.body.resize(im.pixels.size() * 4);
    for (std::size_t i = 0; i < im.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            a.body[4 * i + c] =
                static_cast<char>(static_cast<unsigned char>(im.pixels[i] >> (8 * c)));
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.3f", out.render_ms);
    a.headers.push_back({"X-Noc-Width", std::to_string(im.width)});
    a.headers.push_back({"X-Noc-Height", std::to_string(im.height)});
    a.headers.push_back({"X-Noc-Render-Ms", ms});
    std::snprintf(ms, sizeof ms, "%.3f", out.frame_ms);
    a.headers.push_back({"X-Noc-Frame-Ms", ms});
    a.headers.push_back({"X-Noc-Built", std::to_string(out.programs_built)});
    return a;
}

ApiResponse rgba_answer(const Rgba8Image& im) {
    ApiResponse a;
    a.content_type = "application/octet-stream";
    a.body.resize(im.pixels.size() * 4);
    for (std::size_t i = 0; i < im.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            a.body[4 * i + c] =
                static_cast<char>(static_cast<unsigned char>(im.pixels[i] >> (8 * c)));
    a.headers.push_back({"X-Noc-Width", std::to_string(im.width)});
    a.headers.push_back({"X-Noc-Height", std::to_string(im.height)});
    return a;
}

std::string ms_text(double ms) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", ms);
    return t;
}

ApiResponse scene(Session& s, const ApiRequest& req) {
    const json j = body_object(req.body);
    SceneRequest r;
    const double instances = number_field(j, "instances", 500);
    const double seed = number_field(j, "seed", 1);
    if (!(instances >= 1 && instances <= kMaxSceneInstances))
        bad("instances: must be in [1, " + std::to_string(kMaxSceneInstances) + "]");
    if (!(seed >= 0 && seed <= 9.0e15)) bad("seed: must be a whole number >= 0");
    r.instances = static_cast<std::uint32_t>(instances);
    r.seed = static_cast<std::uint64_t>(seed);
    r.width = static_cast<int>(std::clamp(number_field(j, "width", 960), -1.0, 1e6));
    r.height = static_cast<int>(std::clamp(number_field(j, "height", 540), -1.0, 1e6));
    r.min_size = static_cast<float>(number_field(j, "min_size", 8));
    r.max_size = static_cast<float>(number_field(j, "max_size", 64));
    if (j.contains("rotate")) {
        if (!j["rotate"].is_boolean()) bad("rotate: must be true or false");
        r.rotate = j["rotate"].get<bool>();
    }
    r.style_json = string_field(j, "style", "");
    const SceneResult out = s.scene(r);
    ApiResponse a = rgba_answer(out.image);
    a.headers.push_back({"X-Noc-Render-Ms", ms_text(out.render_ms)});
    a.headers.push_back({"X-Noc-Frame-Ms", ms_text(out.frame_ms)});
    a.headers.push_back({"X-Noc-Bin-Ms", ms_text(out.bin_ms)});
    a.headers.push_back({"X-Noc-Built", std::to_string(out.programs_built)});
    return a;
}

// An edit frame (kEditFrame² coverage values, top row first) as 8-bit grey bytes.
ApiResponse grey_frame_answer(const std::vector<float>& frame) {
    ApiResponse a;
    a.content_type = "application/octet-stream";
    a.body.resize(frame.size());
    for (std::size_t i = 0; i < frame.size(); ++i) {
        const float v = frame[i] < 0 ? 0.0f : frame[i] > 1 ? 1.0f : frame[i];
        a.body[i] = static_cast<char>(static_cast<unsigned char>(std::lround(v * 255.0f)));
    }
    a.headers.push_back({"X-Noc-Width", std::to_string(kEditFrame)});
    a.headers.push_back({"X-Noc-Height", std::to_string(kEditFrame)});
    return a;
}

ApiResponse style_check(Session& s, const ApiRequest& req) {
    const StyleGraph g = s.parse_page_style(req.body);
    std::size_t nodes = 0;
    for (const StyleLayer& l : g.layers)
        nodes += l.nodes.size();
    return json_answer({{"ok", true}, {"layers", g.layers.size()}, {"nodes", nodes}});
}

ApiResponse glyph_frame(Session& s, const ApiRequest& req) {
    const long glyph = query_int(req, "glyph", -1, 0, 0x7FFFFFFF);
    if (glyph < 0) bad("glyph: give ?glyph=INDEX");
    const std::vector<float> frame = s.glyph_frame(static_cast<std::uint32_t>(glyph));
    return grey_frame_answer(frame);
}

ApiResponse edit(Session& s, const ApiRequest& req) {
    EditRequest e;
    const long glyph = query_int(req, "glyph", -1, 0, 0x7FFFFFFF);
    if (glyph < 0) bad("glyph: give ?glyph=INDEX");
    e.glyph = static_cast<std::uint32_t>(glyph);
    e.iterations = static_cast<int>(query_int(req, "iterations", 60, 1, kMaxEditIterations));
    const std::string mode = req.query.count("mode") ? req.query.at("mode") : "cache";
    e.mode = parse_edit_mode(mode);
    const std::size_t n = std::size_t(kEditFrame) * kEditFrame;
    if (req.body.size() != n)
        bad("target: the body has " + std::to_string(req.body.size()) + " bytes, not " +
            std::to_string(kEditFrame) + "x" + std::to_string(kEditFrame) +
            " (one byte a pixel, 255 = ink)");
    e.target.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        e.target[i] = static_cast<float>(static_cast<unsigned char>(req.body[i])) / 255.0f;
    const std::uint64_t id = s.start_edit(std::move(e));
    return json_answer({{"job", id}}, 202);
}

json job_json(const JobStatus& j) {
    return {{"job", j.id},
            {"kind", j.kind},
            {"state", j.state},
            {"iteration", j.iteration},
            {"iterations", j.iterations},
            {"loss", j.loss},
            {"psnr_before", j.psnr_before},
            {"psnr_after", j.psnr_after},
            {"seconds", j.seconds},
            {"error", j.error}};
}

ApiResponse texture_result(Session& s) {
    const std::vector<float> frame = s.texture_result();
    if (frame.empty()) return error_answer(404, "no texture-mode edit has ended yet");
    return grey_frame_answer(frame);
}

ApiResponse route(Session& s, const ApiRequest& r) {
    const bool get = r.method == "GET" || r.method == "HEAD", post = r.method == "POST";
    const std::string& p = r.path;
    if (get && p == "/api/info") return info(s);
    if (get && p == "/api/style/schema") {
        ApiResponse a;
        a.body = style_schema_json();
        return a;
    }
    if (get && p == "/api/style") {
        ApiResponse a;
        a.body =
            s.config().style_text.empty() ? std::string("{\"layers\": []}") : s.config().style_text;
        return a;
    }
    if (post && p == "/api/style/check") return style_check(s, r);
    if (get && p == "/api/style/images") return json_answer({{"images", s.style_images()}});
    if (post && p == "/api/render") return render(s, r);
    if (post && p == "/api/scene") return scene(s, r);
    if (get && p == "/api/glyph") return glyph_frame(s, r);
    if (post && p == "/api/edit") return edit(s, r);
    if (get && p == "/api/job")
        return json_answer(job_json(
            s.jobs().status(static_cast<std::uint64_t>(query_int(r, "id", 0, 0, 0x7FFFFFFF)))));
    if (post && p == "/api/job/cancel")
        return json_answer({{"cancelled", s.jobs().cancel(static_cast<std::uint64_t>(
                                              query_int(r, "id", 0, 0, 0x7FFFFFFF)))}});
    if (get && p == "/api/job/texture") return texture_result(s);
    if (post && p == "/api/save/pack") return json_answer({{"path", s.save_pack()}});
    if (post && p == "/api/save/style") return json_answer({{"path", s.save_style(r.body)}});
    return error_answer(404, "no route " + r.method + " " + p);
}

} // namespace

void parse_hex_color(const std::string& s, float out[4], const std::string& what) {
    out[3] = 1.0f;
    if ((s.size() != 7 && s.size() != 9) || s[0] != '#')
        bad(what + ": '" + s + "' is not #RRGGBB or #RRGGBBAA");
    for (std::size_t i = 1; i < s.size(); ++i)
        if (!std::isxdigit(static_cast<unsigned char>(s[i])))
            bad(what + ": '" + s + "' is not #RRGGBB or #RRGGBBAA");
    for (std::size_t c = 0; c < (s.size() - 1) / 2; ++c)
        out[c] = static_cast<float>(std::stoul(s.substr(1 + 2 * c, 2), nullptr, 16)) / 255.0f;
}

std::string studio_page(const std::string& token) {
    const KernelSourceSet files = web_files();
    std::string page = files.find("index.html");
    auto put = [&](const std::string& mark, const std::string& text) {
        const std::size_t at = page.find(mark);
        if (at != std::string::npos) page.replace(at, mark.size(), text);
    };
    put("/*STUDIO_CSS*/", files.find("studio.css"));
    put("/*STUDIO_JS*/", files.find("studio.js"));
    put("STUDIO_TOKEN", token);
    return page;
}

ApiResponse handle_api(Session& session, const ApiRequest& request) {
    try {
        return route(session, request);
    } catch (const Error& e) {
        return error_answer(status_of(e), e.what());
    } catch (const std::exception& e) {
        return error_answer(500, e.what());
    }
}

} // namespace noc::studio
