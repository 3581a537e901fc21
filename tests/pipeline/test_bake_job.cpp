// The library's whole bake job (pipeline/bake_job): one model choice for every front end, and a
// job refused before a device is opened or its output touched. Resume, shards and checkpoints
// run end to end in capi.c_program and cli.shards.
#include "support/test_helpers.hpp"

#include "noc/pipeline/bake_job.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace noc;
using namespace noc::test;

TEST_CASE("the model choice: given, large, or large for long outlines", "[pipeline][bake]") {
    CHECK(parse_model_choice("default") == ModelChoice::Given);
    CHECK(parse_model_choice("large") == ModelChoice::Large);
    CHECK(parse_model_choice("auto") == ModelChoice::Auto);
    CHECK_THROWS_WITH(parse_model_choice("huge"),
                      "model 'huge' is not one of default, large, auto");

    ModelConfig given;
    given.hidden = 32;
    CHECK(resolve_model(ModelChoice::Given, given, 1000) == given);
    CHECK(resolve_model(ModelChoice::Large, given, 10) == large_model());
    // The rule choose_model states: the large model past 400 texels of outline on average.
    CHECK(resolve_model(ModelChoice::Auto, given, 250) == ModelConfig{});
    CHECK(resolve_model(ModelChoice::Auto, given, 600) == large_model());
    given.hidden = 17; // not a multiple of 16
    CHECK_THROWS_AS(resolve_model(ModelChoice::Given, given, 100), Error);
}

TEST_CASE("a bake job with a bad font or glyph opens no device and leaves its output",
          "[pipeline][bake]") {
    const auto dir = scratch_dir("bake_job");
    const std::string out = (dir / "kept.nocpack").string();
    {
        std::ofstream f(out);
        f << "an existing output";
    }
    BakeJob job;
    job.out = out;
    job.glyphs.chars = {U'a'};
    bool opened = false;
    auto device = [&]() -> Runtime& {
        opened = true;
        return runtime();
    };
    job.font = (dir / "no-such-font.ttf").string();
    CHECK_THROWS_AS(bake_to_file(job, device), Error);
    job.font = font_path("Arimo-Regular.ttf");
    job.glyphs.chars = {U'\U0001F600'}; // Arimo has no emoji
    try {
        bake_to_file(job, device);
        FAIL("a glyph the font lacks was baked");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::MissingGlyph);
    }
    job.glyphs.chars = {U'a'};
    job.out = job.font; // the font itself
    CHECK_THROWS_AS(bake_to_file(job, device), Error);
    CHECK(!opened);
    CHECK(file_contents(out) == "an existing output");
}
