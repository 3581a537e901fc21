// Colours and effects as the command line spells them: accepted spellings give the right
// numbers, everything else is an InvalidArgument naming the option.
#include "noc/cli/options.hpp"
#include "noc/cli/style_options.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace noc;
using noc::cli::parse_color;
using noc::cli::parse_effect;
using noc::cli::parse_effect_options;

namespace {

// Expects `f` to throw InvalidArgument whose message holds `what` and `input`.
template <typename F>
void require_invalid(F&& f, const std::string& what, const std::string& input) {
    try {
        f();
        FAIL("accepted '" << input << "'");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::InvalidArgument);
        INFO(e.what());
        CHECK(std::string(e.what()).find(what) != std::string::npos);
        CHECK(std::string(e.what()).find("'" + input + "'") != std::string::npos);
    }
}

void check_color(const float c[4], float r, float g, float b, float a) {
    CHECK(c[0] == Approx(r));
    CHECK(c[1] == Approx(g));
    CHECK(c[2] == Approx(b));
    CHECK(c[3] == Approx(a));
}

// The effect options parsed from a command line ("noc render ..." after the command), as the
// commands parse them.
struct CommandLine {
    CLI::App app;
    cli::EffectOptions options;
    std::vector<std::string> positional;
    explicit CommandLine(std::vector<std::string> words) {
        cli::add_effect_options(app, options);
        app.add_option("TEXT", positional);
        std::vector<char*> argv;
        std::string name = "render";
        argv.push_back(name.data());
        for (std::string& w : words)
            argv.push_back(w.data());
        app.parse(static_cast<int>(argv.size()), argv.data());
    }
    const cli::EffectOptions& args() const { return options; }
};

// Parses `words` with `define`'s options; returns CLI11's message, or "" when they parse.
template <typename F> std::string parse_error(F&& define, std::vector<std::string> words) {
    CLI::App app;
    define(app);
    std::vector<char*> argv;
    std::string name = "noc";
    argv.push_back(name.data());
    for (std::string& w : words)
        argv.push_back(w.data());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        return e.what();
    }
    return {};
}

} // namespace

TEST_CASE("colours parse from hex and from components", "[cli][style]") {
    float c[4] = {0.3f, 0.3f, 0.3f, 0.3f}; // stale values must not survive
    parse_color("#FF8000", c, "--color");
    check_color(c, 1, 128.0f / 255, 0, 1);
    parse_color("#ff800080", c, "--color");
    check_color(c, 1, 128.0f / 255, 0, 128.0f / 255);
    parse_color("#00FF00C0", c, "--color");
    check_color(c, 0, 1, 0, 192.0f / 255);
    float d[4] = {0.3f, 0.3f, 0.3f, 0.3f};
    parse_color("0.5,0.25,1", d, "--color");
    check_color(d, 0.5f, 0.25f, 1, 1);
    parse_color("0.5,0.25,1,0.5", d, "--color");
    check_color(d, 0.5f, 0.25f, 1, 0.5f);
    parse_color("0,0,0,0", d, "--color");
    check_color(d, 0, 0, 0, 0);
}

TEST_CASE("bad colours name the option", "[cli][style]") {
    for (const char* s : {"#FFF", "#FF80", "#FF80001", "#GG0000", "#FF8000ZZ", "1.5,0,0",
                          "0,0,-0.1", "0.5,0.5", "0,0,0,2", "red", ""}) {
        INFO(s);
        float c[4];
        require_invalid([&] { parse_color(s, c, "--background"); }, "--background", s);
    }
}

