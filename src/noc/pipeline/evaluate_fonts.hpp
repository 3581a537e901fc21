#pragma once
// The fonts an evaluation scores (`noc eval`'s first step, for programs too): each font's
// evaluated characters prepared as its pack's models were fitted (its texture size and margin),
// the pack that serves it (given, matched by font name and checked against the font file, or baked
// here with `bake_options` when none is given and the NOC is evaluated).
#include "noc/eval/eval_methods.hpp"
#include "noc/eval/evaluation.hpp"
#include "noc/export/noc_api_export.h"
#include "noc/pipeline/bake.hpp"

#include <functional>
#include <string>
#include <vector>

namespace noc {

// `fonts`: the font files (the references' outlines); `packs`: pack files, at most one per font
// name, for every font when any is given; `chars`: the evaluated characters. A font without a
// pack is baked when `methods` holds the NOC (`note` says so first) and left without one
// otherwise (the baselines need none). Throws InvalidArgument for a font no given pack serves,
// and what reading a font or pack throws, before any bake.
NOC_API_EXPORT std::vector<EvalFont>
evaluation_fonts(Runtime& runtime, const std::vector<std::string>& fonts,
                 const std::vector<std::string>& packs, const std::vector<char32_t>& chars,
                 const std::vector<EvalMethod>& methods, const BakeOptions& bake_options,
                 const std::function<void(const std::string&)>& note = {});

} // namespace noc
