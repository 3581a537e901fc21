// noc::bake against the trainer it orchestrates: the pack's fields, masks and parameters, the
// training settings it records, groups that change nothing, and bad input refused up front.
#include "support/test_helpers.hpp"

#include "noc/model/cache_buffer_layout.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/host_memory.hpp"

#include <catch2/catch.hpp>

#include <set>

#include <filesystem>

#include <fstream>

#include <cmath>

using namespace noc;
namespace fs = std::filesystem;

namespace {

BakeOptions tiny_options() {
    BakeOptions o;
    o.training.iterations = 12;
    o.training.batch = 256;
    o.training.samples.near = 2048;
    o.training.samples.band = 1024;
    o.training.seed = 5;
    o.measure_accuracy = false;
    return o;
}

} // namespace

TEST_CASE("bake fills a pack with the trainer's models and the font's metrics",
          "[pipeline][bake][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("CarterOne-Regular.ttf"));
    const std::vector<char32_t> chars = {U'a', U'Q'};
    BakeOptions opt = tiny_options();
    std::vector<BakeProgress> progress;
    BakeResult b =
        bake(rt, font, chars, opt, [&](const BakeProgress& p) { progress.push_back(p); });
    const NocPack& p = b.pack;

    CHECK(p.font_name == "CarterOne-Regular");
    CHECK(p.font_family == font.family());
    CHECK(p.units_per_em == font.units_per_em());
    CHECK(p.texture_size == 64);
    CHECK(p.spread == kDefaultSpread);
    REQUIRE(p.glyphs.size() == 2);
    std::vector<PreparedGlyph> glyphs = prepare_glyphs(font, chars);
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(p.glyphs[i].codepoint == chars[i]);
        CHECK(p.glyphs[i].glyph_index == font.glyph_index(chars[i]));
        CHECK(p.glyphs[i].fit_scale == glyphs[i].fit.scale);
        CHECK(p.glyphs[i].fit_offset_x == glyphs[i].fit.offset.x);
        CHECK(p.glyphs[i].advance == glyphs[i].outline.metrics.advance);
    }
    // The training settings are recorded as numbers: enough to bake the pack again.
    REQUIRE(p.has_training);
    CHECK(p.training.iterations == 12);
    CHECK(p.training.batch == 256);
    CHECK(p.training.seed == 5);
    CHECK(p.training.samples.near == 2048);
    // Masks and parameters are exactly what the trainer produced.
    Trainer trainer(rt, opt.model, opt.training);
    TrainResult r = trainer.train(test::shapes_of(glyphs), {U'a', U'Q'});
    CHECK(p.params == r.params);
    std::vector<std::uint8_t> masks;
    for (const SdfGrid& g : r.exact)
        masks.insert(masks.end(), g.mask.begin(), g.mask.end());
    CHECK(p.masks == masks);
    // Progress reports cover the one group of both glyphs and reach the last iteration.
    REQUIRE_FALSE(progress.empty());
    CHECK(progress.back().first == 0);
    CHECK(progress.back().last == 2);
    CHECK(progress.back().training.iteration == 12);
    CHECK(b.accuracy.empty()); // not asked for
}

TEST_CASE("bake progress: the plan first, then every step at a tiny interval, an estimate early",
          "[pipeline][bake][progress][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    BakeOptions opt = tiny_options();
    opt.group = 2;                      // glyphs 0..2 and 2..3
    opt.training.report_seconds = 1e-9; // a report after every step
    std::vector<BakeProgress> seen;
    bake(rt, font, std::vector<char32_t>{U'a', U'b', U'c'}, opt,
         [&](const BakeProgress& p) { seen.push_back(p); });
    // The plan before any work: glyphs, groups, steps, no estimate.
    REQUIRE(seen.size() == 1 + 2 * 12);
    const BakeProgress& plan = seen.front();
    CHECK(plan.training.iteration == 0);
    CHECK(plan.training.iterations == 12);
    CHECK(plan.glyphs == 3);
    CHECK(plan.groups == 2);
    CHECK(plan.group_size == 2);
    CHECK(plan.estimate_s == 0);
    CHECK(plan.fraction() == 0);
    // Then each group's steps one by one, in order, each with an estimate of the whole bake.
    for (std::size_t i = 1; i < seen.size(); ++i) {
        const BakeProgress& p = seen[i];
        const std::uint32_t g = i <= 12 ? 0 : 1;
        INFO("report " << i);
        CHECK(p.group == g);
        CHECK(p.first == 2 * g);
        CHECK(p.last == std::min(3u, 2 * g + 2));
        CHECK(p.training.iteration == int((i - 1) % 12 + 1));
        CHECK(p.estimate_s > 0);
        CHECK(p.fraction() > seen[i - 1].fraction());
        CHECK(p.elapsed_s >= seen[i - 1].elapsed_s);
    }
    CHECK(seen.back().fraction() == 1.0);
}

