// noc studio's live render: a parameter change on a 40-glyph text, from the request to the frame
// (studio_api's /api/render, as the page's requests reach it), for a style whose kernel is built
// already and for a new one (its build in the render). The browser test (tests/studio/) measures
// the same from the page's change to its canvas.
//
//   bench_studio [--runs 15]
#include "bench_util.hpp"

#include "support/test_helpers.hpp"

#include "noc/studio/studio_api.hpp"

#include <cstdio>
#include <string>
#include <vector>

using namespace noc;
using namespace noc::studio;

namespace {

std::string style(double width, double opacity) {
    char s[512];
    std::snprintf(s, sizeof s,
                  "{\"layers\": [{\"nodes\": [{\"type\": \"solid\", \"color\": \"#3050C0\"}, "
                  "{\"type\": \"outline\", \"width\": \"%.3fpx\"}]}, {\"opacity\": %.3f, "
                  "\"nodes\": [{\"type\": \"linear_gradient\", \"stops\": [[0, \"#F0E0A0\"], "
                  "[1, \"#C06020\"]]}]}]}",
                  width, opacity);
    return s;
}

std::string body(const std::string& text, const std::string& st) {
    std::string quoted;
    for (char c : st)
        quoted += c == '"' ? std::string("\\\"") : std::string(1, c);
    return "{\"text\": \"" + text + "\", \"size\": 64, \"style\": \"" + quoted + "\"}";
}

double render_ms(Session& s, const std::string& text, const std::string& st) {
    ApiRequest r;
    r.method = "POST";
    r.path = "/api/render";
    r.body = body(text, st);
    const double t0 = bench::now_s();
    const ApiResponse a = handle_api(s, r);
    const double t = (bench::now_s() - t0) * 1e3;
    if (a.status != 200) throw std::runtime_error(a.body);
    return t;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const bench::Options opt(argc, argv);
        const int runs = opt.get_int("--runs", 15, 3);
        const std::string font = "Arimo-Regular.ttf";
        const std::string chars = "nocstudi";
        StudioConfig c;
        c.pack_path = "bench.nocpack";
        c.pack = test::random_glyph_pack(
            font, test::prepared_glyphs(font, std::vector<char32_t>(chars.begin(), chars.end())),
            3);
        c.font_path = test::font_path(font);
        Session s(std::move(c));
        const std::string text = "noc studio noc studio noc studio noc studio noc stud";
        int glyphs = 0;
        for (char ch : text)
            glyphs += ch != ' ';
        // The renderer, the first build; then the layer's opacity below 1 (a new shape of graph:
        // one more build), and after it new numbers only.
        const double first = render_ms(s, text, style(3, 1));
        const double reshaped = render_ms(s, text, style(3, 0.9));
        std::vector<double> cached, fresh;
        for (int i = 0; i < runs; ++i)
            fresh.push_back(render_ms(s, text, style(3 + 0.125 * (i + 1), 0.9 - 0.01 * i)));
        for (int i = 0; i < runs; ++i)
            cached.push_back(render_ms(s, text, style(3 + 0.125 * (i % 4 + 1), 0.9)));
        std::printf("noc studio: a parameter change on a %d-glyph text at 64 px, /api/render "
                    "(layout, frame, read-back)\n",
                    glyphs);
        std::printf("device: %s; median of %d runs\n\n", test::runtime().info().name.c_str(), runs);
        std::printf("| style | ms (median) | ms (max) |\n|---|---|---|\n");
        std::printf("| first render (the renderer made, inference, first build) | %.1f | %.1f |\n",
                    first, first);
        std::printf("| a new shape of graph (an opacity below 1: one more build) | %.1f | %.1f |\n",
                    reshaped, reshaped);
        std::printf("| a new parameter value | %.1f | %.1f |\n", bench::median(fresh),
                    bench::maximum(fresh));
        std::printf("| a value rendered before | %.1f | %.1f |\n", bench::median(cached),
                    bench::maximum(cached));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_studio: %s\n", e.what());
        return 1;
    }
}
