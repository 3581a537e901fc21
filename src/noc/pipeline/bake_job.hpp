#pragma once
// A whole bake from a font file to a pack file, as `noc bake`, the C API's noc_bake_to_file and
// Python's bake_to_file run it: the output reserved first (locked, never over an input), the
// glyph set read and every glyph checked, the model chosen from the whole set, an optional
// shard's slice taken, a killed bake's OUT.partial resumed, the glyphs trained in groups with
// their finished models spilled to a nameless scratch file and a checkpoint written after each
// group, and the pack written in its storage. What the job does is told as plain lines (the
// plan, the slice, the resume, the groups) and as BakeProgress; the front ends print or forward
// them.
#include "noc/export/noc_api_export.h"
#include "noc/font/glyph_set.hpp"
#include "noc/pack/nocpack.hpp"
#include "noc/pack/pack_shards.hpp"
#include "noc/pipeline/bake.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace noc {

// How a bake's model is chosen: BakeOptions::model as given, the large model, or the large one
// when the glyph set's outlines are long (choose_model). One rule for every front end.
enum class ModelChoice { Given, Large, Auto };
// "default" (Given), "large", "auto"; throws InvalidArgument naming the text.
NOC_API_EXPORT ModelChoice parse_model_choice(const std::string& name);
// The model `choice` gives for glyphs of this mean visible outline length (texels of the 64 grid).
NOC_API_EXPORT ModelConfig resolve_model(ModelChoice choice, const ModelConfig& given,
                                         double mean_outline_length);

struct NOC_API_EXPORT BakeJob {
    std::string font;                // the font file
    int face = 0;                    // its face index
    GlyphSetSpec glyphs;             // what to bake
    std::string out;                 // the pack to write
    std::vector<std::string> inputs; // other files the caller read for it (a charset file)
    BakeOptions options; // model (with ModelChoice::Given), training, group, spread, margin, ...
    ModelChoice model = ModelChoice::Given;
    ParamStorage storage;           // how the pack stores its parameters
    std::optional<PackShard> shard; // only this slice of the set (a part for noc merge)
    bool resume = false;            // go on from out + ".partial" when it exists
};

// The checkpoint file of a bake to `out` (what `resume` goes on from).
NOC_API_EXPORT std::string bake_partial_path(const std::string& out);

struct NOC_API_EXPORT BakeJobResult {
    std::size_t glyphs = 0;      // in the pack written
    std::size_t param_bytes = 0; // of its parameters in the cache buffer layout (fp32)
    std::vector<char32_t>
        skipped; // characters the font lacks, left out (GlyphSetSpec::skip_missing)
    std::vector<ModelAccuracy> accuracy; // per glyph (empty unless measured)
    double train_seconds = 0;
    ModelConfig model;
};

// Runs the job. `open_device` is called once the font and glyphs have been checked, before any
// training (so a bad font is refused before a device is opened); `note` gets each line of what
// the job does, in order. Throws noc::Error (FileNotFound, FontLoad, MissingGlyph,
// InvalidArgument, Io, ...) with nothing written and an existing output left as it was.
NOC_API_EXPORT BakeJobResult bake_to_file(const BakeJob& job,
                                          const std::function<Runtime&()>& open_device,
                                          const std::function<void(const std::string&)>& note = {},
                                          const BakeProgressFn& progress = {});

} // namespace noc
