#include "noc/runtime/runtime_cl.hpp"

#include "noc/runtime/cl_error.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/loop_limit.hpp"
#include "noc/runtime/pocl_cache.hpp"
#include "noc/runtime/text_checks.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <utility>

namespace noc {

namespace {
std::string trim_log(std::string s) {
    while (!s.empty() && (s.back() == '\0' || std::isspace(static_cast<unsigned char>(s.back()))))
        s.pop_back();
    return s;
}

// Whether builds on this device go through PoCL's kernel cache (a cached program can be damaged
// in ways the start-up check, runtime/pocl_cache, does not see).
bool through_pocl_cache(const DeviceInfo& info) {
    const char* off = std::getenv("POCL_KERNEL_CACHE");
    return info.platform.find("Portable Computing Language") != std::string::npos &&
           !(off && std::strcmp(off, "0") == 0);
}

// The same program under another cache key: PoCL keys its cache by the preprocessed source
// (comments do not count) and the build options, so an unused define compiles it afresh
// instead of loading the damaged entry.
std::string past_the_cache(const std::string& options) {
    return options + (options.empty() ? "" : " ") + "-DNOC_BUILT_PAST_A_DAMAGED_CACHE";
}

std::string cache_note(const std::string& label) {
    return "OpenCL program " + label + " from PoCL's kernel cache " +
           printable(pocl_cache_folder()) + " was damaged";
}
} // namespace

struct detail::RuntimeState {
    DeviceInfo info;
    cl::Device device;
    cl::Context context;
    cl::CommandQueue queue;
    mutable std::mutex mutex;
    std::map<std::string, cl::Program> programs;
    std::size_t built = 0;
    bool record = false;
    std::vector<std::pair<std::string, cl::Event>> launches;
    std::optional<std::uint64_t> loop_limit; // loop_iteration_limit, once probed
};

Runtime::Runtime(const std::string& device_spec)
    : state_(std::make_shared<detail::RuntimeState>()) {
    state_->device = detail::open_device(device_spec, state_->info);
    try {
        state_->context = cl::Context(state_->device);
        state_->queue =
            cl::CommandQueue(state_->context, state_->device, CL_QUEUE_PROFILING_ENABLE);
    } catch (const cl::Error& err) {
        rethrow_cl(err, "creating a context and queue on " + state_->info.name);
    }
}

const DeviceInfo& Runtime::info() const {
    return state_->info;
}
const cl::Device& cl_device(const Runtime& runtime) {
    return runtime.state().device;
}
const cl::Context& cl_context(const Runtime& runtime) {
    return runtime.state().context;
}
cl::CommandQueue& cl_queue(const Runtime& runtime) {
    return runtime.state().queue;
}

std::uint64_t loop_iteration_limit(Runtime& runtime) {
    detail::RuntimeState& state = runtime.state();
    {
        std::lock_guard<std::mutex> lock(state.mutex);
        if (state.loop_limit) return *state.loop_limit;
    }
    std::uint64_t limit = detail::probe_loop_limit(runtime); // builds and launches: not locked
    std::lock_guard<std::mutex> lock(state.mutex);
    state.loop_limit = limit;
    return limit;
}

std::size_t Runtime::programs_built() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->built;
}

cl::Program build_program(Runtime& runtime, const std::vector<std::string>& sources,
                          const std::string& options, const std::vector<KernelSource>& extra) {
    KernelSourceSet lib = library_kernel_sources();
    std::string names;
    std::string text = "// ---- kernel_contract.h\n";
    text += lib.find("kernel_contract.h");
    auto add = [&](const std::string& name, const char* body) {
        names += (names.empty() ? "" : "+") + name;
        text += "\n// ---- " + name + "\n";
        text += body;
    };
    for (const std::string& s : sources)
        add(s, lib.find(s));
    for (const KernelSource& s : extra)
        add(s.name, s.text);
    return build_program_from_source(runtime, names, text, options);
}

