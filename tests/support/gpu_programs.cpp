// gpu_programs OUT_DIR: writes each OpenCL program noc builds, as build_program assembles it
// (runtime.cpp: kernel_contract.h, then each source after a "// ---- name" line), to
// OUT_DIR/<label>.cl with its build options in OUT_DIR/<label>.options, for offline compiles
// (tools/noc-gpu-isa). The sources and options are those of the *_program functions and
// constructors of src/noc/*/ with the default and the large model configuration; the styled
// rasterizer (generated per scene) and the tests' own programs are left out. Keep this list in
// step with those build_program calls.
#include "noc/baseline/gaussian_config.hpp"
#include "noc/baseline/nerf_config.hpp"
#include "noc/baseline/nerf_train_launch.hpp"
#include "noc/model/model_config.hpp"
#include "noc/model/model_program.hpp"
#include "noc/pipeline/bake.hpp"
#include "noc/runtime/kernel_sources.hpp"

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Program {
    std::string label;
    std::vector<std::string> sources;
    std::string options;
};

std::vector<Program> programs() {
    using noc::ModelConfig;
    std::vector<Program> p;
    const std::vector<std::string> train = noc::training_sources(),
                                   feedback = noc::feedback_sources();
    const std::vector<std::pair<std::string, ModelConfig>> models = {{"default", ModelConfig{}},
                                                                     {"large", noc::large_model()}};
    for (const auto& [name, config] : models) {
        const std::string d = noc::model_build_options(config);
        p.push_back({"training-" + name, train, d});
        p.push_back({"feedback-" + name, feedback, d});
        for (const char* pool : {"0", "1"})
            p.push_back(
                {"bfi-" + name + "-pool" + pool,
                 {"model/vector_sum.cl", "model/model.cl", "inference/batch_fused_inference.cl"},
                 d + " -DNOC_POOL_IMAGE=" + pool + " -DNOC_STAGE_LOCAL=0"});
        p.push_back(
            {"bfi-" + name + "-local",
             {"model/vector_sum.cl", "model/model.cl", "inference/batch_fused_inference.cl"},
             d + " -DNOC_POOL_IMAGE=0 -DNOC_STAGE_LOCAL=1"});
    }
    p.push_back({"sdf", {"sdf/sdf.cl"}, ""});
    p.push_back({"render-path", {"render/render_path.cl"}, ""});
    p.push_back({"render-backward", {"render/render_path.cl", "render/render_backward.cl"}, ""});
    p.push_back(
        {"feedback-losses", {"model/smooth_l1.cl", "model/adam.cl", "feedback/feedback.cl"}, ""});
    for (const char* pool : {"0", "1"})
        for (const char* frame : {"0", "1"}) {
            const std::string o =
                std::string("-DNOC_POOL_IMAGE=") + pool + " -DNOC_FRAME_IMAGE=" + frame;
            const std::string v = std::string("-pool") + pool + "-frame" + frame;
            p.push_back({"rasterizer" + v, {"render/render_path.cl", "render/rasterizer.cl"}, o});
            p.push_back({"rasterizer-effects" + v,
                         {"render/render_path.cl", "render/rasterizer.cl"},
                         o + " -DNOC_EFFECTS=1"});
            p.push_back({"rasterizer-backward" + v,
                         {"model/smooth_l1.cl", "render/render_path.cl", "render/rasterizer.cl",
                          "render/rasterizer_backward.cl"},
                         o});
        }
    const std::string g = noc::GaussianConfig{}.to_defines();
    p.push_back(
        {"gaussian", {"model/smooth_l1.cl", "model/adam.cl", "baseline/gaussian_splat.cl"}, g});
    p.push_back({"gaussian-scene",
                 {"model/smooth_l1.cl", "baseline/gaussian_splat.cl", "baseline/gaussian_scene.cl"},
                 g});
    const std::string n = noc::NerfConfig{}.to_defines();
    p.push_back({"nerf-training", noc::nerf_training_sources(), n});
    p.push_back({"nerf-render",
                 {"model/vector_sum.cl", "render/render_path.cl", "baseline/nerf.cl",
                  "baseline/nerf_render.cl"},
                 n});
    p.push_back({"nerf-scene",
                 {"model/vector_sum.cl", "render/render_path.cl", "baseline/nerf.cl",
                  "baseline/nerf_scene.cl"},
                 n});
    return p;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: gpu_programs OUT_DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    const noc::KernelSourceSet lib = noc::library_kernel_sources();
    for (const Program& p : programs()) {
        std::string text = "// ---- kernel_contract.h\n";
        text += lib.find("kernel_contract.h");
        for (const std::string& s : p.sources)
            text += "\n// ---- " + s + "\n" + lib.find(s);
        std::ofstream(dir + "/" + p.label + ".cl") << text;
        std::ofstream(dir + "/" + p.label + ".options") << p.options << "\n";
        std::cout << p.label << "\n";
    }
    return 0;
}
