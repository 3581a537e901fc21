#include "noc/image/image_io.hpp"

#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/bounded_file.hpp"
#include "noc/runtime/errors.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <fcntl.h>
#include <png.h>
#include <unistd.h>
#ifdef NOC_HAVE_OPENIMAGEIO
#include <OpenImageIO/imageio.h>
#endif

#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>

namespace noc {

namespace {

void check(const std::string& path, long width, long height, long channels) {
    if (width < 1 || height < 1 || channels < 1 || channels > 4 || width > kMaxImageSide ||
        height > kMaxImageSide ||
        std::size_t(width) * std::size_t(height) * channels > kMaxImageValues)
        throw Error(ErrorKind::Image, path + ": bad image dimensions " + std::to_string(width) +
                                          "x" + std::to_string(height) + "x" +
                                          std::to_string(channels));
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File open_file(const std::string& path, const char* mode, const std::string& label) {
    // Writing: O_NOFOLLOW, so a temporary whose name was swapped for a symlink is never written
    // through (runtime/temporary_file).
    File f(mode[0] == 'r' ? std::fopen(path.c_str(), mode) : nullptr);
    if (mode[0] != 'r') {
        const int fd =
            ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd >= 0) {
            f.reset(::fdopen(fd, mode));
            if (!f) ::close(fd);
        }
    }
    if (!f)
        throw Error(ErrorKind::Image,
                    label + (mode[0] == 'r' ? ": cannot read image" : ": cannot create"));
    return f;
}

// libpng reports errors through a callback that must not return: it records the message and
// jumps back to the setjmp of the call in progress, which throws from C++ code.
struct PngErrors {
    std::jmp_buf jump;
    char message[256] = {};
    int system_error = 0; // errno when libpng failed (a write's ENOSPC), 0 if none
};
void png_fail(png_structp png, png_const_charp msg) {
    auto* e = static_cast<PngErrors*>(png_get_error_ptr(png));
    e->system_error = errno;
    std::snprintf(e->message, sizeof e->message, "%s", msg);
    std::longjmp(e->jump, 1);
}
void png_warn(png_structp, png_const_charp) {}

// Rows of 8- or 16-bit samples (16-bit in host order: written big-endian as PNG stores them).
void encode_png(const std::string& tmp, const std::string& label, const std::uint8_t* data,
                int width, int height, int channels, int bits) {
    File f = open_file(tmp, "wb", label);
    static const int kColour[5] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                   PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    const std::size_t row_bytes = std::size_t(width) * channels * (bits / 8);
    std::vector<png_bytep> rows(height);
    for (int y = 0; y < height; ++y)
        rows[y] = const_cast<png_bytep>(data + std::size_t(y) * row_bytes);
    PngErrors err;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, png_fail, png_warn);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw Error(ErrorKind::Image, label + ": out of memory encoding the PNG");
    }
    errno = 0;
    if (setjmp(err.jump)) {
        png_destroy_write_struct(&png, &info);
        throw Error(ErrorKind::Image,
                    label + ": write failed: " + err.message +
                        (err.system_error != 0
                             ? std::string(" (") + std::strerror(err.system_error) + ")"
                             : std::string()));
    }
    png_init_io(png, f.get());
    png_set_IHDR(png, info, width, height, bits, kColour[channels], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const std::uint16_t probe = 1;
    if (bits == 16 && *reinterpret_cast<const std::uint8_t*>(&probe) == 1) png_set_swap(png);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(f.get()) != 0 || std::ferror(f.get()) || std::fclose(f.release()) != 0)
        throw Error(ErrorKind::Image,
                    label + ": write failed" +
                        (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
}

void write_png_samples(PendingOutput& target, const std::uint8_t* data, int width, int height,
                       int channels, int bits) {
    require_image_extension(target.path(), ".png");
    check(target.path(), width, height, channels);
    target.commit_with(
        [&](const std::string& tmp) {
            encode_png(tmp, target.path(), data, width, height, channels, bits);
        },
        ErrorKind::Image);
}

ImageData read_png(const std::string& path, std::FILE* f) {
    // What the decode changes lives on the heap: automatic variables changed between setjmp and
    // longjmp would be indeterminate after the jump.
    struct State {
        PngErrors err;
        ImageData img;
        std::vector<std::uint8_t> bytes;
        std::vector<png_bytep> rows;
        int bits = 8;
        bool sane = false;
    };
    auto st = std::make_unique<State>();
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &st->err, png_fail, png_warn);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw Error(ErrorKind::Image, path + ": out of memory decoding the PNG");
    }
    if (setjmp(st->err.jump)) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw Error(ErrorKind::Image, path + ": not a readable PNG: " + st->err.message);
    }
    png_init_io(png, f);
    png_set_user_limits(png, 1 << 16, 1 << 16);
    png_read_info(png, info);
    // Everything to 8 or 16 bits a sample, grey or RGB, with alpha when the file has it.
    png_set_expand(png); // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    ImageData& img = st->img;
    img.width = static_cast<int>(png_get_image_width(png, info));
    img.height = static_cast<int>(png_get_image_height(png, info));
    img.channels = png_get_channels(png, info);
    st->bits = png_get_bit_depth(png, info);
    const std::size_t row_bytes = png_get_rowbytes(png, info);
    // Bounded before the allocation.
    st->sane = img.width >= 1 && img.height >= 1 && img.channels >= 1 && img.channels <= 4 &&
               (st->bits == 8 || st->bits == 16) &&
               std::size_t(img.width) * img.height * img.channels <= kMaxImageValues &&
               row_bytes == std::size_t(img.width) * img.channels * (st->bits / 8);
    if (st->sane) {
        st->bytes.resize(row_bytes * img.height);
        st->rows.resize(img.height);
        for (int y = 0; y < img.height; ++y)
            st->rows[y] = st->bytes.data() + std::size_t(y) * row_bytes;
        png_read_image(png, st->rows.data());
        png_read_end(png, nullptr);
    }
    png_destroy_read_struct(&png, &info, nullptr);
    if (!st->sane) {
        check(path, img.width, img.height, img.channels);
        throw Error(ErrorKind::Image, path + ": unsupported PNG layout");
    }
    const std::size_t n = std::size_t(img.width) * img.height * img.channels;
    const std::vector<std::uint8_t>& bytes = st->bytes;
    img.pixels.resize(n);
    if (st->bits == 8)
        for (std::size_t i = 0; i < n; ++i)
            img.pixels[i] = bytes[i] / 255.0f;
    else
        for (std::size_t i = 0; i < n; ++i) // PNG stores 16-bit samples big-endian
            img.pixels[i] = float((bytes[2 * i] << 8) | bytes[2 * i + 1]) / 65535.0f;
    return std::move(img);
}

