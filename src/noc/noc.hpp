#pragma once
// Everything a program needs to bake fonts into neural outline caches, infer their textures
// and render text with them (docs/architecture.md says which stage holds what).
#include "noc/font/char_set.hpp"
#include "noc/font/charset_file.hpp"
#include "noc/font/font_face.hpp"
#include "noc/image/image_io.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/pipeline/bake_job.hpp"
#include "noc/pipeline/evaluate_fonts.hpp"
#include "noc/pipeline/exact_sdf.hpp"
#include "noc/pipeline/infer.hpp"
#include "noc/pipeline/refine.hpp"
#include "noc/pipeline/pack_font.hpp"
#include "noc/pipeline/text_renderer.hpp"
#include "noc/runtime/runtime.hpp"
