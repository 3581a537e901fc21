// The launch layer: work sizes, buffer transfers, named kernels with their argument errors,
// launch timing, and the per-device launch parameter table.
#include "support/test_helpers.hpp"

#include "noc/runtime/device_memory.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/launch.hpp"
#include "noc/runtime/launch_params.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

using namespace noc;

namespace {

// Distinct kernel names so launch_times() counts only what these tests launch.
const char* kArgsSource = R"CL(
__kernel void noc_test_launch_args(__global int* out, int a, float b, int c) {
    int i = (int)get_global_id(0);
    // Each argument lands in its own decimal place, so a swapped or dropped one shows.
    out[i] = a * 10000 + (int)(b * 100.0f) + c + i * 1000000;
}
__kernel void noc_test_launch_timed(__global float* x) {
    x[get_global_id(0)] += 1.0f;
}
)CL";

cl::Program args_program() {
    return build_program_from_source(test::runtime(), "test_launch.cl", kArgsSource);
}

// Expects `f` to throw noc::Error of kind OpenCL whose message holds every string of `parts`.
template <typename F> void require_opencl_error(F&& f, const std::vector<std::string>& parts) {
    try {
        f();
        FAIL("expected an OpenCL error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::OpenCL);
        std::string msg = e.what();
        INFO(msg);
        for (const std::string& p : parts)
            CHECK(msg.find(p) != std::string::npos);
    }
}

DeviceInfo gpu(const std::string& vendor, const std::string& platform = "Some Platform",
               const std::string& name = "Device") {
    DeviceInfo d;
    d.is_gpu = true;
    d.vendor = vendor;
    d.platform = platform;
    d.name = name;
    return d;
}

} // namespace

TEST_CASE("round_up rounds to the next multiple", "[runtime][launch]") {
    static_assert(round_up(65, 64) == 128, "round_up is usable in constant expressions");
    CHECK(round_up(0, 64) == 0);
    CHECK(round_up(1, 64) == 64);
    CHECK(round_up(63, 64) == 64);
    CHECK(round_up(64, 64) == 64);
    CHECK(round_up(65, 64) == 128);
    CHECK(round_up(10, 3) == 12);
    CHECK(round_up(7, 1) == 7);
}

TEST_CASE("upload and download round trip a vector", "[runtime][launch]") {
    Runtime& rt = test::runtime();
    std::vector<float> host(1000);
    for (std::size_t i = 0; i < host.size(); ++i)
        host[i] = static_cast<float>(i) * 0.5f - 17.25f;
    cl::Buffer b = upload(rt, host, "round-trip floats");
    // Exactly the vector's bytes, no padding.
    CHECK(b.getInfo<CL_MEM_SIZE>() == host.size() * sizeof(float));
    CHECK(download<float>(rt, b, host.size(), "round-trip floats") == host);
    // A window starting at `first` elements.
    std::vector<float> window = download<float>(rt, b, 10, "round-trip window", 5);
    CHECK(window == std::vector<float>(host.begin() + 5, host.begin() + 15));
    CHECK(download<float>(rt, b, 0, "nothing").empty());

    // write_bytes and fill_zero change what a later download sees.
    std::vector<float> patch = {1.0f, 2.0f, 3.0f};
    write_bytes(rt, b, 100 * sizeof(float), patch.size() * sizeof(float), patch.data(), "patch");
    CHECK(download<float>(rt, b, 3, "patch", 100) == patch);
    fill_zero(rt, b, host.size() * sizeof(float), "clear");
    finish(rt, "clear");
    CHECK(download<float>(rt, b, host.size(), "cleared") == std::vector<float>(host.size(), 0.0f));
}

TEST_CASE("an empty vector uploads as a one-element buffer", "[runtime][launch]") {
    // OpenCL forbids zero-sized buffers, so upload() makes room for one element.
    Runtime& rt = test::runtime();
    cl::Buffer ints = upload(rt, std::vector<std::int32_t>{}, "no ints");
    CHECK(ints.getInfo<CL_MEM_SIZE>() == sizeof(std::int32_t));
    cl::Buffer doubles = upload(rt, std::vector<double>{}, "no doubles");
    CHECK(doubles.getInfo<CL_MEM_SIZE>() == sizeof(double));
    CHECK(device_buffer(rt, 0, "zero bytes").getInfo<CL_MEM_SIZE>() == 1);
    CHECK(upload_bytes(rt, nullptr, 0, "zero bytes").getInfo<CL_MEM_SIZE>() == 1);
}

