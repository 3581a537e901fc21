// image_psnr A.png B.png: the PSNR (dB) between the first channels of two images of one size,
// as the evaluation scores renders; for the edit acceptance checks (tests/cli/cli_edit.cmake).
#include "noc/eval/metrics.hpp"
#include "noc/image/image_io.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <vector>

namespace {
std::vector<float> first_channel(const noc::ImageData& img) {
    std::vector<float> out(std::size_t(img.width) * img.height);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = img.pixels[i * img.channels];
    return out;
}
} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: image_psnr A.png B.png\n";
        return 2;
    }
    try {
        noc::ImageData a = noc::read_image(argv[1]), b = noc::read_image(argv[2]);
        if (a.width != b.width || a.height != b.height) {
            std::cerr << "image_psnr: the images differ in size\n";
            return 1;
        }
        std::printf("%.2f\n", noc::psnr(first_channel(a), first_channel(b)));
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "image_psnr: " << e.what() << "\n";
        return 1;
    }
}