TEST_CASE("the bake's estimate: the first group's pace by glyphs, then the groups done",
          "[pipeline][bake][progress][portable]") {
    // 10 glyphs in groups of 4; the clock's readings made up.
    BakeEstimate e(10, 0, 4);
    BakeProgress plan{0, 4, 10, {}};
    e.fill(plan);
    CHECK(plan.groups == 3);
    CHECK(plan.group_size == 4);
    CHECK(plan.estimate_s == 0);
    TrainProgress p;
    p.iteration = 10;
    p.iterations = 100;
    p.elapsed_s = 1.0; // 0.1 s a step
    // 3 s in: 2 s of setup, 1 s of steps; the group takes 2 + 10 s, 3 s a glyph.
    e.step(0, p, 3.0);
    BakeProgress a{0, 4, 10, p};
    e.fill(a);
    CHECK(a.elapsed_s == 3.0);
    CHECK(a.estimate_s == Approx(3 + 9 + 3 * 6));
    CHECK(a.remaining_s() == Approx(27));
    CHECK(a.fraction() == Approx(0.04));
    CHECK(a.pace_steps == 10);
    // 10 more steps in 0.5 s: the pace after the first report (a warm-up) is 0.05 s a step.
    TrainProgress q = p;
    q.iteration = 20;
    q.elapsed_s = 1.5;
    e.step(0, q, 3.5);
    BakeProgress a2{0, 4, 10, q};
    e.fill(a2);
    CHECK(a2.pace_steps == 10);
    CHECK(a2.estimate_s == Approx(3.5 + 4 + (3.5 + 4) / 4 * 6));
    // The first group took 16 s (its accuracy and checkpoint too): 4 s a glyph from now on.
    e.group_done(4, 16.0);
    e.step(4, p, 19.0);
    BakeProgress b{4, 8, 10, p};
    e.fill(b);
    CHECK(b.group == 1);
    CHECK(b.estimate_s == Approx(19 + 9 + 4 * 2));
    CHECK(b.fraction() == Approx(0.44));
    // A resumed bake counts its groups from where it resumed.
    BakeEstimate r(10, 4, 4);
    BakeProgress c{8, 10, 10, {}};
    r.fill(c);
    CHECK(c.groups == 2);
    CHECK(c.group == 1);
    CHECK(c.start == 4);
}

TEST_CASE("baking in groups gives the same pack", "[pipeline][bake][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("DancingScript-Regular.ttf"));
    const std::vector<char32_t> chars = {U'k', U'Z', U'3'};
    BakeOptions all = tiny_options(), one = tiny_options();
    all.group = 0;
    one.group = 1;
    one.measure_accuracy = true;
    std::vector<std::uint32_t> groups;
    BakeResult a = bake(rt, font, chars, all);
    BakeResult b = bake(rt, font, chars, one, [&](const BakeProgress& p) {
        if (groups.empty() || groups.back() != p.first) groups.push_back(p.first);
    });
    CHECK(groups == std::vector<std::uint32_t>{0, 1, 2});
    CHECK(a.pack.params == b.pack.params);
    // The default: groups chosen from the device's memory, the same models.
    const BakeOptions automatic = tiny_options();
    REQUIRE(automatic.group == kAutoGroup);
    const int chosen = bake_group_size(rt.info(), automatic, 3);
    CHECK(chosen ==
          static_cast<int>(auto_group_size(rt.info(), automatic.model, automatic.training, 3)));
    CHECK(chosen >= 1);
    CHECK(bake(rt, font, chars, automatic).pack.params == a.pack.params);
    // From a survey, each group's glyphs prepared when it trains: the same pack.
    std::vector<GlyphRef> refs;
    for (char32_t c : chars)
        refs.push_back({font.glyph_index(c), c});
    const GlyphSurvey survey = survey_glyphs(font, refs);
    REQUIRE(survey.size() == 3);
    CHECK(survey.records[1].codepoint == U'Z');
    CHECK(survey.mean_outline_length() == Approx(mean_outline_length(prepare_glyphs(font, chars))));
    BakeResult c = bake(rt, font, survey, one);
    CHECK(c.pack.params == a.pack.params);
    CHECK(c.pack.masks == a.pack.masks);
    CHECK(c.pack.glyphs.size() == 3);
    const GlyphSurvey last = survey.subset({2});
    REQUIRE(last.size() == 1);
    CHECK(last.refs[0].codepoint == U'3');
    GlyphSurvey bad = survey;
    bad.outline_lengths.pop_back();
    CHECK_THROWS_WITH(bake(rt, font, bad, one), Catch::Contains("uneven"));
    BakeOptions negative = tiny_options();
    negative.group = -2;
    CHECK_THROWS_WITH(bake(rt, font, chars, negative), Catch::Contains("negative group size"));
    CHECK(a.pack.masks == b.pack.masks);
    REQUIRE(b.accuracy.size() == 3);
    for (const ModelAccuracy& m : b.accuracy) {
        CHECK(m.centres.count > 100);
        CHECK(std::isfinite(m.centres.rms));
    }
}

