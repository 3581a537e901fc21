#pragma once
// Image files through OpenImageIO: PNG (8- and 16-bit) and OpenEXR (float). Pixels are
// floats in [0, 1] (PNG) or any float (EXR), row-major, top row first, channels interleaved.
// Writes are atomic: a temporary file in the same directory, then a rename.
#include <string>
#include <vector>

namespace noc {

struct ImageData {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;
};

enum class PngDepth { Bits8 = 8, Bits16 = 16 };

void write_png(const std::string& path, const float* pixels, int width, int height, int channels,
               PngDepth depth = PngDepth::Bits16);
void write_exr(const std::string& path, const float* pixels, int width, int height, int channels);
// Reads any format OIIO knows, converted to float.
ImageData read_image(const std::string& path);

} // namespace noc
