#include "noc/image/image_io.hpp"
#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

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

TEST_CASE("a PNG write past the disk's room names the file and the reason, keeping the old file",
          "[image][errors]") {
    // A full disk without root: a child process whose files may not grow past 4 KiB
    // (RLIMIT_FSIZE) and that ignores SIGXFSZ, so its writes fail with EFBIG as they would
    // with ENOSPC. The child sends the error message back through a pipe.
    fs::path d = temp_dir() / "full";
    fs::remove_all(d);
    fs::create_directories(d);
    const std::string target = (d / "keep.png").string();
    const std::vector<float> small = ramp(8, 8);
    write_png(target, small.data(), 8, 8, 1);
    std::ifstream in(target, std::ios::binary);
    const std::string before((std::istreambuf_iterator<char>(in)), {});
    // Noise does not compress: 128x128 RGBA at 16 bits is far more than 4 KiB.
    std::vector<float> noise(128 * 128 * 4);
    std::uint32_t x = 12345;
    for (float& v : noise) {
        x = x * 1664525u + 1013904223u;
        v = float(x >> 8) / float(1u << 24);
    }
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        ::close(fds[0]);
        std::signal(SIGXFSZ, SIG_IGN);
        struct rlimit limit = {4096, 4096};
        std::string message = "no error";
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0)
            message = "setrlimit failed";
        else
            try {
                write_png(target, noise.data(), 128, 128, 4, PngDepth::Bits16);
            } catch (const Error& e) {
                message = e.what();
            }
        const ssize_t n = ::write(fds[1], message.data(), message.size());
        ::_exit(n == static_cast<ssize_t>(message.size()) ? 0 : 1);
    }
    ::close(fds[1]);
    std::string message;
    char buf[512];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;)
        message.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    CHECK(WIFEXITED(status));
    INFO(message);
    CHECK(message.find(target) != std::string::npos); // which file
    CHECK(message.find("write failed") != std::string::npos);
    CHECK(message.find("File too large") != std::string::npos); // and why: strerror(EFBIG)
    std::ifstream after_in(target, std::ios::binary);
    CHECK(std::string((std::istreambuf_iterator<char>(after_in)), {}) == before);
    int files = 0;
    for (const auto& e : fs::directory_iterator(d))
        files += e.is_regular_file();
    CHECK(files == 1); // the child's temporary went with its failure
}

TEST_CASE("every channel count and the packed frame round trip", "[image]") {
    fs::path d = temp_dir();
    for (int c = 1; c <= 4; ++c) {
        INFO(c << " channels");
        std::vector<float> img = ramp(5 * c, 7);
        write_png((d / "c16.png").string(), img.data(), 5, 7, c, PngDepth::Bits16);
        write_exr((d / "c.exr").string(), img.data(), 5, 7, c);
        ImageData p = read_image((d / "c16.png").string()), e = read_image((d / "c.exr").string());
        REQUIRE(p.channels == c);
        REQUIRE(e.channels == c);
        for (std::size_t i = 0; i < img.size(); ++i) {
            CHECK(std::fabs(p.pixels[i] - img[i]) <= 0.5f / 65535 + 1e-7f);
            CHECK(e.pixels[i] == img[i]);
        }
    }
    Rgba8Image frame{3, 2, {0x11223344u, 0xFF000000u, 0x00FF00FFu, 1u, 2u, 0xFFFFFFFFu}};
    write_png((d / "frame.png").string(), frame);
    ImageData f = read_image((d / "frame.png").string());
    REQUIRE(f.channels == 4);
    for (std::size_t p = 0; p < frame.pixels.size(); ++p)
        for (int ch = 0; ch < 4; ++ch)
            CHECK(std::lround(f.pixels[p * 4 + ch] * 255) == ((frame.pixels[p] >> (8 * ch)) & 255));
}