TEST_CASE("a bake interrupted after a group resumes to the same pack",
          "[pipeline][bake][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    const std::vector<char32_t> chars = {U'a', U'b', U'c', U'd', U'e'};
    BakeOptions whole = tiny_options();
    const BakeResult a = bake(rt, font, chars, whole);

    // Groups of 2: a checkpoint after each of the first two groups, then a "crash".
    struct Crash {};
    std::vector<NocPack> saved;
    BakeOptions crashing = tiny_options();
    crashing.group = 2;
    crashing.checkpoint = [&](const NocPack& pack, std::uint32_t done) {
        saved.push_back(partial_pack(pack, done));
        if (saved.size() == 2) throw Crash{};
    };
    CHECK_THROWS_AS(bake(rt, font, chars, crashing), Crash);
    REQUIRE(saved.size() == 2);
    CHECK(saved[1].glyphs.size() == 4);
    CHECK(saved[1].notes.back() == std::pair<std::string, std::string>{kPartialNote, "4/5"});

    BakeOptions resumed = tiny_options();
    resumed.group = 2;
    std::vector<std::uint32_t> trained;
    for (const NocPack& from : saved) {
        resumed.resume = &from;
        trained.clear();
        BakeResult b = bake(rt, font, chars, resumed, [&](const BakeProgress& p) {
            if (trained.empty() || trained.back() != p.first) trained.push_back(p.first);
        });
        // Only the groups after the partial's were trained; the pack is the uninterrupted one.
        CHECK(trained.front() == from.glyphs.size());
        CHECK(b.pack.params == a.pack.params);
        CHECK(b.pack.masks == a.pack.masks);
        CHECK(b.pack.notes == a.pack.notes);
    }

    // Refused: another bake's partial, one cut inside a group, one without the note.
    BakeOptions other = resumed;
    other.training.seed = 6;
    other.resume = &saved[1];
    CHECK_THROWS_WITH(bake(rt, font, chars, other), Catch::Contains("training settings differ"));
    NocPack cut = partial_pack(a.pack, 3);
    other = resumed;
    other.resume = &cut;
    CHECK_THROWS_WITH(bake(rt, font, chars, other), Catch::Contains("not whole groups of 2"));
    NocPack plain = partial_pack(a.pack, 2);
    plain.notes.pop_back();
    other.resume = &plain;
    CHECK_THROWS_WITH(bake(rt, font, chars, other), Catch::Contains("no 'partial' note"));
    NocPack shuffled = partial_pack(a.pack, 2);
    std::swap(shuffled.glyphs[0], shuffled.glyphs[1]);
    other.resume = &shuffled;
    CHECK_THROWS_WITH(bake(rt, font, chars, other), Catch::Contains("another glyph at position 1"));
}

