// The files of an atlas (atlas/atlas_files.hpp): page names, every page written in its format
// and read back as the atlas's pixels, the metadata files as the metadata writers give them,
// and nothing written (the previous files kept) when a later page cannot be.
#include "support/assertions.hpp"
#include "support/test_helpers.hpp"

#include "noc/atlas/atlas_builder.hpp"
#include "noc/atlas/atlas_files.hpp"
#include "noc/atlas/atlas_metadata.hpp"
#include "noc/image/image_io.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace noc;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Atlas small_atlas() {
    FontFace font(test::font_path("Arimo-Regular.ttf"));
    AtlasOptions opt;
    opt.settings.size = 24;
    opt.settings.max_page = 64; // several pages
    const std::u32string chars = U"ABCDEFGHabcdefgh";
    return atlas_from_font(test::runtime(), font, std::vector<char32_t>(chars.begin(), chars.end()),
                           opt);
}

} // namespace

TEST_CASE("atlas pages beyond the first are named <stem>-<i><ext> beside it", "[atlas][files]") {
    CHECK(atlas_page_path("out/atlas.png", 0) == "out/atlas.png");
    CHECK(atlas_page_path("out/atlas.png", 1) == "out/atlas-1.png");
    CHECK(atlas_page_path("out/a.b.exr", 12) == "out/a.b-12.exr");
    CHECK(atlas_page_path("atlas.png", 2) == "atlas-2.png");
}

TEST_CASE("an atlas's files hold its pages and its metadata", "[atlas][files]") {
    const Atlas a = small_atlas();
    REQUIRE(a.layout.pages.size() > 1);
    const fs::path d = test::scratch_dir("atlas-files");
    for (AtlasFormat format : {AtlasFormat::Png8, AtlasFormat::Png16}) {
        INFO("format " << int(format));
        fs::remove_all(d);
        fs::create_directories(d);
        AtlasFileNames names;
        names.image = (d / "atlas.png").string();
        names.json = (d / "atlas.json").string();
        names.fnt = (d / "atlas.fnt").string();
        names.format = format;
        names.y_origin = YOrigin::Top;
        AtlasOutputs files(names);
        files.write(a);
        std::vector<std::string> page_names;
        for (std::size_t i = 0; i < a.layout.pages.size(); ++i) {
            const std::string path = atlas_page_path(names.image, i);
            page_names.push_back(fs::path(path).filename().string());
            const ImageData img = read_image(path);
            REQUIRE(img.width == a.layout.pages[i].width);
            REQUIRE(img.height == a.layout.pages[i].height);
            const double q = format == AtlasFormat::Png8 ? 255 : 65535;
            double worst = 0;
            for (std::size_t p = 0; p < img.pixels.size(); ++p)
                worst = std::max(worst, double(std::fabs(img.pixels[p] - a.images.pages[i][p])));
            CHECK(worst <= 0.5 / q + 1e-6); // one rounding of the quantisation
        }
        CHECK_FALSE(fs::exists(atlas_page_path(names.image, a.layout.pages.size())));
        CHECK(slurp(names.json) == msdf_atlas_json(a, YOrigin::Top, page_names));
        CHECK(slurp(names.fnt) == bmfont_text(a, page_names));
        CHECK_FALSE(fs::exists(d / "bm.json")); // not asked for
    }
}

TEST_CASE("atlas outputs are reserved before the work and keep old files on failure",
          "[atlas][files]") {
    const Atlas a = small_atlas();
    const fs::path d = test::scratch_dir("atlas-files-fail");
    fs::remove_all(d);
    fs::create_directories(d);
    AtlasFileNames names;
    names.image = (d / "atlas.png").string();
    names.json = (d / "atlas.json").string();
    // A folder where page 1 would go: page 1 cannot be reserved, so nothing is written.
    fs::create_directories(atlas_page_path(names.image, 1));
    { std::ofstream(names.json) << "old"; }
    AtlasOutputs files(names);
    CHECK(test::error_kind_of([&] { files.write(a); }) == ErrorKind::Io);
    CHECK(slurp(names.json) == "old");
    CHECK_FALSE(fs::exists(names.image));
    // The image's folder must exist when the outputs are reserved.
    names.image = (d / "missing" / "atlas.png").string();
    CHECK(test::error_kind_of([&] { AtlasOutputs bad(names); }) == ErrorKind::Io);
}
