#include "noc/image/image_io.hpp"

#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

namespace noc {

namespace {

void check(const std::string& path, int width, int height, int channels) {
    if (width < 1 || height < 1 || channels < 1 || channels > 4 || width > 1 << 16 ||
        height > 1 << 16)
        throw Error(ErrorKind::Image, path + ": bad image dimensions " + std::to_string(width) +
                                          "x" + std::to_string(height) + "x" +
                                          std::to_string(channels));
}

// Encodes into the output's temporary, then moves it into place.
void write(PendingOutput& target, const char* format, OIIO::TypeDesc type, const void* data,
           OIIO::TypeDesc data_type, int width, int height, int channels) {
    const std::string& path = target.path();
    check(path, width, height, channels);
    target.commit_with(
        [&](const std::string& tmp) {
            auto out = OIIO::ImageOutput::create(format);
            if (!out) throw Error(ErrorKind::Image, path + ": no OpenImageIO writer for " + format);
            OIIO::ImageSpec spec(width, height, channels, type);
            if (std::string(format) == "openexr") spec.attribute("compression", "zip");
            if (!out->open(tmp, spec))
                throw Error(ErrorKind::Image, path + ": cannot create: " + out->geterror());
            bool ok = out->write_image(data_type, data);
            std::string err = ok ? "" : out->geterror();
            if (!out->close() && ok) {
                ok = false;
                err = out->geterror();
            }
            if (!ok) throw Error(ErrorKind::Image, path + ": write failed: " + err);
        },
        ErrorKind::Image);
}

} // namespace

void write_png(const std::string& path, const float* pixels, int width, int height, int channels,
               PngDepth depth) {
    PendingOutput out(path);
    write_png(out, pixels, width, height, channels, depth);
}

void write_png(PendingOutput& path, const float* pixels, int width, int height, int channels,
               PngDepth depth) {
    check(path.path(), width, height, channels);
    // Quantise here (round to nearest) so the file's meaning does not depend on OIIO's rule.
    std::size_t n = static_cast<std::size_t>(width) * height * channels;
    auto q = [&](float v, float max) {
        float c = std::isfinite(v) ? std::fmin(std::fmax(v, 0.0f), 1.0f) : 0.0f;
        return std::lround(c * max);
    };
    if (depth == PngDepth::Bits16) {
        std::vector<std::uint16_t> buf(n);
        for (std::size_t i = 0; i < n; ++i)
            buf[i] = static_cast<std::uint16_t>(q(pixels[i], 65535));
        write(path, "png", OIIO::TypeDesc::UINT16, buf.data(), OIIO::TypeDesc::UINT16, width,
              height, channels);
    } else {
        std::vector<std::uint8_t> buf(n);
        for (std::size_t i = 0; i < n; ++i)
            buf[i] = static_cast<std::uint8_t>(q(pixels[i], 255));
        write(path, "png", OIIO::TypeDesc::UINT8, buf.data(), OIIO::TypeDesc::UINT8, width, height,
              channels);
    }
}

void write_png(const std::string& path, const Rgba8Image& image) {
    PendingOutput out(path);
    write_png(out, image);
}

void write_png(PendingOutput& path, const Rgba8Image& image) {
    check(path.path(), image.width, image.height, 4);
    if (image.pixels.size() != std::size_t(image.width) * image.height)
        throw Error(ErrorKind::Image, path.path() + ": the image holds " +
                                          std::to_string(image.pixels.size()) + " pixels, not " +
                                          std::to_string(image.width) + "x" +
                                          std::to_string(image.height));
    // Bytes R, G, B, A in memory order: the packed pixels as they are on a little-endian host,
    // a copy elsewhere.
    const std::uint32_t probe = 1;
    if (*reinterpret_cast<const std::uint8_t*>(&probe) == 1) {
        write(path, "png", OIIO::TypeDesc::UINT8, image.pixels.data(), OIIO::TypeDesc::UINT8,
              image.width, image.height, 4);
        return;
    }
    std::vector<std::uint8_t> bytes(image.pixels.size() * 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            bytes[4 * i + c] = static_cast<std::uint8_t>(image.pixels[i] >> (8 * c));
    write(path, "png", OIIO::TypeDesc::UINT8, bytes.data(), OIIO::TypeDesc::UINT8, image.width,
          image.height, 4);
}

void write_exr(const std::string& path, const float* pixels, int width, int height, int channels) {
    PendingOutput out(path);
    write(out, "openexr", OIIO::TypeDesc::FLOAT, pixels, OIIO::TypeDesc::FLOAT, width, height,
          channels);
}

ImageData read_image(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(ErrorKind::Image, path + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    check(path, spec.width, spec.height, spec.nchannels);
    ImageData img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
    if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
        throw Error(ErrorKind::Image, path + ": read failed: " + in->geterror());
    in->close();
    return img;
}

} // namespace noc