TEST_CASE("a bake whose finished models wait on disk writes the same pack",
          "[pipeline][bake][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    const std::vector<char32_t> chars = {U'a', U'b', U'c', U'd', U'e'};
    const fs::path d = fs::temp_directory_path() / "noc-test-bake-spill";
    fs::create_directories(d);
    BakeOptions memory = tiny_options();
    memory.group = 2;
    const BakeResult a = bake(rt, font, chars, memory);
    write_nocpack((d / "memory.nocpack").string(), a.pack);
    auto bytes = [](const fs::path& p) {
        std::ifstream f(p, std::ios::binary);
        return std::vector<char>(std::istreambuf_iterator<char>(f), {});
    };
    const std::vector<char> want = bytes(d / "memory.nocpack");

    auto spilled_bake = [&](const NocPack* resume, std::vector<NocPack>* partials) {
        ModelSpill spill((d / "spill.nocpack").string(), memory.model);
        const ParamReader reader = [&](std::size_t c, std::uint32_t first, std::uint32_t n,
                                       float* dst) { spill.read(c, first, n, dst); };
        BakeOptions o = memory;
        o.spill = &spill;
        o.resume = resume;
        o.checkpoint = [&](const NocPack& pack, std::uint32_t done) {
            CHECK(pack.params.empty()); // the models are in the spill
            CHECK(spill.models() == done);
            PendingOutput f((d / "partial.nocpack").string());
            write_nocpack_prefix(f, pack, done, {partial_note(done, 5)}, reader);
            if (partials) partials->push_back(read_nocpack((d / "partial.nocpack").string()));
        };
        BakeResult b = bake(rt, font, chars, o);
        CHECK(b.pack.params.empty());
        CHECK(spill.models() == 5);
        PendingOutput f((d / "spill.nocpack").string());
        write_nocpack_prefix(f, b.pack, 5, {}, reader);
        return bytes(d / "spill.nocpack");
    };
    std::vector<NocPack> partials;
    CHECK(spilled_bake(nullptr, &partials) == want);
    REQUIRE(partials.size() == 2);
    // Checkpoints written from the spill are the partial packs, and resume to the same file.
    CHECK(partials[1].params == partial_pack(a.pack, 4).params);
    CHECK(spilled_bake(&partials[1], nullptr) == want);
    // Nothing but the three packs: no scratch file or temporary is left.
    std::set<std::string> left;
    for (const fs::directory_entry& e : fs::directory_iterator(d))
        left.insert(e.path().filename().string());
    CHECK(left == std::set<std::string>{"memory.nocpack", "partial.nocpack", "spill.nocpack"});
    fs::remove_all(d);
}

TEST_CASE("bake refuses bad input before training", "[pipeline][bake][errors]") {
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    try {
        bake(rt, font, std::vector<char32_t>{U'a', U'\u3041'}, tiny_options());
        FAIL("expected MissingGlyph");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::MissingGlyph);
        CHECK_THAT(e.what(), Catch::Contains("U+3041"));
    }
    BakeOptions bad = tiny_options();
    bad.training.batch = 100;
    CHECK_THROWS_AS(bake(rt, font, std::vector<char32_t>{U'a'}, bad), Error);
    bad = tiny_options();
    bad.group = -5; // kAutoGroup is -1
    CHECK_THROWS_AS(bake(rt, font, std::vector<char32_t>{U'a'}, bad), Error);
}

TEST_CASE("a group whose training cannot fit is refused before any work, saying how much",
          "[pipeline][bake][errors]") {
    Runtime& rt = test::runtime();
    const ModelConfig config;
    TrainSettings ts = tiny_options().training;
    ts.samples.near = ts.samples.band = 1 << 22;
    const TrainingMemory m = training_memory(config, ts);
    DeviceInfo device = rt.info();
    device.is_cpu = false;
    device.global_mem = 10 * m.device_bytes;
    device.max_alloc = 0;
    CHECK_NOTHROW(check_group_memory(device, config, ts, 10, 0));
    CHECK_THROWS_WITH(check_group_memory(device, config, ts, 11, 0),
                      Catch::Contains("training 11 glyphs at once with 4194304 near and 4194304 "
                                      "band samples each needs") &&
                          Catch::Contains("of device memory") && Catch::Contains("GiB"));
    // The host's copies against the host's memory.
    device.global_mem = 0;
    CHECK_THROWS_WITH(check_group_memory(device, config, ts, 3, 2 * m.host_bytes),
                      Catch::Contains("of host memory; this host has"));
    // bake() checks before preparing anything: every glyph of Arimo at once is far too much.
    BakeOptions huge = tiny_options();
    huge.training.samples = ts.samples;
    huge.group = 0;
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    std::vector<char32_t> chars;
    for (char32_t c = U'!'; c <= U'~'; ++c)
        chars.push_back(c);
    const std::uint64_t need = std::uint64_t(chars.size()) * (m.device_bytes + m.host_bytes);
    if (need > rt.info().global_mem || need > physical_memory_bytes())
        CHECK_THROWS_WITH(bake(rt, font, chars, huge), Catch::Contains("needs"));
}

