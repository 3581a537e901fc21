#pragma once
// Image files: PNG (8- and 16-bit, libpng) and OpenEXR (float, OpenEXR). Pixels are
// floats in [0, 1] (PNG) or any float (EXR), row-major, top row first, channels interleaved.
// Writes are atomic: a temporary file in the same directory, then a rename.
#include "noc/export/noc_image_export.h"
#include "noc/runtime/atomic_file.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

struct NOC_IMAGE_EXPORT ImageData {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;
};

enum class PngDepth { Bits8 = 8, Bits16 = 16 };

// An RGBA8 image with each pixel packed little-endian in 32 bits (R in the low byte), row-major,
// top row first: what the real-time renderer produces.
struct NOC_IMAGE_EXPORT Rgba8Image {
    int width = 0, height = 0;
    std::vector<std::uint32_t> pixels;
};

// Throws InvalidArgument unless `path` ends in `extension` (".png", ".exr"; any case): a file is
// written in the format its name says, so the callers check it before any work.
NOC_IMAGE_EXPORT void require_image_extension(const std::string& path,
                                              const std::string& extension);

NOC_IMAGE_EXPORT void write_png(const std::string& path, const float* pixels, int width, int height,
                                int channels, PngDepth depth = PngDepth::Bits16);
// 8-bit RGBA PNG straight from packed pixels (no float copy).
NOC_IMAGE_EXPORT void write_png(const std::string& path, const Rgba8Image& image);
// The same into an output reserved before the work that made the pixels.
NOC_IMAGE_EXPORT void write_png(PendingOutput& out, const float* pixels, int width, int height,
                                int channels, PngDepth depth = PngDepth::Bits16);
NOC_IMAGE_EXPORT void write_png(PendingOutput& out, const Rgba8Image& image);
NOC_IMAGE_EXPORT void write_exr(const std::string& path, const float* pixels, int width, int height,
                                int channels);
// Reads a PNG or an OpenEXR file (by its signature), converted to float; ErrorKind::Image
// otherwise.
NOC_IMAGE_EXPORT ImageData read_image(const std::string& path);

} // namespace noc
