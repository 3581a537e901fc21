#pragma once
// What a batched trainer reports every few steps (the NOC's and the NeRF-MLP baseline's): each
// glyph's loss gathered from its NOC_CHUNKS gradient blocks, a stop on the first non-finite one,
// and the progress record.
#include "noc/export/noc_core_export.h"
#include "noc/model/trainer.hpp"

#include <cstdint>
#include <vector>

namespace noc {

// losses: the kernel's per-(glyph, chunk) losses; sums each glyph's into last_loss[g] and returns
// the mean over glyphs. Throws InvalidArgument naming the glyph (by its key) and `iteration`
// when a loss is not finite: every later step would only spread NaN through Adam.
NOC_CORE_EXPORT double gather_chunk_losses(const std::vector<float>& losses,
                                           const std::vector<std::uint32_t>& keys, int iteration,
                                           std::vector<double>& last_loss);

// The record after `done` of `iterations` steps of `glyphs` glyphs at `batch` samples each.
NOC_CORE_EXPORT TrainProgress train_progress(int done, int iterations, double loss,
                                             double elapsed_s, int batch, std::uint32_t glyphs);

} // namespace noc
