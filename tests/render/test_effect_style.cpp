// Effect styles: range checks, the kernel struct, and the per-instance texel sizes with their
// clamps to what a 64×64 SDF holds.
#include "noc/render/effect_style.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/kernel_contract.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

using namespace noc;

namespace {

void set_color(float c[4], float r, float g, float b, float a) {
    c[0] = r, c[1] = g, c[2] = b, c[3] = a;
}

} // namespace

TEST_CASE("effect styles validate sizes and colours", "[render][effects]") {
    CHECK_NOTHROW(EffectStyle{}.validate());
    EffectStyle edge;
    edge.outline_width = 1024;
    edge.glow_radius = 0;
    edge.shadow_softness = 1024;
    edge.shadow_offset[0] = -1024;
    edge.shadow_offset[1] = 1024;
    set_color(edge.outline_color, 0, 1, 0, 1);
    CHECK_NOTHROW(edge.validate());

    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<std::pair<const char*, std::function<void(EffectStyle&)>>> bad = {
        {"negative outline", [](EffectStyle& e) { e.outline_width = -0.5f; }},
        {"NaN outline", [nan](EffectStyle& e) { e.outline_width = nan; }},
        {"huge outline", [](EffectStyle& e) { e.outline_width = 1025; }},
        {"negative glow", [](EffectStyle& e) { e.glow_radius = -1; }},
        {"infinite glow", [inf](EffectStyle& e) { e.glow_radius = inf; }},
        {"negative softness", [](EffectStyle& e) { e.shadow_softness = -1; }},
        {"NaN softness", [nan](EffectStyle& e) { e.shadow_softness = nan; }},
        {"huge shadow dx", [](EffectStyle& e) { e.shadow_offset[0] = 2000; }},
        {"huge negative shadow dy", [](EffectStyle& e) { e.shadow_offset[1] = -2000; }},
        {"NaN shadow dx", [nan](EffectStyle& e) { e.shadow_offset[0] = nan; }},
    };
    // Every channel of every colour, below, above and NaN.
    for (int which = 0; which < 3; ++which)
        for (int ch = 0; ch < 4; ++ch)
            for (float v : {-0.01f, 1.01f, nan})
                bad.push_back({"colour out of [0, 1]", [which, ch, v](EffectStyle& e) {
                                   float* c = which == 0   ? e.outline_color
                                              : which == 1 ? e.glow_color
                                                           : e.shadow_color;
                                   c[ch] = v;
                               }});
    for (const auto& [what, change] : bad) {
        INFO(what);
        EffectStyle e;
        change(e);
        try {
            e.validate();
            FAIL("accepted " << what);
        } catch (const Error& err) {
            CHECK(err.kind() == ErrorKind::InvalidArgument);
        }
    }
}

TEST_CASE("an effect style has effects when any effect is visible", "[render][effects]") {
    EffectStyle e;
    CHECK_FALSE(e.any());
    e.shadow_offset[0] = 3; // an offset alone draws nothing: the shadow is transparent
    e.shadow_softness = 2;
    CHECK_FALSE(e.any());
    EffectStyle outline;
    outline.outline_width = 0.5f;
    CHECK(outline.any());
    EffectStyle glow;
    glow.glow_radius = 1;
    CHECK(glow.any());
    EffectStyle shadow;
    shadow.shadow_color[3] = 0.25f;
    CHECK(shadow.any());
}

