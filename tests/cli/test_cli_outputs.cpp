// The `noc` commands run in-process (noc::cli::run) and what they write read back: textures
// equal to the library's grids and inferences, renders equal to the real-time renderer with the
// requested colours, packs holding the requested training settings, metrics.json agreeing with
// its own renders, and every error kind giving its exit code and leaving no file behind.
// Bakes are tiny (20 iterations, batch 256, two glyphs).
#include "noc/cli/commands.hpp"
#include "noc/eval/metrics.hpp"
#include "noc/geometry/coverage_reference.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/render/render_path.hpp"
#include "noc/runtime/device.hpp"
#include "noc/runtime/errors.hpp"
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace noc;
namespace fs = std::filesystem;

namespace {

const char* kFont = "Arimo-Regular.ttf";
const char* kStem = "Arimo-Regular";

// Everything a file descriptor receives while this lives, into a temporary file.
class Capture {
  public:
    explicit Capture(int fd) : fd_(fd) {
        std::fflush(fd == 1 ? stdout : stderr);
        file_ = std::tmpfile();
        REQUIRE(file_);
        saved_ = dup(fd_);
        REQUIRE(saved_ >= 0);
        REQUIRE(dup2(fileno(file_), fd_) >= 0);
    }
    std::string finish() {
        std::fflush(fd_ == 1 ? stdout : stderr);
        dup2(saved_, fd_);
        close(saved_);
        std::string text;
        std::rewind(file_);
        char buf[4096];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, file_)) > 0;)
            text.append(buf, n);
        std::fclose(file_);
        file_ = nullptr;
        return text;
    }
    ~Capture() {
        if (file_) finish();
    }

  private:
    int fd_, saved_ = -1;
    std::FILE* file_ = nullptr;
};

struct Ran {
    int rc = -1;
    std::string out, err;
};

// Runs `noc <words...>` in-process, stdout and stderr captured.
Ran noc_run(std::vector<std::string> words) {
    words.insert(words.begin(), "noc");
    std::vector<char*> argv;
    for (std::string& w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);
    Ran r;
    Capture out(1), err(2);
    r.rc = cli::run(static_cast<int>(words.size()), argv.data());
    r.err = err.finish();
    r.out = out.finish();
    return r;
}

std::string log_of(const Ran& r) {
    return "exit " + std::to_string(r.rc) + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" + r.err;
}

// Sets an environment variable while it lives; restores what was there (or its absence).
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const std::string& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (old_)
            setenv(name_, old_->c_str(), 1);
        else
            unsetenv(name_);
    }

  private:
    const char* name_;
    std::optional<std::string> old_;
};

// The files (anything but folders) under dir, recursively.
std::vector<std::string> files_under(const fs::path& dir) {
    std::vector<std::string> found;
    if (!fs::exists(dir)) return found;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (!e.is_directory()) found.push_back(e.path().string());
    return found;
}

// A two-glyph pack (a, b of Arimo), baked once per process by `noc bake`; its folder goes
// when the process ends.
struct TinyPack {
    fs::path dir, pack;
    TinyPack() : dir(test::scratch_dir("cli-pack")), pack(dir / "tiny.nocpack") {
        Ran r = noc_run({"bake", test::font_path(kFont), "--chars", "ab", "-o", pack.string(),
                         "--iterations", "20", "--batch", "256", "--no-error-report"});
        INFO(log_of(r));
        REQUIRE(r.rc == 0);
        REQUIRE(fs::is_regular_file(pack));
    }
    ~TinyPack() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

const fs::path& tiny_pack() {
    static const TinyPack tiny;
    return tiny.pack;
}

double max_diff(const std::vector<float>& a, const std::vector<float>& b) {
    REQUIRE(a.size() == b.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        double d = std::fabs(double(a[i]) - double(b[i]));
        if (std::isnan(d)) return d; // a NaN anywhere fails every bound
        worst = std::max(worst, d);
    }
    return worst;
}

std::vector<float> clamp01(std::vector<float> v) {
    for (float& x : v)
        x = std::min(1.0f, std::max(0.0f, x));
    return v;
}

// A 16-bit PNG holds round(v * 65535): within half a step, plus float slack.
const double kPng16 = 0.5 / 65535 + 1e-6;

// Reads a one-channel image of size×size.
std::vector<float> read_gray(const fs::path& path, int size) {
    INFO(path.string());
    REQUIRE(fs::is_regular_file(path));
    ImageData img = read_image(path.string());
    REQUIRE(img.width == size);
    REQUIRE(img.height == size);
    REQUIRE(img.channels == 1);
    return img.pixels;
}

// An RGBA8 PNG back in the renderer's packed form (R in the low byte).
Rgba8Image read_rgba8(const fs::path& path) {
    INFO(path.string());
    REQUIRE(fs::is_regular_file(path));
    ImageData img = read_image(path.string());
    REQUIRE(img.channels == 4);
    Rgba8Image out;
    out.width = img.width;
    out.height = img.height;
    out.pixels.resize(std::size_t(img.width) * img.height);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) {
        std::uint32_t p = 0;
        for (int c = 0; c < 4; ++c) {
            long v = std::lround(img.pixels[4 * i + c] * 255.0f);
            p |= std::uint32_t(std::min(255L, std::max(0L, v))) << (8 * c);
        }
        out.pixels[i] = p;
    }
    return out;
}

