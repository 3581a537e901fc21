#include "noc/baseline/gaussian_config.hpp"

#include "noc/model/lr_schedule.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace noc {

namespace {
[[noreturn]] void bad(const char* where, const std::string& what) {
    throw Error(ErrorKind::InvalidArgument, std::string(where) + ": " + what);
}
} // namespace

void GaussianConfig::validate() const {
    const char* w = "gaussian config";
    if (count < 1 || count > kMaxGaussians)
        bad(w, "count must be 1 to " + std::to_string(kMaxGaussians) + " (got " +
                   std::to_string(count) + ")");
    if (!(min_scale >= 1e-3 && min_scale <= 64)) bad(w, "min_scale must be in [0.001, 64] texels");
    if (!(max_scale >= min_scale && max_scale <= 64))
        bad(w, "max_scale must be in [min_scale, 64] texels");
}

std::string GaussianConfig::to_defines() const {
    std::ostringstream s;
    s.precision(9);
    s << std::showpoint; // "3.00000000f": a float literal needs its point
    s << "-DNOC_GS_PARAMS=" << params_per_gaussian << " -DNOC_GS_CUTOFF=" << kGaussianCutoff
      << "f -DNOC_GS_ALPHA_MAX=" << kGaussianAlphaMax << "f";
    return s.str();
}

std::string GaussianConfig::describe() const {
    std::ostringstream s;
    s << count << " Gaussians (" << total_params() << " parameters), scales " << min_scale << " to "
      << max_scale << " texels";
    return s.str();
}

bool GaussianConfig::operator==(const GaussianConfig& o) const {
    return count == o.count && min_scale == o.min_scale && max_scale == o.max_scale;
}

GaussianConfig matching_budget(std::uint32_t params) {
    const std::uint32_t p = GaussianConfig::params_per_gaussian;
    std::uint32_t lo = params / p; // lo * p <= params < (lo + 1) * p
    std::uint32_t n = (params - lo * p) * 2 > p ? lo + 1 : lo;
    if (n < 1 || n > static_cast<std::uint32_t>(kMaxGaussians))
        bad("gaussian budget", std::to_string(params) + " parameters give " + std::to_string(n) +
                                   " Gaussians, outside 1 to " + std::to_string(kMaxGaussians));
    GaussianConfig c;
    c.count = static_cast<int>(n);
    return c;
}

void GaussianSettings::validate() const {
    const char* w = "gaussian training";
    if (iterations < 1 || iterations > 1000000) bad(w, "iterations must be 1 to 1000000");
    if (!(lr > 0 && lr <= 10)) bad(w, "lr must be in (0, 10]");
    if (!(lr_final > 0 && lr_final <= 1)) bad(w, "lr_final must be in (0, 1]");
    if (!(adam.beta1 >= 0 && adam.beta1 < 1) || !(adam.beta2 >= 0 && adam.beta2 < 1) ||
        !(adam.eps > 0 && adam.eps < 1))
        bad(w, "Adam betas must be in [0, 1) and eps in (0, 1)");
    if (!(huber_beta > 0 && huber_beta <= 1e6)) bad(w, "huber_beta must be in (0, 1e6]");
    if (train_size < 8 || train_size > kMaxGaussianImageSide)
        bad(w, "train_size must be 8 to " + std::to_string(kMaxGaussianImageSide) + " pixels");
    if (subrows < 1 || subrows > 256) bad(w, "subrows must be 1 to 256");
    if (!(init_scale > 0 && init_scale <= 100)) bad(w, "init_scale must be in (0, 100]");
    if (!(init_opacity > 0 && init_opacity < 1)) bad(w, "init_opacity must be in (0, 1)");
    if (report_every < 1) bad(w, "report_every must be positive");
}

double gaussian_learning_rate(const GaussianSettings& s, int step) {
    return LrSchedule::smooth(s.lr, s.lr_final, s.iterations).at(step);
}

} // namespace noc