TEST_CASE("effects parse numbers then an optional colour", "[cli][style]") {
    float v[3] = {9, 9, 9};
    float c[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    parse_effect("2", 1, 0, v, c, "--outline");
    CHECK(v[0] == 2.0f);
    CHECK(v[1] == 9.0f); // only the numbers given are written
    check_color(c, 0.1f, 0.2f, 0.3f, 0.4f);

    parse_effect("2.5,#00FF00", 1, 0, v, c, "--outline");
    CHECK(v[0] == 2.5f);
    check_color(c, 0, 1, 0, 1);

    float s[3] = {9, 9, 9};
    parse_effect("3,-1,0.5,#000000C0", 2, 1, s, c, "--shadow");
    CHECK(s[0] == 3.0f);
    CHECK(s[1] == -1.0f);
    CHECK(s[2] == 0.5f);
    check_color(c, 0, 0, 0, 192.0f / 255);

    float t[3] = {9, 9, 9};
    parse_effect("-4,1e1", 2, 1, t, c, "--shadow");
    CHECK(t[0] == -4.0f);
    CHECK(t[1] == 10.0f);
    CHECK(t[2] == 9.0f);
}

TEST_CASE("bad effects name the option", "[cli][style]") {
    struct Case {
        const char* text;
        int numbers, optional;
        const char* quoted; // what the message quotes: the text, or the colour part
    };
    for (const Case& k :
         {Case{"", 1, 0, ""}, Case{"#FF0000", 1, 0, "#FF0000"}, Case{"1,2", 1, 0, "1,2"},
          Case{"3", 2, 1, "3"}, Case{"1,2,3,4", 2, 1, "1,2,3,4"}, Case{"abc", 1, 0, "abc"},
          Case{"2x", 1, 0, "2x"}, Case{"1,,2", 2, 1, "1,,2"}, Case{"inf", 1, 0, "inf"},
          Case{"nan", 1, 0, "nan"}, Case{"1e40", 1, 0, "1e40"},
          Case{"2,#GG0000", 1, 0, "#GG0000"}}) {
        INFO(k.text);
        float v[3], c[4];
        require_invalid([&] { parse_effect(k.text, k.numbers, k.optional, v, c, "--fx"); }, "--fx",
                        k.quoted);
    }
}

TEST_CASE("effect options fill the style from the command line", "[cli][style]") {
    SECTION("outline, glow and a shadow in the default colour") {
        CommandLine cl({"--outline", "2,#FF0000", "--glow=3", "--shadow", "-1,2", "text"});
        EffectStyle fx;
        parse_effect_options(cl.args(), fx);
        CHECK(fx.outline_width == 2.0f);
        check_color(fx.outline_color, 1, 0, 0, 1);
        CHECK(fx.glow_radius == 3.0f);
        check_color(fx.glow_color, 1, 1, 1, 1); // the default glow colour stays
        CHECK(fx.shadow_offset[0] == -1.0f);
        CHECK(fx.shadow_offset[1] == 2.0f);
        CHECK(fx.shadow_softness == 0.0f);
        check_color(fx.shadow_color, 0, 0, 0, 0.6f); // black at 60 %
        CHECK(fx.any());
    }
    SECTION("a shadow with softness and colour") {
        CommandLine cl({"--shadow", "1.5,-2,3,#FF000080"});
        EffectStyle fx;
        parse_effect_options(cl.args(), fx);
        CHECK(fx.shadow_offset[0] == 1.5f);
        CHECK(fx.shadow_offset[1] == -2.0f);
        CHECK(fx.shadow_softness == 3.0f);
        check_color(fx.shadow_color, 1, 0, 0, 128.0f / 255);
        CHECK(fx.outline_width == 0.0f);
        CHECK(fx.glow_radius == 0.0f);
    }
    SECTION("no options leave the style as it was") {
        CommandLine cl({"text"});
        EffectStyle fx;
        parse_effect_options(cl.args(), fx);
        CHECK_FALSE(fx.any());
        check_color(fx.shadow_color, 0, 0, 0, 0);
    }
    SECTION("bad values name their option") {
        CommandLine too_few({"--shadow", "1"});
        EffectStyle fx;
        require_invalid([&] { parse_effect_options(too_few.args(), fx); }, "--shadow", "1");
        // Parsed, but out of the style's range.
        CommandLine huge({"--outline", "2000"});
        CHECK_THROWS_AS(parse_effect_options(huge.args(), fx), Error);
        CommandLine bad_colour({"--glow", "2,#12345"});
        require_invalid([&] { parse_effect_options(bad_colour.args(), fx); }, "--glow", "#12345");
    }
}

TEST_CASE("component colours take no trailing characters", "[cli][style]") {
    float c[4] = {0, 0, 0, 0};
    CHECK_THROWS_AS(noc::cli::parse_color("0.5,0.25,1abc", c, "--color"), noc::Error);
    CHECK_THROWS_AS(noc::cli::parse_color("0.5,0.25,1,0.5,9", c, "--color"), noc::Error);
    CHECK_THROWS_AS(noc::cli::parse_color("0.5,,1", c, "--color"), noc::Error);
    noc::cli::parse_color("0.5,0.25,1", c, "--color");
    CHECK(c[3] == 1.0f);
}

TEST_CASE("numbers are taken whole and within their range", "[cli][args]") {
    double lr = 1, offset = 1;
    int size = 64;
    auto define = [&](CLI::App& app) {
        cli::add_number(app, "--lr", lr, 1e-12, 1e30, "");
        cli::add_number(app, "--near-offset", offset, 0.5, 64, "");
        cli::add_int(app, "--size", size, 8, 2048, "");
    };
    CHECK_THAT(parse_error(define, {"--lr", "0.02x"}),
               Catch::Contains("--lr") && Catch::Contains("expects a number, got '0.02x'"));
    CHECK_THAT(parse_error(define, {"--lr", "abc"}), Catch::Contains("--lr"));
    CHECK_THAT(parse_error(define, {"--lr", "-1"}),
               Catch::Contains("--lr") && Catch::Contains("must be in 1e-12..1e+30"));
    CHECK_THAT(parse_error(define, {"--lr=inf"}), Catch::Contains("--lr"));
    CHECK_THAT(parse_error(define, {"--lr", "nan"}), Catch::Contains("--lr"));
    CHECK_THAT(parse_error(define, {"--near-offset", "0.25"}),
               Catch::Contains("--near-offset") && Catch::Contains("must be in 0.5..64"));
    CHECK_THAT(parse_error(define, {"--size", "4"}),
               Catch::Contains("--size") && Catch::Contains("must be in 8..2048"));
    CHECK_THAT(parse_error(define, {"--size", "1.5"}),
               Catch::Contains("--size") && Catch::Contains("expects an integer"));
    CHECK(parse_error(define, {"--lr", "0.25", "--size=100"}).empty());
    CHECK(lr == 0.25);
    CHECK(size == 100);
    CHECK(offset == 1); // absent: the default stays
}

TEST_CASE("a mistyped name finds the name meant", "[cli][args]") {
    const std::vector<std::string> names = {"--iterations", "--batch", "--size", "--seed"};
    CHECK(cli::closest_name("--iteratons", names) == "--iterations");
    CHECK(cli::closest_name("--itreations", names) == "--iterations");
    CHECK(cli::closest_name("--bacth", names) == "--batch");
    CHECK(cli::closest_name("--frobnicate", names).empty());
    CHECK(cli::closest_name("rendr", {"render", "scene", "edit"}) == "render");
}
