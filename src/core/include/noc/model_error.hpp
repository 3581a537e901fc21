#pragma once
// How far trained models are from the exact SDF, in texels (SPEC §2 units): at the band
// texel centres (what 64×64 inference reads) and at random points of the band (what a
// finer re-inference reads), over the whole band and within 1.5 texels of the outline.
#include "noc/cache_buffer_layout.hpp"
#include "noc/cl_runtime.hpp"
#include "noc/sdf_reference.hpp"

#include <vector>

namespace noc {

struct ErrorStats {
    double rms = 0, max = 0, mean_abs = 0;
    std::size_t count = 0;
    void add(double e);
    void merge(const ErrorStats& o);
    void finish(); // turns sums into rms / mean
  private:
    double sum2_ = 0, sum_ = 0;
};

struct ModelErrorReport {
    ErrorStats centres, centres_near; // band texel centres; those with |d| < 1.5
    ErrorStats random, random_near;   // random band points; those with |d| < 1.5
};

// Errors of each glyph's model; params in `layout` (N = shapes.size()). Centres go through the
// device's infer_textures; random points through the C++ reference forward pass.
std::vector<ModelErrorReport> measure_model_error(Runtime& runtime, const CacheBufferLayout& layout,
                                                  const std::vector<float>& params,
                                                  const std::vector<const PreparedShape*>& shapes,
                                                  const std::vector<SdfGrid>& exact, double spread,
                                                  int random_per_glyph = 2000,
                                                  std::uint64_t seed = 99);
ModelErrorReport merge_reports(const std::vector<ModelErrorReport>& reports);

} // namespace noc
