#pragma once
// The device passes of the Gaussian-splatting baseline (kernels/baseline/gaussian_splat.cl),
// shared by render_gaussians and GaussianTrainer; internal (it names OpenCL types).
#include "noc/baseline/gaussian_config.hpp"
#include "noc/export/noc_core_export.h"
#include "noc/runtime/kernel_contract.h"
#include "noc/runtime/launch.hpp"

#include <cstdint>

namespace noc {

// smooth_l1.cl + adam.cl + gaussian_splat.cl with the configuration's defines, built once per
// runtime and configuration.
NOC_CORE_EXPORT cl::Program gaussian_program(Runtime& runtime, const GaussianConfig& config);

// The working set of `glyphs` glyphs' splats at one W×H image size: prepared splats, tile
// lists and the per-pixel output. The parameters stay with the caller.
class NOC_CORE_EXPORT GaussianSplatter {
  public:
    GaussianSplatter(Runtime& runtime, const GaussianConfig& config, std::uint32_t glyphs, int size,
                     int width, int height);

    // Prepares and bins the splats of `params` ([glyph][count][kGaussianParams]).
    void bin(const cl::Buffer& params);
    // After bin: every pixel's opacity into output().
    void render();
    // After bin: against `targets` (glyphs × W × H), output() = d loss / d O * T and the
    // pixels' loss shares; then each splat's gradient into `grads` (the layout of params).
    void loss_and_gradients(const cl::Buffer& params, const cl::Buffer& targets, float beta,
                            const cl::Buffer& grads);
    // After loss_and_gradients: every glyph's loss into `sums` (glyphs floats).
    void loss_sums(const cl::Buffer& sums);
    // Log scales and means back into their bounds (after each Adam step).
    void project(const cl::Buffer& params);

    const cl::Buffer& output() const { return out_; }
    const cl::Program& program() const { return program_; }
    std::size_t pixels() const { return std::size_t(width_) * height_; }

  private:
    // gaussian_forward's scalars (the contract's NocSplatForward) for mode 0 or 1.
    NocSplatForward forward_scalars(cl_uint mode, float beta) const;

    Runtime* rt_;
    GaussianConfig config_;
    std::uint32_t glyphs_;
    int size_, width_, height_;
    cl_uint tile_, tiles_x_, tiles_, capacity_;
    float lmin_, lmax_;
    cl::Program program_;
    Kernel prepare_, count_, scan_, fill_, forward_, backward_, project_, sum_;
    cl::Buffer geo0_, geo1_, box_, counts_, offsets_, list_, out_, loss_;
};

} // namespace noc
