#pragma once
// Image files: PNG (8- and 16-bit, libpng) and OpenEXR (float, OpenEXR); with OpenImageIO
// (built with NOC_WITH_OPENIMAGEIO=ON, off by default) also every other format it reads, and
// RGBA frames in every format it writes. Pixels are floats in [0, 1] (PNG) or any float (EXR),
// row-major, top row first, channels interleaved.
// Writes are atomic: a temporary file in the same directory, then a rename.
#include "noc/export/noc_image_export.h"
#include "noc/runtime/atomic_file.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

// Images are untrusted input, and what is written is read again: every side and the total
// number of values (pixels × channels) are bounded, read and written, before any allocation.
// An RGBA frame holds at most 2^26 pixels (8192 × 8192).
constexpr long kMaxImageSide = 1 << 16;
constexpr std::size_t kMaxImageValues = std::size_t{1} << 28; // 1 GiB of floats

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
// Whether this build has OpenImageIO for the formats beyond PNG and OpenEXR.
NOC_IMAGE_EXPORT bool openimageio_available();
// Throws InvalidArgument unless write_image can write `path`: a .png, or with OpenImageIO any
// extension it has a writer for. The message says what is missing; callers check before work.
NOC_IMAGE_EXPORT void require_frame_extension(const std::string& path);
// An RGBA8 frame in the format its file's extension names: PNG through libpng, other formats
// through OpenImageIO (8 bits a channel).
NOC_IMAGE_EXPORT void write_image(PendingOutput& out, const Rgba8Image& image);
NOC_IMAGE_EXPORT void write_exr(const std::string& path, const float* pixels, int width, int height,
                                int channels);
// Reads a PNG or an OpenEXR file (by its signature), or with OpenImageIO any format it reads,
// converted to float (8- and 16-bit samples to [0, 1]); ErrorKind::Image otherwise.
NOC_IMAGE_EXPORT ImageData read_image(const std::string& path);

} // namespace noc
