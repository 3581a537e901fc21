#pragma once
// What the C API's opaque handles hold.
#include "noc/capi/noc_c.h"
#include "noc/image/image_io.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/runtime/runtime.hpp"

#include <memory>
#include <string>

struct noc_context {
    noc::Runtime runtime;
};

struct noc_pack {
    noc::NocPack pack;
    std::string path; // the file it was read from ("" for a bake): a font may sit beside it
};

struct noc_renderer {
    noc::Runtime runtime; // shares the context's device, so the renderer may outlive it
    std::unique_ptr<noc::TextRenderer> renderer;
    // The last frame and what it was drawn from (asking for the size, then the pixels).
    std::string frame_key;
    noc::Rgba8Image frame;
    noc::StyleGraph style; // noc_renderer_set_style's (no layers: the plain fill)
};