// Channel names by count, as other tools write them.
const std::vector<const char*>& exr_names(int channels) {
    static const std::array<std::vector<const char*>, 5> names = {
        std::vector<const char*>{}, {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    return names.at(channels);
}

ImageData read_exr(const std::string& path) {
    try {
        Imf::InputFile in(path.c_str());
        const Imath::Box2i dw = in.header().dataWindow();
        const long width = long(dw.max.x) - dw.min.x + 1, height = long(dw.max.y) - dw.min.y + 1;
        std::vector<std::string> channels;
        const Imf::ChannelList& list = in.header().channels();
        for (int c = 4; c >= 1 && channels.empty(); --c) {
            bool all = true;
            for (const char* name : exr_names(c))
                all = all && list.findChannel(name);
            if (all)
                for (const char* name : exr_names(c))
                    channels.push_back(name);
        }
        if (channels.empty()) // other names: the file's first four, in its order
            for (auto it = list.begin(); it != list.end() && channels.size() < 4; ++it)
                channels.push_back(it.name());
        check(path, width, height, static_cast<long>(channels.size()));
        ImageData img;
        img.width = static_cast<int>(width);
        img.height = static_cast<int>(height);
        img.channels = static_cast<int>(channels.size());
        img.pixels.assign(std::size_t(width) * height * img.channels, 0.0f);
        Imf::FrameBuffer fb;
        const std::size_t xs = sizeof(float) * img.channels, ys = xs * width;
        // The slice's base is where pixel (0, 0) would be, for a window that starts elsewhere.
        char* base = reinterpret_cast<char*>(img.pixels.data()) -
                     std::ptrdiff_t(dw.min.x) * std::ptrdiff_t(xs) -
                     std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(ys);
        for (int c = 0; c < img.channels; ++c)
            fb.insert(channels[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
        in.setFrameBuffer(fb);
        in.readPixels(dw.min.y, dw.max.y);
        return img;
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(ErrorKind::Image, path + ": not a readable OpenEXR image: " + e.what());
    }
}

} // namespace

void require_image_extension(const std::string& path, const std::string& extension) {
    auto lower = [](std::string s) {
        for (char& ch : s)
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        return s;
    };
    const std::string p = lower(path);
    if (p.size() <= extension.size() ||
        p.compare(p.size() - extension.size(), extension.size(), lower(extension)) != 0)
        throw Error(ErrorKind::InvalidArgument,
                    path + ": this is written as " +
                        (lower(extension) == ".exr" ? std::string("OpenEXR") : "PNG") +
                        ": name the file *" + extension);
}

void write_png(const std::string& path, const float* pixels, int width, int height, int channels,
               PngDepth depth) {
    PendingOutput out(path);
    write_png(out, pixels, width, height, channels, depth);
}

void write_png(PendingOutput& path, const float* pixels, int width, int height, int channels,
               PngDepth depth) {
    check(path.path(), width, height, channels);
    // Quantise here: round to nearest, NaN to 0.
    std::size_t n = static_cast<std::size_t>(width) * height * channels;
    auto q = [&](float v, float max) {
        float c = std::isfinite(v) ? std::fmin(std::fmax(v, 0.0f), 1.0f) : 0.0f;
        return std::lround(c * max);
    };
    if (depth == PngDepth::Bits16) {
        std::vector<std::uint16_t> buf(n);
        for (std::size_t i = 0; i < n; ++i)
            buf[i] = static_cast<std::uint16_t>(q(pixels[i], 65535));
        write_png_samples(path, reinterpret_cast<const std::uint8_t*>(buf.data()), width, height,
                          channels, 16);
    } else {
        std::vector<std::uint8_t> buf(n);
        for (std::size_t i = 0; i < n; ++i)
            buf[i] = static_cast<std::uint8_t>(q(pixels[i], 255));
        write_png_samples(path, buf.data(), width, height, channels, 8);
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
        write_png_samples(path, reinterpret_cast<const std::uint8_t*>(image.pixels.data()),
                          image.width, image.height, 4, 8);
        return;
    }
    std::vector<std::uint8_t> bytes(image.pixels.size() * 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            bytes[4 * i + c] = static_cast<std::uint8_t>(image.pixels[i] >> (8 * c));
    write_png_samples(path, bytes.data(), image.width, image.height, 4, 8);
}

void write_exr(const std::string& path, const float* pixels, int width, int height, int channels) {
    require_image_extension(path, ".exr");
    PendingOutput out(path);
    check(path, width, height, channels);
    out.commit_with(
        [&](const std::string& tmp) {
            try {
                Imf::Header header(width, height);
                header.compression() = Imf::ZIP_COMPRESSION;
                const std::vector<const char*>& names = exr_names(channels);
                for (const char* name : names)
                    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
                Imf::OutputFile file(tmp.c_str(), header);
                Imf::FrameBuffer fb;
                const std::size_t xs = sizeof(float) * channels;
                char* base = reinterpret_cast<char*>(const_cast<float*>(pixels));
                for (int c = 0; c < channels; ++c)
                    fb.insert(names[c],
                              Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, xs * width));
                file.setFrameBuffer(fb);
                file.writePixels(height);
            } catch (const std::exception& e) {
                throw Error(ErrorKind::Image, path + ": write failed: " + e.what());
            }
        },
        ErrorKind::Image);
}

bool openimageio_available() {
#ifdef NOC_HAVE_OPENIMAGEIO
    return true;
#else
    return false;
#endif
}

namespace {

bool ends_with_png(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    for (char& ch : ext)
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return ext == ".png";
}

} // namespace

void require_frame_extension(const std::string& path) {
    if (ends_with_png(path)) return;
#ifdef NOC_HAVE_OPENIMAGEIO
    // create() picks the writer by the extension without touching the file.
    if (OIIO::ImageOutput::create(path)) return;
    (void)OIIO::geterror(); // clears OpenImageIO's message for this thread
    throw Error(ErrorKind::InvalidArgument,
                path + ": OpenImageIO has no writer for this extension (.png, .tif, .jpg, "
                       ".bmp, .tga, .exr, ... are written)");
#else
    throw Error(ErrorKind::InvalidArgument,
                path + ": this build writes frames as PNG only: name the file *.png (other "
                       "formats need noc built with NOC_WITH_OPENIMAGEIO=ON)");
#endif
}

void write_image(PendingOutput& out, const Rgba8Image& image) {
    require_frame_extension(out.path());
    if (ends_with_png(out.path())) {
        write_png(out, image);
        return;
    }
#ifdef NOC_HAVE_OPENIMAGEIO
    check(out.path(), image.width, image.height, 4);
    if (image.pixels.size() != std::size_t(image.width) * image.height)
        throw Error(ErrorKind::Image, out.path() + ": the image holds " +
                                          std::to_string(image.pixels.size()) + " pixels");
    std::vector<std::uint8_t> bytes(image.pixels.size() * 4);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            bytes[4 * i + c] = static_cast<std::uint8_t>(image.pixels[i] >> (8 * c));
    out.commit_with(
        [&](const std::string& tmp) {
            auto file = OIIO::ImageOutput::create(tmp); // the temporary keeps the extension
            const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
            if (!file || !file->open(tmp, spec) ||
                !file->write_image(OIIO::TypeDesc::UINT8, bytes.data()) || !file->close())
                throw Error(ErrorKind::Image, out.path() + ": OpenImageIO could not write it: " +
                                                  (file ? file->geterror() : OIIO::geterror()));
        },
        ErrorKind::Image);
#endif
}

#ifdef NOC_HAVE_OPENIMAGEIO
namespace {
ImageData read_with_openimageio(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in)
        throw Error(ErrorKind::Image,
                    path + ": not a PNG or OpenEXR image, nor one OpenImageIO reads (" +
                        OIIO::geterror() + ")");
    const OIIO::ImageSpec& spec = in->spec();
    check(path, spec.width, spec.height, spec.nchannels); // bounded before allocating
    ImageData img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.pixels.resize(std::size_t(img.width) * img.height * img.channels);
    if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
        throw Error(ErrorKind::Image, path + ": " + in->geterror());
    in->close();
    return img;
}
} // namespace
#endif

ImageData read_image(const std::string& path) {
    // A FIFO (or /dev/stdin on a pipe) would block the open or the read forever.
    require_regular_file(path, "image", ErrorKind::Image);
    File f = open_file(path, "rb", path);
    unsigned char magic[8] = {};
    std::size_t got = std::fread(magic, 1, sizeof magic, f.get());
    if (got == 8 && png_sig_cmp(magic, 0, 8) == 0) {
        std::rewind(f.get());
        return read_png(path, f.get());
    }
    if (got >= 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01) {
        f.reset();
        return read_exr(path);
    }
#ifdef NOC_HAVE_OPENIMAGEIO
    f.reset();
    return read_with_openimageio(path);
#else
    throw Error(ErrorKind::Image, path + ": not a PNG or OpenEXR image");
#endif
}

} // namespace noc
