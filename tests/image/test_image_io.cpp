#include "noc/image/image_io.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace noc;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir() {
    fs::path d = fs::temp_directory_path() / "noc-image-io";
    fs::create_directories(d);
    return d;
}
std::vector<float> ramp(int w, int h) {
    std::vector<float> v(static_cast<std::size_t>(w) * h);
    for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = static_cast<float>(i) / static_cast<float>(v.size() - 1);
    return v;
}
} // namespace

TEST_CASE("PNG 16-bit, PNG 8-bit and EXR round trips", "[image]") {
    fs::path d = temp_dir();
    std::vector<float> img = ramp(37, 23);
    write_png((d / "a16.png").string(), img.data(), 37, 23, 1, PngDepth::Bits16);
    write_png((d / "a8.png").string(), img.data(), 37, 23, 1, PngDepth::Bits8);
    write_exr((d / "a.exr").string(), img.data(), 37, 23, 1);
    ImageData p16 = read_image((d / "a16.png").string());
    ImageData p8 = read_image((d / "a8.png").string());
    ImageData ex = read_image((d / "a.exr").string());
    REQUIRE(p16.width == 37);
    REQUIRE(p16.height == 23);
    REQUIRE(p16.channels == 1);
    for (std::size_t i = 0; i < img.size(); ++i) {
        CHECK(std::fabs(p16.pixels[i] - img[i]) <= 0.5f / 65535 + 1e-7f);
        CHECK(std::fabs(p8.pixels[i] - img[i]) <= 0.5f / 255 + 1e-7f);
        CHECK(ex.pixels[i] == img[i]);
    }
    // Top row first: the first stored value is the first row's first pixel.
    CHECK(p16.pixels[0] == 0.0f);
    CHECK(p16.pixels.back() == 1.0f);
}

TEST_CASE("a failed write keeps the previous file and leaves no temporary", "[image][errors]") {
    fs::path d = temp_dir() / "atomic";
    fs::remove_all(d);
    fs::create_directories(d);
    std::vector<float> img = ramp(8, 8);
    std::string target = (d / "keep.png").string();
    write_png(target, img.data(), 8, 8, 1);
    auto before = fs::file_size(target);

    CHECK_THROWS_AS(write_png(target, img.data(), 0, 8, 1), Error); // bad size: nothing written
    // The target is a directory: the rename fails after the temporary file was written.
    fs::create_directories(d / "dir.png" / "x");
    CHECK_THROWS_AS(write_png((d / "dir.png").string(), img.data(), 8, 8, 1), Error);
    CHECK_THROWS_AS(write_png((d / "no-such-dir" / "x.png").string(), img.data(), 8, 8, 1), Error);

    CHECK(fs::file_size(target) == before);
    int files = 0;
    for (const auto& e : fs::directory_iterator(d))
        files += e.is_regular_file();
    CHECK(files == 1); // no temporaries left behind
    CHECK_THROWS_WITH(read_image((d / "missing.png").string()), Catch::Contains("missing.png"));
}