cl::Program build_program_from_source(Runtime& runtime, const std::string& label,
                                      const std::string& text, const std::string& options_in) {
    detail::RuntimeState& state = runtime.state();
    // NOC_CL_BUILD_OPTIONS adds to every build (e.g. -cl-fast-relaxed-math, or a define while
    // debugging a kernel); it is part of the cache key like the rest.
    std::string options = options_in;
    if (const char* extra = std::getenv("NOC_CL_BUILD_OPTIONS"))
        options += std::string(options.empty() ? "" : " ") + extra;
    std::string key = text + "\n|" + options;
    std::lock_guard<std::mutex> lock(state.mutex);
    auto it = state.programs.find(key);
    if (it != state.programs.end()) return it->second;
    auto compile = [&](const std::string& build_options) {
        cl::Program prog;
        try {
            prog = cl::Program(state.context, text);
        } catch (const cl::Error& e) {
            rethrow_cl(e, "creating program " + label);
        }
        try {
            prog.build({state.device}, build_options.c_str());
        } catch (const cl::Error& e) {
            std::string log;
            try {
                log = prog.getBuildInfo<CL_PROGRAM_BUILD_LOG>(state.device);
            } catch (const cl::Error&) {
                log = "(no build log available)";
            }
            throw Error(ErrorKind::KernelBuild,
                        "building OpenCL program " + label + " for " + state.info.name +
                            " failed with " + cl_error_name(e.err()) + " (options: '" +
                            build_options + "'); build log:\n" + trim_log(log));
        }
        return prog;
    };
    // A program with kernels in its source that builds to none came from a damaged binary.
    auto lacks_kernels = [&](const cl::Program& prog) {
        std::size_t n = 0; // a size_t, not a cl_uint, for this query
        if (clGetProgramInfo(prog(), CL_PROGRAM_NUM_KERNELS, sizeof n, &n, nullptr) != CL_SUCCESS)
            return false; // not answered: nothing known against the program
        return n == 0 && (text.find("__kernel") != std::string::npos ||
                          text.find("kernel void") != std::string::npos);
    };
    cl::Program prog;
    if (!through_pocl_cache(state.info)) {
        prog = compile(options);
    } else {
        // Through PoCL's cache: one retry under another key when the build fails or holds no
        // kernels. A genuine compile error fails again and is reported as it was.
        bool retried = false;
        try {
            prog = compile(options);
        } catch (const Error& first) {
            try {
                prog = compile(past_the_cache(options));
            } catch (const Error&) {
                throw first; // the source itself does not build: its own log
            }
            retried = true;
        }
        if (!retried && lacks_kernels(prog)) {
            prog = compile(past_the_cache(options));
            retried = true;
            if (lacks_kernels(prog))
                throw Error(ErrorKind::KernelBuild,
                            cache_note(label) + ": it holds none of its kernels, also when built "
                                                "again past the cache; remove the folder");
        }
        if (retried) {
            std::fprintf(stderr,
                         "noc: warning: %s; built it again past the damaged entry (remove the "
                         "folder to rebuild it)\n",
                         cache_note(label).c_str());
            std::fflush(stderr);
        }
    }
    ++state.built;
    state.programs.emplace(key, prog);
    return prog;
}

void Runtime::record_launch_times(bool on) {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->record = on;
}

bool Runtime::recording_launch_times() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->record;
}

void record_launch(Runtime& runtime, const std::string& kernel, const cl::Event& event) {
    detail::RuntimeState& state = runtime.state();
    std::lock_guard<std::mutex> lock(state.mutex);
    if (state.record) state.launches.emplace_back(kernel, event);
}

void Runtime::clear_launch_times() {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->launches.clear();
}

std::map<std::string, LaunchTime> Runtime::launch_times() const {
    std::vector<std::pair<std::string, cl::Event>> launches;
    {
        std::lock_guard<std::mutex> lock(state_->mutex);
        launches = state_->launches;
    }
    std::map<std::string, LaunchTime> out;
    for (const auto& l : launches) {
        LaunchTime& t = out[l.first];
        t.launches += 1;
        t.seconds += event_seconds(l.second);
    }
    return out;
}

} // namespace noc
