#pragma once
// How far trained models are from the exact SDF, in texels: at the band texel centres (what
// inference at the trained size reads, through batch-fused inference) and at random points of
// the band (what a finer re-inference reads, through the C++ twin), over the whole band and
// within 1.5 texels of the outline, where renders are decided.
#include "noc/export/noc_core_export.h"
#include "noc/model/cache_buffer_layout.hpp"
#include "noc/runtime/runtime.hpp"
#include "noc/sdf/sdf_reference.hpp"

#include <vector>

namespace noc {

// RMS and maximum of absolute errors; a NaN error makes both NaN.
struct NOC_CORE_EXPORT ErrorStats {
    double rms = 0, max = 0;
    std::size_t count = 0;
    void add(double e);
    void merge(const ErrorStats& o);
    void finish(); // turns the sum of squares into rms
  private:
    double sum2_ = 0;
};

struct NOC_CORE_EXPORT ModelAccuracy {
    ErrorStats centres, centres_near; // band texel centres; those with |d| < 1.5
    ErrorStats random, random_near;   // random band points; those with |d| < 1.5
};

// The accuracy of each glyph's model; params in `layout` (N = shapes.size()), `exact` the exact
// grids at the trained size.
NOC_CORE_EXPORT std::vector<ModelAccuracy> measure_model_accuracy(
    Runtime& runtime, const CacheBufferLayout& layout, const std::vector<float>& params,
    const std::vector<const PreparedShape*>& shapes, const std::vector<SdfGrid>& exact,
    double spread, int random_per_glyph = 2000, std::uint64_t seed = 99);
NOC_CORE_EXPORT ModelAccuracy merge_accuracy(const std::vector<ModelAccuracy>& accuracies);

} // namespace noc
