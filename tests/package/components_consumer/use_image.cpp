// noc::image: a PNG written through libpng and read back.
#include "common.hpp"
#include "noc/image/image_io.hpp"

int run(const std::string&, const std::string&, const std::string& out) {
    noc::Rgba8Image image;
    image.width = 2;
    image.height = 1;
    image.pixels = {0xff0000ffu, 0xff00ff00u};
    const std::string path = out + "/use_image.png";
    noc::write_png(path, image);
    const noc::ImageData back = noc::read_image(path);
    std::printf("image: %d x %d, %d channels read back\n", back.width, back.height, back.channels);
    return back.width == 2 && back.height == 1 ? 0 : 1;
}