int channel(std::uint32_t p, int c) {
    return int((p >> (8 * c)) & 255);
}

bool near_rgb(std::uint32_t p, int r, int g, int b, int tol = 1) {
    return std::abs(channel(p, 0) - r) <= tol && std::abs(channel(p, 1) - g) <= tol &&
           std::abs(channel(p, 2) - b) <= tol && channel(p, 3) == 255;
}

std::size_t count_if_px(const Rgba8Image& img, bool (*pred)(std::uint32_t)) {
    return static_cast<std::size_t>(std::count_if(img.pixels.begin(), img.pixels.end(), pred));
}

// Pixels that differ between two frames; a frame of another size differs everywhere.
std::size_t differing_pixels(const Rgba8Image& a, const Rgba8Image& b) {
    if (a.width != b.width || a.height != b.height)
        return std::max(a.pixels.size(), b.pixels.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        n += a.pixels[i] != b.pixels[i];
    return n;
}

void set_rgba(float out[4], int r, int g, int b, int a = 255) {
    const int v[4] = {r, g, b, a};
    for (int c = 0; c < 4; ++c)
        out[c] = static_cast<float>(v[c]) / 255.0f; // as --color "#RRGGBB" reads them
}

// The number after `"psnr":` in the `which` scores ("cache" or "vector") of one glyph's entry
// of metrics.json; fails on a missing entry and on anything that is not a finite number.
double glyph_psnr(const std::string& json, const std::string& font, char32_t cp,
                  const std::string& which) {
    std::string head = "\"font\":\\s*\"" + font + "\"\\s*,\\s*\"codepoint\":\\s*" +
                       std::to_string(static_cast<unsigned long>(cp)) + "\\s*,\\s*";
    std::string tail = "\"psnr\":\\s*([^,\\s}]+)";
    std::string mid = which == "cache" ? "\"cache\":\\s*\\{\\s*"
                                       : "\"cache\":\\s*\\{[^}]*\\}\\s*,\\s*\"vector\":\\s*\\{\\s*";
    std::smatch m;
    INFO("metrics.json: " << json);
    INFO("looking for the " << which << " PSNR of " << font << " U+" << std::hex << cp);
    REQUIRE(std::regex_search(json, m, std::regex(head + mid + tail)));
    std::string text = m[1].str();
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    INFO("value: " << text);
    REQUIRE(end == text.c_str() + text.size());
    REQUIRE(std::isfinite(v));
    return v;
}

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST_CASE("noc sdf writes the exact grids with the top row first", "[cli][outputs]") {
    fs::path dir = test::scratch_dir("cli-sdf");
    Ran r = noc_run({"sdf", test::font_path(kFont), "--chars", "ab", "--out", dir.string()});
    INFO(log_of(r));
    REQUIRE(r.rc == 0);

    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs(kFont, {U'a', U'b'});
    std::vector<SdfGrid> grids = test::exact_grids(test::runtime(), glyphs, 64);
    const char* labels[] = {"U+0061", "U+0062"};
    for (int g = 0; g < 2; ++g) {
        INFO(labels[g]);
        fs::path base = dir / kStem / labels[g];
        std::vector<float> png = read_gray(base.string() + ".png", 64);
        std::vector<float> exr = read_gray(base.string() + ".exr", 64);
        const std::vector<float>& want = grids[g].sdf;
        CHECK(max_diff(png, want) <= kPng16);
        CHECK(max_diff(exr, want) == 0); // EXR holds the floats themselves
        // The check sees orientation: the grid upside down is far from it.
        std::vector<float> flipped(want.size());
        for (int y = 0; y < 64; ++y)
            std::copy_n(want.begin() + (63 - y) * 64, 64, flipped.begin() + y * 64);
        CHECK(max_diff(png, flipped) > 0.1);
    }
    // Nothing but the promised files (no temporaries, no render without --render).
    CHECK(files_under(dir).size() == 4);
    fs::remove_all(dir);
}

TEST_CASE("noc infer writes the textures of noc::infer at any size", "[cli][outputs]") {
    const fs::path& pack_path = tiny_pack();
    NocPack pack = read_nocpack(pack_path.string());
    REQUIRE(pack.glyphs.size() == 2);
    fs::path dir = test::scratch_dir("cli-infer");
    for (int size : {0, 128}) {
        INFO("size " << size);
        fs::path out = dir / std::to_string(size);
        std::vector<std::string> words = {"infer", pack_path.string(), "--out", out.string()};
        if (size) words.insert(words.end(), {"--size", std::to_string(size)});
        Ran r = noc_run(words);
        INFO(log_of(r));
        REQUIRE(r.rc == 0);
        InferredTextures want = infer(test::runtime(), pack, size);
        const int S = size ? size : 64;
        REQUIRE(want.size == S);
        for (std::size_t g = 0; g < pack.glyphs.size(); ++g) {
            std::string label = codepoint_label(pack.glyphs[g].codepoint);
            INFO(label);
            std::vector<float> t(want.texture(g), want.texture(g) + std::size_t(S) * S);
            // The folder is named after the pack file.
            fs::path base = out / "tiny" / label;
            CHECK(max_diff(read_gray(base.string() + ".png", S), clamp01(t)) <= kPng16);
            CHECK(max_diff(read_gray(base.string() + ".exr", S), t) == 0);
        }
        CHECK(files_under(out).size() == 4);
    }
    fs::remove_all(dir);
}

TEST_CASE("noc render draws what TextRenderer draws in the requested colours", "[cli][outputs]") {
    const fs::path& pack_path = tiny_pack();
    fs::path dir = test::scratch_dir("cli-render");
    const std::vector<std::string> common = {
        "render",  pack_path.string(), "--text",  "ab",     "--color",
        "#FF8000", "--background",     "#102030", "--size", "48"};
    auto run_render = [&](const std::string& name, const std::vector<std::string>& extra) {
        std::vector<std::string> words = common;
        words.insert(words.end(), extra.begin(), extra.end());
        fs::path out = dir / (name + ".png");
        words.insert(words.end(), {"-o", out.string()});
        Ran r = noc_run(words);
        INFO(log_of(r));
        REQUIRE(r.rc == 0);
        return read_rgba8(out);
    };

    TextRenderer renderer(test::runtime(), {read_nocpack(pack_path.string())},
                          test::font_path(kFont));
    TextStyle style;
    style.size_px = 48;
    set_rgba(style.color, 255, 128, 0);
    FrameStyle frame;
    set_rgba(frame.background, 16, 32, 48);
    auto expect_same = [&](const Rgba8Image& got, const FrameStyle& f) {
        Rgba8Image want = renderer.render("ab", style, f);
        REQUIRE(got.width == want.width);
        REQUIRE(got.height == want.height);
        CHECK(test::max_channel_diff(got.pixels, want.pixels) <= 1);
    };

    Rgba8Image plain = run_render("plain", {});
    expect_same(plain, frame);
    // The background fills the corners; full-coverage ink has the requested colour.
    CHECK(near_rgb(plain.pixels.front(), 16, 32, 48));
    CHECK(near_rgb(plain.pixels.back(), 16, 32, 48));
    auto ink = [](std::uint32_t p) { return near_rgb(p, 255, 128, 0); };
    auto background = [](std::uint32_t p) { return near_rgb(p, 16, 32, 48); };
    auto green = [](std::uint32_t p) {
        return channel(p, 1) >= 200 && channel(p, 0) <= 80 && channel(p, 2) <= 80;
    };
    CHECK(count_if_px(plain, ink) > 50);
    CHECK(count_if_px(plain, background) > plain.pixels.size() / 4);
    CHECK(count_if_px(plain, green) == 0);

    FrameStyle outlined = frame;
    outlined.effects.outline_width = 2;
    set_rgba(outlined.effects.outline_color, 0, 255, 0);
    Rgba8Image outline = run_render("outline", {"--outline", "2,#00FF00"});
    expect_same(outline, outlined);
    CHECK(count_if_px(outline, green) > 50);
    CHECK(count_if_px(outline, ink) > 20);

    // Effects below the clamps of the SDF's reach (at 48 px a texel is under a pixel), in
    // colours other than the defaults, so a size or colour that does not arrive shows.
    FrameStyle glowing = frame;
    glowing.effects.glow_radius = 2;
    set_rgba(glowing.effects.glow_color, 255, 255, 0);
    Rgba8Image glow = run_render("glow", {"--glow", "2,#FFFF00"});
    expect_same(glow, glowing);
    CHECK(differing_pixels(glow, plain) > 100);
    FrameStyle white_glow = glowing;
    set_rgba(white_glow.effects.glow_color, 255, 255, 255);
    CHECK(differing_pixels(renderer.render("ab", style, white_glow), glow) > 20);
    FrameStyle narrow_glow = glowing;
    narrow_glow.effects.glow_radius = 1;
    CHECK(differing_pixels(renderer.render("ab", style, narrow_glow), glow) > 20);

    FrameStyle shadowed = frame;
    shadowed.effects.shadow_offset[0] = 1;
    shadowed.effects.shadow_offset[1] = 2;
    shadowed.effects.shadow_softness = 1;
    set_rgba(shadowed.effects.shadow_color, 0, 0, 0, 192);
    Rgba8Image shadow = run_render("shadow", {"--shadow", "1,2,1,#000000C0"});
    expect_same(shadow, shadowed);
    CHECK(differing_pixels(shadow, plain) > 100);
    // The comparison sees the offsets' order.
    FrameStyle swapped = shadowed;
    std::swap(swapped.effects.shadow_offset[0], swapped.effects.shadow_offset[1]);
    CHECK(differing_pixels(renderer.render("ab", style, swapped), shadow) > 20);
    fs::remove_all(dir);
}

TEST_CASE("noc bake records the training options it was given", "[cli][outputs]") {
    fs::path dir = test::scratch_dir("cli-bake-options");
    fs::path custom = dir / "custom.nocpack";
    Ran r = noc_run({"bake", test::font_path(kFont), "--chars", "a", "-o", custom.string(),
                     "--iterations", "20", "--batch", "256", "--no-error-report", "--mix",
                     "50,30,20", "--near-offset", "0.25", "--lr", "0.02", "--seed", "3"});
    INFO(log_of(r));
    REQUIRE(r.rc == 0);
    NocPack p = read_nocpack(custom.string());
    REQUIRE(p.has_training);
    CHECK(p.training.frac_centres == Approx(0.5).margin(1e-12));
    CHECK(p.training.frac_near == Approx(0.30).margin(1e-12)); // not 25/25: a swap would hide
    CHECK(p.training.samples.near_offset == Approx(0.25).margin(1e-12));
    CHECK(p.training.lr == Approx(0.02).margin(1e-12));
    CHECK(p.training.seed == 3);
    CHECK(p.training.iterations == 20);
    CHECK(p.training.batch == 256);

    // Without the options the pack holds the defaults, so the values above came from them, and
    // the models differ (the seed, rate and mix reached the training).
    fs::path plain = dir / "plain.nocpack";
    r = noc_run({"bake", test::font_path(kFont), "--chars", "a", "-o", plain.string(),
                 "--iterations", "20", "--batch", "256", "--no-error-report"});
    REQUIRE(r.rc == 0);
    NocPack d = read_nocpack(plain.string());
    TrainSettings defaults;
    CHECK(d.training.frac_centres == defaults.frac_centres);
    CHECK(d.training.frac_near == defaults.frac_near);
    CHECK(d.training.samples.near_offset == defaults.samples.near_offset);
    CHECK(d.training.lr == defaults.lr);
    CHECK(d.training.seed == 1);
    CHECK(d.training.frac_centres != p.training.frac_centres);
    CHECK(d.training.frac_near != p.training.frac_near);
    CHECK(d.training.samples.near_offset != p.training.samples.near_offset);
    CHECK(d.training.lr != p.training.lr);
    REQUIRE(d.params.size() == p.params.size());
    CHECK(d.params != p.params);
    // The seed alone changes the models.
    fs::path reseeded = dir / "seed4.nocpack";
    r = noc_run({"bake", test::font_path(kFont), "--chars", "a", "-o", reseeded.string(),
                 "--iterations", "20", "--batch", "256", "--no-error-report", "--mix", "50,30,20",
                 "--near-offset", "0.25", "--lr", "0.02", "--seed", "4"});
    REQUIRE(r.rc == 0);
    NocPack s4 = read_nocpack(reseeded.string());
    CHECK(s4.training.seed == 4);
    CHECK(s4.training.lr == p.training.lr);
    REQUIRE(s4.params.size() == p.params.size());
    CHECK(s4.params != p.params);

    // noc info prints the settings and, with --glyphs, one line per glyph.
    Ran info = noc_run({"info", custom.string(), "--glyphs"});
    INFO(log_of(info));
    REQUIRE(info.rc == 0);
    CHECK(info.out.find("seed 3") != std::string::npos);
    CHECK(info.out.find("lr 0.02") != std::string::npos);
    CHECK(info.out.find("mix 50/30/20") != std::string::npos);
    CHECK(info.out.find("near offset 0.25") != std::string::npos);
    CHECK(info.out.find(" U+0061 glyph ") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("noc info --glyphs prints one line per glyph", "[cli][outputs]") {
    const fs::path& pack_path = tiny_pack();
    Ran with = noc_run({"info", pack_path.string(), "--glyphs"});
    Ran without = noc_run({"info", pack_path.string()});
    INFO(log_of(with));
    REQUIRE(with.rc == 0);
    REQUIRE(without.rc == 0);
    std::regex line("(^|\n)  U\\+(0061|0062) glyph [0-9]+: advance ");
    auto lines = [&](const std::string& s) {
        return std::distance(std::sregex_iterator(s.begin(), s.end(), line),
                             std::sregex_iterator());
    };
    CHECK(lines(with.out) == 2);
    CHECK(with.out.find("U+0061 glyph") < with.out.find("U+0062 glyph"));
    CHECK(lines(without.out) == 0);
}

TEST_CASE("noc eval metrics.json scores the renders it writes", "[cli][outputs]") {
    const fs::path& pack_path = tiny_pack();
    NocPack pack = read_nocpack(pack_path.string());
    fs::path dir = test::scratch_dir("cli-eval");
    Ran r = noc_run({"eval", "--fonts", test::font_path(kFont), "--packs", pack_path.string(),
                     "--chars", "ab", "--out", dir.string()});
    INFO(log_of(r));
    REQUIRE(r.rc == 0);
    const std::string json = read_text(dir / "metrics.json");

    Runtime& rt = test::runtime();
    std::vector<PreparedGlyph> glyphs = test::prepared_glyphs(kFont, {U'a', U'b'});
    std::vector<SdfGrid> grids = test::exact_grids(rt, glyphs, 64);
    InferredTextures inferred = infer(rt, pack, 64);
    RenderPath path(rt);
    RenderSettings rs;
    rs.pixels_per_texel = 8; // 512 pixels over 64 texels
    const int R = 512;
    for (std::size_t g = 0; g < 2; ++g) {
        const char32_t cp = glyphs[g].outline.codepoint;
        const std::string label = codepoint_label(cp);
        INFO(label);
        REQUIRE(pack.glyphs[g].codepoint == cp);
        std::vector<float> candidate = read_gray(dir / kStem / (label + ".png"), R);
        // The candidate is the model's render: its inferred texture through the render path.
        std::vector<float> texture(inferred.texture(g), inferred.texture(g) + 64 * 64);
        CHECK(max_diff(candidate, path.render(texture, 64, R, R, rs)) <= 2.0 / 65535);
        // metrics.json's PSNRs are those of this render against the cache reference (the exact
        // grid through the same render) and the vector reference.
        std::vector<float> cache_ref = path.render(grids[g].sdf, 64, R, R, rs);
        std::vector<float> vector_ref = coverage_reference(glyphs[g].shape, 64, R, R);
        double cache = psnr(candidate, cache_ref);
        double vector = psnr(candidate, vector_ref);
        INFO("recomputed: cache " << cache << " dB, vector " << vector << " dB");
        CHECK(cache < 99); // a real difference, not identical images
        CHECK(glyph_psnr(json, kStem, cp, "cache") == Approx(cache).margin(0.01));
        CHECK(glyph_psnr(json, kStem, cp, "vector") == Approx(vector).margin(0.01));
        // And the residual image is |candidate - cache reference|.
        std::vector<float> residual = read_gray(dir / kStem / (label + ".residual.png"), R);
        std::vector<float> want(residual.size());
        for (std::size_t i = 0; i < want.size(); ++i)
            want[i] = std::fabs(candidate[i] - cache_ref[i]);
        CHECK(max_diff(residual, want) <= 3.0 / 65535);
    }
    fs::remove_all(dir);
}

TEST_CASE("every error kind exits non-zero and leaves no file", "[cli][outputs][errors]") {
    fs::path dir = test::scratch_dir("cli-errors");
    const std::string font = test::font_path(kFont);
    const fs::path corrupt = dir / "corrupt.nocpack";
    { std::ofstream(corrupt, std::ios::binary) << "NOCPACK but not really a pack"; }
    // A real pack cut short.
    const fs::path truncated = dir / "truncated.nocpack";
    {
        std::string bytes = read_text(tiny_pack());
        std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    int n = 0;
    // Runs a failing command with its output under a fresh folder `out` (the token OUT in
    // `words` is replaced by it, OUT/x by a path in it) and checks the exit code, the one-line
    // message naming the kind, and that nothing is left under `out`.
    auto expect_failure = [&](std::vector<std::string> words, int code, const std::string& kind,
                              const std::string& detail = {}) {
        fs::path out = dir / ("out" + std::to_string(n++));
        fs::create_directories(out);
        for (std::string& w : words)
            if (w.rfind("OUT", 0) == 0) w = out.string() + w.substr(3);
        Ran r = noc_run(words);
        std::string cmd;
        for (const std::string& w : words)
            cmd += " " + w;
        INFO("noc" << cmd << "\n" << log_of(r));
        CHECK(r.rc == code);
        const std::string prefix = "noc " + words[0] + ": error (" + kind + "): ";
        if (kind != "kernel build failed") {
            CHECK(r.err.rfind(prefix, 0) == 0);
            CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        } else {
            // The build log spans lines, and the OpenCL compiler may print before noc does.
            CHECK((r.err.rfind(prefix, 0) == 0 || r.err.find("\n" + prefix) != std::string::npos));
        }
        if (!detail.empty()) CHECK(r.err.find(detail) != std::string::npos);
        std::string left;
        for (const std::string& f : files_under(out))
            left += " " + f;
        CHECK(left == ""); // shows what a failed command left behind
        return r;
    };

    const std::string missing = (dir / "no-such-font.ttf").string();
    const std::string text = test::font_path("Arimo-OFL.txt");
    for (const char* cmd : {"sdf", "bake"}) {
        INFO(cmd);
        std::vector<std::string> out = std::string(cmd) == "sdf"
                                           ? std::vector<std::string>{"--out", "OUT"}
                                           : std::vector<std::string>{"-o", "OUT/p.nocpack"};
        auto with = [&](std::vector<std::string> w) {
            w.insert(w.begin(), cmd);
            w.insert(w.end(), out.begin(), out.end());
            if (std::string(cmd) == "bake")
                w.insert(w.end(), {"--iterations", "20", "--batch", "256", "--no-error-report"});
            return w;
        };
        expect_failure(with({missing, "--chars", "a"}), 1, "file not found", "no-such-font.ttf");
        expect_failure(with({text, "--chars", "a"}), 1, "not a font", "Arimo-OFL.txt");
        expect_failure(with({font, "--chars", "a", "--face", "5"}), 1, "face index out of range");
        expect_failure(with({font, "--chars", "a\xE3\x81\x81"}), 1, "missing glyph", "U+3041");
        expect_failure(with({font, "--chars", "a", "--size", "abc"}), 2, "invalid argument",
                       "--size");
        expect_failure(with({font, "--chars", "a", "--frobnicate", "1"}), 2, "invalid argument",
                       "--frobnicate");
    }
    expect_failure({"bake", font, "-o", "OUT/p.nocpack", "--batch", "abc"}, 2, "invalid argument",
                   "--batch");
    for (const fs::path* p : {&corrupt, &truncated}) {
        expect_failure({"infer", p->string(), "--out", "OUT"}, 1, "bad pack file",
                       p->filename().string());
        expect_failure({"info", p->string()}, 1, "bad pack file", p->filename().string());
        expect_failure({"render", p->string(), "--text", "ab", "-o", "OUT/x.png"}, 1,
                       "bad pack file", p->filename().string());
    }
    expect_failure({"render", tiny_pack().string(), "--text", "abc", "-o", "OUT/x.png"}, 1,
                   "missing glyph");
    expect_failure({"render", tiny_pack().string(), "-o", "OUT/x.png"}, 2, "invalid argument",
                   "--text");

    // A kernel that does not build: every program's options get a define that turns each
    // `float` into a syntax error (a define the kernels never use, such as -DBROKEN=(, builds).
    const char* before = std::getenv("NOC_CL_BUILD_OPTIONS");
    const std::optional<std::string> saved =
        before ? std::optional<std::string>(before) : std::nullopt;
    {
        ScopedEnv broken("NOC_CL_BUILD_OPTIONS", "-Dfloat=(");
        for (std::vector<std::string> words :
             {std::vector<std::string>{"sdf", font, "--chars", "a", "--out", "OUT"},
              {"bake", font, "--chars", "a", "-o", "OUT/p.nocpack", "--iterations", "20", "--batch",
               "256", "--no-error-report"},
              {"infer", tiny_pack().string(), "--out", "OUT"},
              {"render", tiny_pack().string(), "--text", "ab", "-o", "OUT/x.png"}}) {
            Ran r = expect_failure(words, 1, "kernel build failed", "build log");
            // A real compile failure, and the options named (after the program's own).
            CHECK(r.err.find("failed with CL_BUILD_PROGRAM_FAILURE (options: '") !=
                  std::string::npos);
            CHECK(r.err.find("-Dfloat=(')") != std::string::npos);
        }
    }
    const char* after = std::getenv("NOC_CL_BUILD_OPTIONS");
    CHECK((after ? std::optional<std::string>(after) : std::nullopt) == saved);
    // The same command builds again once the variable is gone.
    fs::path ok = dir / "ok";
    Ran r = noc_run({"sdf", font, "--chars", "a", "--out", ok.string()});
    INFO(log_of(r));
    CHECK(r.rc == 0);
    CHECK(files_under(ok).size() == 2);
    fs::remove_all(dir);
}

TEST_CASE("NOC_DEVICE selects the device", "[cli][outputs][device]") {
    const char* before = std::getenv("NOC_DEVICE");
    const std::optional<std::string> saved =
        before ? std::optional<std::string>(before) : std::nullopt;
    std::vector<DeviceInfo> all = list_devices();
    REQUIRE(!all.empty());
    const DeviceInfo& first = all[0];
    {
        ScopedEnv env("NOC_DEVICE", "0");
        CHECK(select_device().index == 0);
    }
    {
        // A proper substring of the first device's name, in another case (never all digits,
        // which would be an index).
        std::string name =
            first.name.size() > 2 ? first.name.substr(1, first.name.size() - 2) : first.name;
        for (char& c : name)
            c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        if (std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); }))
            name = first.name;
        ScopedEnv env("NOC_DEVICE", name);
        DeviceInfo d = select_device();
        INFO("NOC_DEVICE=" << name << " picked " << d.name);
        // The first device whose name holds it: device 0 unless an earlier platform's name does.
        CHECK(d.index == 0);
    }
    {
        // The variable is read (not only the default): an index past the end fails, naming it.
        ScopedEnv env("NOC_DEVICE", std::to_string(all.size()));
        try {
            select_device();
            FAIL("NOC_DEVICE=" << all.size() << " was accepted with " << all.size() << " devices");
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::NoDevice);
            CHECK(std::string(e.what()).find("NOC_DEVICE") != std::string::npos);
        }
    }
    {
        ScopedEnv env("NOC_DEVICE", "no-such-device");
        try {
            select_device();
            FAIL("NOC_DEVICE=no-such-device was accepted");
        } catch (const Error& e) {
            INFO(e.what());
            CHECK(e.kind() == ErrorKind::NoDevice);
            CHECK(std::string(e.what()).find("NOC_DEVICE") != std::string::npos);
            CHECK(std::string(e.what()).find("no-such-device") != std::string::npos);
        }
        // An explicit --device wins over the variable.
        CHECK(select_device("0").index == 0);
        // And the command line reports it as a device error, exit 1, with nothing written.
        fs::path dir = test::scratch_dir("cli-device");
        Ran r = noc_run({"sdf", test::font_path(kFont), "--chars", "a", "--out", dir.string()});
        INFO(log_of(r));
        CHECK(r.rc == 1);
        CHECK(r.err.rfind("noc sdf: error (no OpenCL device): ", 0) == 0);
        CHECK(r.err.find("NOC_DEVICE") != std::string::npos);
        CHECK(files_under(dir).empty());
        fs::remove_all(dir);
    }
    // The environment is as it was.
    const char* after = std::getenv("NOC_DEVICE");
    CHECK((after ? std::optional<std::string>(after) : std::nullopt) == saved);
}