TEST_CASE("broken and foreign image files are one clear error", "[image][errors]") {
    fs::path d = temp_dir();
    std::vector<float> img = ramp(64, 64);
    write_png((d / "whole.png").string(), img.data(), 64, 64, 1);
    write_exr((d / "whole.exr").string(), img.data(), 64, 64, 1);
    auto truncate_copy = [&](const std::string& from, const std::string& to, std::size_t keep) {
        std::ifstream in((d / from).string(), std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        std::ofstream((d / to).string(), std::ios::binary).write(bytes.data(), keep);
        return (d / to).string();
    };
    CHECK_THROWS_WITH(read_image(truncate_copy("whole.png", "cut.png", 100)),
                      Catch::Contains("cut.png") && Catch::Contains("not a readable PNG"));
    CHECK_THROWS_WITH(read_image(truncate_copy("whole.exr", "cut.exr", 60)),
                      Catch::Contains("cut.exr") && Catch::Contains("not a readable OpenEXR"));
    std::ofstream((d / "text.png").string()) << "not an image at all";
    CHECK_THROWS_WITH(read_image((d / "text.png").string()),
                      Catch::Contains("text.png: not a PNG or OpenEXR image"));
    try {
        read_image((d / "cut.png").string());
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Image);
    }
    // A FIFO (or /dev/stdin on a pipe) is refused before it is opened: the open would block.
    const fs::path fifo = d / "pipe.png";
    fs::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK_THROWS_WITH(read_image(fifo.string()), Catch::Contains("pipe.png: the image is not a "
                                                                 "regular file (a FIFO or pipe)"));
    fs::remove(fifo);
    CHECK_THROWS_WITH(read_image(d.string()), Catch::Contains("not a regular file (a folder)"));
}

TEST_CASE("frames in other formats: through OpenImageIO where the build has it", "[image]") {
    fs::path d = temp_dir();
    Rgba8Image frame{3, 2, {}};
    for (std::uint32_t i = 0; i < 6; ++i)
        frame.pixels.push_back(0xFF000000u | (i * 40) | ((255 - i * 30) << 8) | (i * 7) << 16);
    // PNG always, any case.
    CHECK_NOTHROW(require_frame_extension((d / "f.png").string()));
    CHECK_NOTHROW(require_frame_extension((d / "F.PNG").string()));
    {
        PendingOutput out((d / "f.png").string());
        write_image(out, frame);
    }
    ImageData png = read_image((d / "f.png").string());
    REQUIRE(png.channels == 4);
    CHECK(png.pixels[4 * 1 + 0] == Approx(40 / 255.0f));

    const std::string tif = (d / "f.tif").string();
    if (openimageio_available()) {
        CHECK_NOTHROW(require_frame_extension(tif));
        {
            PendingOutput out(tif);
            write_image(out, frame);
        }
        std::ifstream in(tif, std::ios::binary);
        char magic[4] = {};
        in.read(magic, 4);
        CHECK(std::string(magic, 2) == "II"); // a little-endian TIFF, not PNG bytes
        ImageData back = read_image(tif);     // read by OpenImageIO (no PNG/EXR signature)
        REQUIRE(back.width == 3);
        REQUIRE(back.height == 2);
        REQUIRE(back.channels == 4);
        for (std::size_t i = 0; i < 6; ++i)
            for (int c = 0; c < 4; ++c)
                CHECK(back.pixels[4 * i + c] * 255.0f ==
                      Approx(float((frame.pixels[i] >> (8 * c)) & 0xFF)).margin(1e-3));
        CHECK_THROWS_WITH(require_frame_extension((d / "f.nosuchformat").string()),
                          Catch::Contains("no writer"));
    } else {
        CHECK_THROWS_WITH(require_frame_extension(tif),
                          Catch::Contains("f.tif") && Catch::Contains("NOC_WITH_OPENIMAGEIO"));
        PendingOutput out(tif);
        CHECK_THROWS_AS(write_image(out, frame), Error);
    }
}
