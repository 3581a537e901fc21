#include "noc/runtime/loop_limit.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"

namespace noc {

namespace {

// A linear congruential step: a loop of them has no closed form a compiler could put in the
// loop's place, so the probe's loop really runs.
constexpr std::uint32_t lcg(std::uint32_t x) {
    return x * 1664525u + 1013904223u;
}

const char* const probe_source = R"(
__kernel void noc_loop_probe(uint n, __global uint* out) {
    uint x = 1u;
    for (uint i = 0; i < n; ++i)
        x = x * 1664525u + 1013904223u;
    out[0] = x;
}
)";

constexpr std::uint32_t probe_iterations = 1u << 20;

std::uint64_t probe(Runtime& rt) {
    cl::Program prog = build_program_from_source(rt, "loop probe", probe_source);
    cl::Buffer out = device_buffer(rt, 4, "loop probe result", Access::WriteOnly);
    // One work-item by design: the probe counts one work-item's loop iterations.
    Kernel(rt, prog, "noc_loop_probe")
        .launch(cl::NDRange(1), cl::NDRange(1), cl_uint(probe_iterations), out);
    std::uint32_t got = download<std::uint32_t>(rt, out, 1, "loop probe result")[0];
    std::uint32_t x = 1u;
    for (std::uint32_t i = 0; i < probe_iterations; ++i) {
        if (x == got) return i; // the loop stopped after i iterations
        x = lcg(x);
    }
    return 0; // ran to the end (or stopped somewhere the replay cannot tell: no limit found)
}

} // namespace

std::uint64_t detail::probe_loop_limit(Runtime& runtime) {
    return probe(runtime);
}

void require_unlimited_loops(Runtime& runtime, const std::string& kernel) {
    std::uint64_t limit = loop_iteration_limit(runtime);
    if (limit == 0) return;
    const DeviceInfo& d = runtime.info();
    throw Error(ErrorKind::NoDevice,
                kernel + " cannot run on OpenCL device '" + d.name + "' (platform '" + d.platform +
                    "', driver " + d.driver_version +
                    "): the driver ends a work-item's loops after " + std::to_string(limit) +
                    " iterations in all (Mesa llvmpipe's loop limiter) and finishes with wrong "
                    "results, and " +
                    kernel + "'s work-items loop longer; choose another device with NOC_DEVICE");
}

} // namespace noc