TEST_CASE("a launch sets every argument in order", "[runtime][launch]") {
    Runtime& rt = test::runtime();
    Kernel k(rt, args_program(), "noc_test_launch_args");
    CHECK(static_cast<bool>(k));
    CHECK(k.name() == "noc_test_launch_args");
    CHECK_FALSE(static_cast<bool>(Kernel()));
    const std::size_t n = 4;
    cl::Buffer out = device_buffer(rt, n * sizeof(std::int32_t), "args out");
    k.launch(cl::NDRange(n), cl::NullRange, out, std::int32_t(3), 0.25f, std::int32_t(7)).wait();
    CHECK(download<std::int32_t>(rt, out, n, "args out") ==
          std::vector<std::int32_t>{30032, 1030032, 2030032, 3030032});
    // A second launch with other values replaces them (arguments are set anew every time).
    k.launch(cl::NDRange(n), cl::NDRange(2), out, std::int32_t(-1), 0.5f, std::int32_t(0)).wait();
    CHECK(download<std::int32_t>(rt, out, n, "args out") ==
          std::vector<std::int32_t>{-9950, 990050, 1990050, 2990050});
}

TEST_CASE("a wrong launch argument names the kernel and the argument", "[runtime][launch]") {
    Runtime& rt = test::runtime();
    Kernel k(rt, args_program(), "noc_test_launch_args");
    cl::Buffer out = device_buffer(rt, 4 * sizeof(std::int32_t), "args out");
    // A float where the buffer belongs.
    require_opencl_error(
        [&] {
            k.launch(cl::NDRange(4), cl::NullRange, 1.5f, std::int32_t(1), 1.0f, std::int32_t(1));
        },
        {"argument 0 ", "kernel noc_test_launch_args"});
    // Too small a scalar for the int.
    require_opencl_error(
        [&] {
            k.launch(cl::NDRange(4), cl::NullRange, out, std::int16_t(1), 1.0f, std::int32_t(1));
        },
        {"argument 1 ", "kernel noc_test_launch_args"});
    // A double for the last int: the index counts past the arguments that were accepted.
    require_opencl_error(
        [&] { k.launch(cl::NDRange(4), cl::NullRange, out, std::int32_t(1), 1.0f, 2.0); },
        {"argument 3 ", "kernel noc_test_launch_args"});
}

TEST_CASE("a kernel the program lacks is named", "[runtime][launch]") {
    require_opencl_error(
        [] {
            Kernel k(test::runtime(), args_program(), "noc_no_such_kernel");
            (void)k;
        },
        {"creating kernel noc_no_such_kernel"});
}

TEST_CASE("recorded launch times count each kernel's launches", "[runtime][launch]") {
    Runtime& rt = test::runtime();
    bool was_recording = rt.recording_launch_times();
    Kernel timed(rt, args_program(), "noc_test_launch_timed");
    Kernel args(rt, args_program(), "noc_test_launch_args");
    cl::Buffer x = upload(rt, std::vector<float>(64, 0.0f), "timed x", Access::ReadWrite);
    cl::Buffer out = device_buffer(rt, 64 * sizeof(std::int32_t), "args out");

    // The record is never cleared, so compare against what it held before.
    rt.record_launch_times(false);
    std::map<std::string, LaunchTime> before = rt.launch_times();
    timed.launch(cl::NDRange(64), cl::NullRange, x); // not recorded
    rt.record_launch_times(true);
    CHECK(rt.recording_launch_times());
    for (int i = 0; i < 3; ++i)
        timed.launch(cl::NDRange(64), cl::NullRange, x);
    args.launch(cl::NDRange(64), cl::NullRange, out, std::int32_t(1), 1.0f, std::int32_t(1));
    rt.record_launch_times(false);
    CHECK_FALSE(rt.recording_launch_times());
    timed.launch(cl::NDRange(64), cl::NullRange, x); // not recorded
    std::map<std::string, LaunchTime> after = rt.launch_times();
    rt.record_launch_times(was_recording);

    REQUIRE(after.count("noc_test_launch_timed") == 1);
    REQUIRE(after.count("noc_test_launch_args") == 1);
    const LaunchTime& t = after["noc_test_launch_timed"];
    const LaunchTime& a = after["noc_test_launch_args"];
    CHECK(t.launches == before["noc_test_launch_timed"].launches + 3);
    CHECK(a.launches == before["noc_test_launch_args"].launches + 1);
    CHECK(t.seconds >= before["noc_test_launch_timed"].seconds); // times only add up
    // All five launches ran (recording or not): every element was incremented five times.
    CHECK(download<float>(rt, x, 64, "timed x") == std::vector<float>(64, 5.0f));
}