TEST_CASE("eval's glyph images and bake's OUT.partial are in the output set",
          "[cli][outputs][errors][output-set]") {
    const fs::path dir = test::scratch_dir("cli-output-set");
    const std::string font_bytes = read_text(test::font_path(kFont));
    // A copy of the font at `path`; the refusal must leave it as it was.
    auto font_at = [&](const fs::path& path) {
        fs::create_directories(path.parent_path());
        std::ofstream(path, std::ios::binary) << font_bytes;
        return path.string();
    };
    auto refused = [&](const std::vector<std::string>& words, const std::string& detail,
                       const fs::path& kept) {
        Ran r = noc_run(words);
        INFO(log_of(r));
        CHECK(r.rc == 1);
        CHECK(r.err.rfind("noc " + words[0] + ": error (I/O error): ", 0) == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.find(detail) != std::string::npos);
        CHECK(r.out.find("baking") == std::string::npos); // refused before any work
        CHECK(read_text(kept) == font_bytes);
    };
    const std::vector<std::string> quick = {"--chars", "A", "--iterations", "2", "--batch", "256"};
    auto with = [&](std::vector<std::string> w) {
        w.insert(w.end(), quick.begin(), quick.end());
        return w;
    };
    // A font whose stem is U+0041 inside DIR/U+0041/: eval would write its glyph A over it.
    const fs::path out = dir / "eval";
    const std::string glyph = font_at(out / "U+0041" / "U+0041.png");
    refused(with({"eval", "--fonts", glyph, "-o", out.string()}), "the glyph image " + glyph,
            glyph);
    const std::string residual = font_at(dir / "eval2" / "U+0041" / "U+0041.residual.png");
    // (its stem is U+0041.residual: another folder, so the same name comes from a second font)
    refused(with({"eval", "--fonts", font_at(dir / "eval2" / "U+0041.ttf"), residual, "-o",
                  (dir / "eval2").string()}),
            "the glyph residual " + residual, residual);
    // Two fonts of one stem would write one folder of glyph images.
    const std::string a = font_at(dir / "a" / "Same.ttf"), b = font_at(dir / "b" / "Same.ttf");
    refused(with({"eval", "--fonts", a, b, "-o", (dir / "eval3").string()}), "name the same file",
            a);
    // A font named OUT.partial: a grouped bake's checkpoint would overwrite it, then remove it.
    const std::string partial = font_at(dir / "bake" / "p.nocpack.partial");
    refused(with({"bake", partial, "--chars", "AB", "--group", "1", "-o",
                  (dir / "bake" / "p.nocpack").string()}),
            "-o's checkpoint " + partial, partial);
    fs::remove_all(dir);
}
