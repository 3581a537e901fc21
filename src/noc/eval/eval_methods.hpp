#pragma once
// The methods the offline evaluation compares (the paper's Table 1): the NOC and the baselines
// of src/noc/baseline/ (a NeRF-style MLP and 2D Gaussian splatting), which it trains on the same
// glyphs, renders at the same size and scores against the same references, one font's glyphs
// per training run (render_baseline in evaluation.hpp).
#include "noc/baseline/gaussian_config.hpp"
#include "noc/baseline/nerf_config.hpp"
#include "noc/eval/metrics.hpp"
#include "noc/export/noc_api_export.h"
#include "noc/model/training_settings.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace noc {

enum class EvalMethod { Noc, Nerf, Gauss };

NOC_API_EXPORT const char* eval_method_name(EvalMethod method);  // "noc", "nerf", "gauss"
NOC_API_EXPORT const char* eval_method_title(EvalMethod method); // "NOC", "NeRF-MLP", "2D GS"
// "noc,nerf,gauss" (any order, each once); throws InvalidArgument naming the bad entry.
NOC_API_EXPORT std::vector<EvalMethod> parse_eval_methods(const std::string& list);

struct NOC_API_EXPORT BaselineOptions {
    TrainSettings nerf_training; // the NOC's settings: same samples, loss, schedule and Adam
    NerfConfig nerf;
    GaussianConfig gauss;
    GaussianSettings gauss_training;
};

// A baseline's renders of the evaluated glyphs.
struct NOC_API_EXPORT MethodResult {
    EvalMethod method = EvalMethod::Noc;
    std::string model; // its configuration in one line
    std::uint64_t params_per_glyph = 0;
    double train_seconds = 0;                  // all fonts' training loops
    double render_seconds = 0;                 // device time of the renders
    std::vector<std::vector<float>> candidate; // per evaluated glyph
};

} // namespace noc
