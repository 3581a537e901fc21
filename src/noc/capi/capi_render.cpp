// The C API's text: a renderer over a pack (noc::TextRenderer) drawing UTF-8 text into the
// caller's RGBA or gray bytes.
#include "noc/capi/capi_call.hpp"
#include "noc/capi/capi_handles.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/style/style_file.hpp"

#include <cmath>
#include <cstring>

namespace {

using noc::Error;
using noc::ErrorKind;

void check_settings(const noc_render_settings& s) {
    for (int c = 0; c < 4; ++c)
        if (!(s.color[c] >= 0 && s.color[c] <= 1 && s.background[c] >= 0 && s.background[c] <= 1))
            throw Error(ErrorKind::InvalidArgument, "colour channel outside 0..1");
    if (!(s.padding >= 0 && s.padding <= 4096))
        throw Error(ErrorKind::InvalidArgument, "padding outside 0..4096");
}

// What a frame is drawn from, as bytes: the same key, the same frame.
std::string frame_key(const std::string& text, float px, const noc_render_settings& s) {
    std::string key(reinterpret_cast<const char*>(&px), sizeof px);
    key.append(reinterpret_cast<const char*>(&s), sizeof s);
    return key + text;
}

void write_pixels(const noc::Rgba8Image& frame, noc_pixel_format format, uint8_t* out) {
    const std::size_t n = frame.pixels.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t p = frame.pixels[i]; // R in the low byte
        const unsigned r = p & 0xFF, g = (p >> 8) & 0xFF, b = (p >> 16) & 0xFF, a = p >> 24;
        if (format == NOC_PIXELS_RGBA8) {
            out[4 * i] = std::uint8_t(r);
            out[4 * i + 1] = std::uint8_t(g);
            out[4 * i + 2] = std::uint8_t(b);
            out[4 * i + 3] = std::uint8_t(a);
        } else {
            out[i] = std::uint8_t((2126 * r + 7152 * g + 722 * b + 5000) / 10000);
        }
    }
}

} // namespace

extern "C" {

noc_render_settings noc_render_settings_default(void) {
    const noc::FrameStyle frame;
    noc_render_settings s{};
    for (int c = 0; c < 4; ++c) {
        s.color[c] = 1;
        s.background[c] = frame.background[c];
    }
    s.padding = frame.padding;
    return s;
}

noc_status noc_renderer_create(noc_context* context, const noc_pack* pack, const char* font_path,
                               noc_renderer** out) {
    return noc::capi::guarded("noc_renderer_create", [&] {
        noc::capi::require(out, "out");
        *out = nullptr;
        noc::capi::require(context, "context");
        noc::capi::require(pack, "pack");
        const std::string option = font_path ? noc::capi::string_arg(font_path, "font_path") : "";
        // A baked pack has no file to look beside (not the working directory).
        if (option.empty() && pack->pack.font_file.empty() && pack->path.empty())
            throw Error(ErrorKind::FileNotFound,
                        "the pack was baked without its font (embed_font 0); give font_path");
        // As noc render finds it: the named file, else the embedded font, else one beside the
        // pack's file; verified by the pack's hash.
        const std::string font = noc::find_pack_font(pack->pack, pack->path, option);
        noc::ShapingFont shaping = noc::open_pack_font(pack->pack, pack->path, font);
        // A copy of the context's Runtime shares its device (a default one would open another).
        std::unique_ptr<noc_renderer> r(new noc_renderer{context->runtime, {}, {}, {}, {}});
        r->renderer = std::make_unique<noc::TextRenderer>(
            r->runtime, std::vector<noc::NocPack>{pack->pack}, std::move(shaping));
        *out = r.release();
        return NOC_OK;
    });
}

void noc_renderer_destroy(noc_renderer* renderer) {
    delete renderer;
}

noc_status noc_render_text(noc_renderer* renderer, const char* text, float pixel_height,
                           const noc_render_settings* settings, noc_pixel_format format,
                           uint8_t* pixels, size_t capacity, int* width, int* height) {
    return noc::capi::guarded("noc_render_text", [&] {
        noc::capi::require(width, "width");
        noc::capi::require(height, "height");
        *width = *height = 0;
        noc::capi::require(renderer, "renderer");
        const std::string utf8 = noc::capi::string_arg(text, "text");
        if (!(pixel_height >= 1 && pixel_height <= 4096))
            throw Error(ErrorKind::InvalidArgument, "pixel height outside 1..4096");
        const int channels = noc::capi::c_enum_value(format); // 1 or 4
        if (channels != NOC_PIXELS_GRAY8 && channels != NOC_PIXELS_RGBA8)
            throw Error(ErrorKind::InvalidArgument, "format is not a noc_pixel_format");
        const noc_render_settings s = settings ? *settings : noc_render_settings_default();
        check_settings(s);
        std::string key = frame_key(utf8, pixel_height, s);
        if (key != renderer->frame_key || renderer->frame.pixels.empty()) {
            renderer->frame_key.clear(); // no stale frame after a failure
            noc::TextStyle style;
            style.size_px = pixel_height;
            std::memcpy(style.color, s.color, sizeof style.color);
            noc::FrameStyle frame;
            std::memcpy(frame.background, s.background, sizeof frame.background);
            frame.padding = s.padding;
            frame.style = renderer->style;
            renderer->frame = renderer->renderer->render(utf8, style, frame);
            renderer->frame_key = std::move(key);
        }
        const noc::Rgba8Image& f = renderer->frame;
        *width = f.width;
        *height = f.height;
        if (!pixels) return NOC_OK;
        noc::capi::require_capacity(capacity, f.pixels.size() * std::size_t(format),
                                    "pixels (bytes)");
        write_pixels(f, format, pixels);
        return NOC_OK;
    });
}

noc_status noc_renderer_set_style(noc_renderer* renderer, const char* style_path) {
    return noc::capi::guarded("noc_renderer_set_style", [&] {
        noc::capi::require(renderer, "renderer");
        noc::StyleGraph style;
        if (style_path)
            style = noc::read_style_file(noc::capi::string_arg(style_path, "style_path"));
        renderer->style = std::move(style);
        renderer->frame_key.clear(); // the next frame is drawn anew
        return NOC_OK;
    });
}

} // extern "C"