TEST_CASE("to_params copies every field into the kernel struct", "[render][effects]") {
    // Distinct values everywhere, so a field copied into the wrong place shows.
    EffectStyle e;
    e.outline_width = 1.25f;
    set_color(e.outline_color, 0.1f, 0.2f, 0.3f, 0.4f);
    e.glow_radius = 2.5f;
    set_color(e.glow_color, 0.5f, 0.6f, 0.7f, 0.8f);
    e.shadow_offset[0] = -3.5f;
    e.shadow_offset[1] = 4.75f;
    e.shadow_softness = 5.5f;
    set_color(e.shadow_color, 0.9f, 0.05f, 0.15f, 0.25f);
    NocEffectParams p = e.to_params();
    CHECK(p.outline_width == 1.25f);
    CHECK(p.glow_radius == 2.5f);
    CHECK(p.shadow_offset[0] == -3.5f);
    CHECK(p.shadow_offset[1] == 4.75f);
    CHECK(p.shadow_softness == 5.5f);
    for (int i = 0; i < 4; ++i) {
        INFO("channel " << i);
        CHECK(p.outline_color[i] == e.outline_color[i]);
        CHECK(p.glow_color[i] == e.glow_color[i]);
        CHECK(p.shadow_color[i] == e.shadow_color[i]);
    }
    for (float u : p.unused)
        CHECK(u == 0.0f);
}

TEST_CASE("effect sizes in texels divide by k and clamp to the SDF", "[render][effects]") {
    CHECK(NOC_FX_MAX_SHADOW_OFFSET == 4.0f);

    EffectStyle e;
    e.outline_width = 2;
    e.glow_radius = 10;
    e.shadow_offset[0] = 6;
    e.shadow_offset[1] = -10;
    e.shadow_softness = 4;
    struct Row {
        double k, outline, glow, dx, dy, ramp;
    };
    // By hand: min(w / k, 3), min(g / k, 3.5), clamp(o / k, ±4), clamp(s / k, 1 / k, 3).
    for (const Row& r : {Row{1, 2, 3.5, 4, -4, 3}, Row{2, 1, 3.5, 3, -4, 2},
                         Row{8, 0.25, 1.25, 0.75, -1.25, 0.5}}) {
        INFO("k = " << r.k);
        EffectTexels t = effect_texels(e, r.k);
        CHECK(t.outline == Approx(r.outline));
        CHECK(t.glow == Approx(r.glow));
        CHECK(t.shadow_dx == Approx(r.dx));
        CHECK(t.shadow_dy == Approx(r.dy));
        CHECK(t.shadow_ramp == Approx(r.ramp));
    }

    // Large sizes clamp at every k; no softness still ramps over one output pixel (1 / k).
    EffectStyle big;
    big.outline_width = 100;
    big.glow_radius = 100;
    big.shadow_offset[0] = -100;
    big.shadow_offset[1] = 100;
    for (double k : {1.0, 2.0, 8.0}) {
        INFO("k = " << k);
        EffectTexels t = effect_texels(big, k);
        CHECK(t.outline == Approx(3.0));
        CHECK(t.glow == Approx(3.5));
        CHECK(t.shadow_dx == Approx(-4.0));
        CHECK(t.shadow_dy == Approx(4.0));
        CHECK(t.shadow_ramp == Approx(1.0 / k));
        // An SDF of spread 8 (noc bake --spread 8) holds r - 1 and r - 1/2; the offsets stay
        // within the 4-texel margin.
        EffectTexels wide = effect_texels(big, k, 8);
        CHECK(wide.outline == Approx(7.0));
        CHECK(wide.glow == Approx(7.5));
        CHECK(wide.shadow_dx == Approx(-4.0));
    }
    // Softness below one pixel is raised to it.
    EffectStyle soft;
    soft.shadow_softness = 0.5f;
    CHECK(effect_texels(soft, 2).shadow_ramp == Approx(0.5));
    CHECK(effect_texels(soft, 1).shadow_ramp == Approx(1.0));
    // A glyph drawn smaller than its texture (k < 1 / 3): the one-pixel ramp is wider than
    // the SDF's limit, and the pixel wins (an edge is never sharper than a pixel).
    CHECK(effect_texels(soft, 0.25).shadow_ramp == Approx(4.0));
    EffectTexels none = effect_texels(EffectStyle{}, 4);
    CHECK(none.outline == 0);
    CHECK(none.glow == 0);
    CHECK(none.shadow_dx == 0);
    CHECK(none.shadow_dy == 0);
}