TEST_CASE("devices are classified by type and vendor", "[runtime][launch]") {
    DeviceInfo cpu;
    cpu.is_cpu = true;
    cpu.vendor = "Intel(R) Corporation"; // an Intel CPU is a CPU, not an Intel GPU
    CHECK(device_class(cpu) == DeviceClass::Cpu);
    DeviceInfo lanes = cpu;
    lanes.vendor = "Mesa";
    lanes.name = "llvmpipe (LLVM 15.0.6, 256 bits)";
    CHECK(device_class(lanes) == DeviceClass::LlvmpipeCpu);
    CHECK(device_class(gpu("NVIDIA Corporation")) == DeviceClass::NvidiaGpu);
    CHECK(device_class(gpu("Advanced Micro Devices, Inc.")) == DeviceClass::AmdGpu);
    CHECK(device_class(gpu("Intel(R) Corporation")) == DeviceClass::IntelGpu);
    CHECK(device_class(gpu("Apple")) == DeviceClass::OtherGpu);
    // The vendor may hide in the platform or device name, in any case.
    CHECK(device_class(gpu("Unknown", "NVIDIA CUDA")) == DeviceClass::NvidiaGpu);
    CHECK(device_class(gpu("Unknown", "Some Platform", "AMD Radeon Pro")) == DeviceClass::AmdGpu);
    CHECK(device_class(gpu("INTEL")) == DeviceClass::IntelGpu);
    // A device claiming both types is treated as a GPU.
    DeviceInfo both = gpu("NVIDIA Corporation");
    both.is_cpu = true;
    CHECK(device_class(both) == DeviceClass::NvidiaGpu);
    DeviceInfo neither;
    neither.vendor = "NVIDIA Corporation"; // an accelerator that is no GPU
    CHECK(device_class(neither) == DeviceClass::Other);

    CHECK(std::string(device_class_name(DeviceClass::Cpu)) == "CPU");
    CHECK(std::string(device_class_name(DeviceClass::LlvmpipeCpu)) == "CPU (Mesa llvmpipe)");
    CHECK(std::string(device_class_name(DeviceClass::NvidiaGpu)) == "NVIDIA GPU");
    CHECK(std::string(device_class_name(DeviceClass::AmdGpu)) == "AMD GPU");
    CHECK(std::string(device_class_name(DeviceClass::IntelGpu)) == "Intel GPU");
    CHECK(std::string(device_class_name(DeviceClass::OtherGpu)) == "GPU");
    CHECK(std::string(device_class_name(DeviceClass::Other)) == "other");
}

TEST_CASE("launch parameters have a CPU row and a GPU row", "[runtime][launch]") {
    DeviceInfo cpu;
    cpu.is_cpu = true;
    const LaunchParams& c = launch_params(cpu);
    CHECK_FALSE(c.pool_images);
    CHECK_FALSE(c.frame_images);
    CHECK(c.shade_spans);
    CHECK_FALSE(c.bfi_stage_local);
    CHECK_FALSE(c.train_work_groups); // PoCL: the tile shape
    DeviceInfo lanes = cpu;
    lanes.name = "llvmpipe (LLVM 15.0.6, 256 bits)";
    CHECK(launch_params(lanes).train_work_groups);
    CHECK(launch_params(lanes).shade_spans); // a CPU everywhere else

    for (const char* vendor :
         {"NVIDIA Corporation", "Advanced Micro Devices, Inc.", "Intel(R) Corporation", "Apple"}) {
        INFO(vendor);
        const LaunchParams& g = launch_params(gpu(vendor));
        CHECK(g.pool_images);
        CHECK(g.frame_images);
        CHECK_FALSE(g.shade_spans);
        CHECK(g.bfi_stage_local);
        CHECK(g.bfi_local >= c.bfi_local);
        CHECK(g.train_work_groups);
    }
    // Neither CPU nor GPU falls back to the CPU's shapes (buffers, no staging).
    const LaunchParams& other = launch_params(DeviceInfo{});
    CHECK_FALSE(other.pool_images);
    CHECK(other.shade_spans);

    // The runtime's own device gets its class's row (PoCL: the CPU row).
    const DeviceInfo& own = test::runtime().info();
    if (own.is_cpu && !own.is_gpu && own.name.find("llvmpipe") == std::string::npos) {
        CHECK(device_class(own) == DeviceClass::Cpu);
        CHECK_FALSE(launch_params(own).pool_images);
        CHECK(launch_params(own).shade_spans);
    }
}