TEST_CASE("an exception in a group leaves what it was doing for the error message",
          "[pipeline][bake][errors]") {
    Runtime& rt = test::runtime();
    const BakeOptions o = tiny_options();
    Trainer trainer(rt, o.model, o.training);
    std::vector<float> params;
    const PrepareGroupFn prepare = [](std::uint32_t, std::uint32_t) -> std::vector<PreparedGlyph> {
        throw std::bad_alloc();
    };
    { Activity reset("earlier"); } // whatever an earlier test's exception left
    CHECK(current_activity().empty());
    CHECK_THROWS_AS(train_in_groups(trainer, o.model, 4, prepare, 2, 64, 4.0, nullptr, params, {}),
                    std::bad_alloc);
    CHECK(current_activity() == "preparing the training samples of glyphs 0..2 of 4");
    { Activity next("something else"); } // a new activity forgets the failed one
    CHECK(current_activity().empty());
}

TEST_CASE("a glyph without band texels bakes beside the others", "[pipeline][bake][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    // A space has no outline: no samples, an all-exterior mask. It must neither stop the bake
    // nor read another glyph's samples.
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    BakeOptions opt = tiny_options();
    BakeResult with_space = bake(rt, font, std::vector<char32_t>{U' ', U'o'}, opt);
    BakeResult alone = bake(rt, font, std::vector<char32_t>{U'o'}, opt);
    const NocPack& p = with_space.pack;
    REQUIRE(p.glyphs.size() == 2);
    for (std::size_t i = 0; i < 64 * 64; ++i)
        REQUIRE(p.masks[i] == mask_byte(MaskState::Exterior));
    CacheBufferLayout two(p.config, 2), one(p.config, 1);
    CHECK(two.gather_model(1, p.params) == one.gather_model(0, alone.pack.params));
    for (float v : two.gather_model(0, p.params))
        REQUIRE(std::isfinite(v));
    opt.group = 1; // the space alone in its group
    CHECK(bake(rt, font, std::vector<char32_t>{U' ', U'o'}, opt).pack.params == p.params);
}

TEST_CASE("a diverging training stops with a clear error",
          "[pipeline][bake][errors][needs-loops]") {
    NOC_TEST_NEEDS(noc::test::Need::UnlimitedLoops);
    Runtime& rt = test::runtime();
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    BakeOptions opt = tiny_options();
    opt.training.iterations = 200;
    opt.training.lr = 1e30;
    opt.training.report_every = 10;
    CHECK_THROWS_WITH(bake(rt, font, std::vector<char32_t>{U'a'}, opt),
                      Catch::Contains("training diverged") && Catch::Contains("U+0061"));
}

TEST_CASE("model choice: the default model for Latin text, the large one for long outlines",
          "[pipeline][bake][model]") {
    // A square of side 10 texels: 40 texels of outline.
    Shape sq;
    Contour c;
    c.segments = {make_line({10, 10}, {20, 10}), make_line({20, 10}, {20, 20}),
                  make_line({20, 20}, {10, 20}), make_line({10, 20}, {10, 10})};
    sq.contours.push_back(c);
    PreparedGlyph g;
    g.shape = prepare_shape(sq);
    CHECK(g.shape.visible_length() == Approx(40.0));
    // The data set's fonts average 204-286 texels per glyph: the default model.
    for (const std::string& f : test::dataset_fonts())
        CHECK(choose_model(test::dataset_glyphs(f)) == ModelConfig{});
    // Twelve such squares side by side make 480 texels: the large model.
    Shape many;
    for (int i = 0; i < 12; ++i) {
        Contour k = c;
        for (Segment& s : k.segments)
            for (Vec2& p : s.p)
                p.x += 12.0 * i - 8;
        many.contours.push_back(k);
    }
    PreparedGlyph m;
    m.shape = prepare_shape(many);
    CHECK(mean_outline_length({m}) == Approx(480.0));
    CHECK(choose_model({m}) == large_model());
    CHECK(large_model() != ModelConfig{});
    large_model().validate();
}
