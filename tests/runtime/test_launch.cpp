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
// A work-item per (x, y) of a w x h extent, the global size rounded up: counts its visits.
__kernel void noc_test_launch_shape(__global uint* out, uint w, uint h) {
    uint x = get_global_id(0), y = get_global_id(1);
    if (x >= w || y >= h) return;
    out[y * w + x] += 1u;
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

TEST_CASE("the launch table sizes every work-group: the CPU row keeps PoCL's shapes",
          "[runtime][launch]") {
    DeviceInfo cpu;
    cpu.is_cpu = true;
    const LaunchParams& c = launch_params(cpu);
    // Today's sizes on PoCL, so its results and speed stay what they were; 0 is "the device
    // chooses" (cl::NullRange), what these kernels were given before the table held them.
    CHECK(c.row_local == 0);
    CHECK(c.alpha_local_x == 0);
    CHECK(c.alpha_local_y == 0);
    CHECK(c.grad_pixel_local_x == 8);
    CHECK(c.grad_pixel_local_y == 8);
    CHECK(c.grad_scatter_local == 16);
    CHECK(c.grad_reduce_local == 64);
    CHECK(c.splat_local == 64);
    CHECK(c.splat_tile_local == 16);
    CHECK(c.splat_glyph_local == 1);
    CHECK(c.splat_pixel_local_x == 8);
    CHECK(c.splat_pixel_local_y == 8);
    CHECK(c.tile_mlp_local == c.bfi_local); // the fine-tuner's and NeRF's tiles as the BFI's
    CHECK(c.adam_local == 64);
    CHECK(c.mask_local == 64);
    DeviceInfo lanes = cpu;
    lanes.name = "llvmpipe (LLVM 15.0.6, 256 bits)";
    CHECK(launch_params(lanes).alpha_local_x == 0); // llvmpipe: a CPU in these shapes too
    CHECK(launch_params(lanes).splat_pixel_local_x == 8);

    for (const char* vendor :
         {"NVIDIA Corporation", "Advanced Micro Devices, Inc.", "Intel(R) Corporation", "Apple"}) {
        INFO(vendor);
        const LaunchParams& g = launch_params(gpu(vendor));
        // Every size explicit on a GPU (no driver's choice), 64 to 256 work-items a group
        // where the CPU row has one, never fewer than the CPU's.
        for (std::size_t n : {g.row_local, g.grad_scatter_local, g.grad_reduce_local, g.splat_local,
                              g.splat_tile_local, g.splat_glyph_local, g.tile_mlp_local,
                              g.adam_local, g.mask_local}) {
            CHECK(n >= 64);
            CHECK(n <= 256);
        }
        for (std::size_t n :
             {g.alpha_local_x * g.alpha_local_y, g.grad_pixel_local_x * g.grad_pixel_local_y,
              g.splat_pixel_local_x * g.splat_pixel_local_y}) {
            CHECK(n >= 64);
            CHECK(n <= 256);
        }
        CHECK(g.alpha_local_x >= 16);
        CHECK(g.grad_pixel_local_x * g.grad_pixel_local_y >=
              c.grad_pixel_local_x * c.grad_pixel_local_y);
        CHECK(g.splat_pixel_local_x * g.splat_pixel_local_y >=
              c.splat_pixel_local_x * c.splat_pixel_local_y);
        CHECK(g.tile_mlp_local == g.bfi_local);
    }
}

TEST_CASE("a launch shape rounds the extent up to the table's work-groups, fitted to the kernel",
          "[runtime][launch]") {
    Runtime& rt = test::runtime();
    Kernel k(rt, args_program(), "noc_test_launch_shape");
    const std::size_t most = k.max_work_group();
    REQUIRE(most >= 1);

    LaunchShape s = k.shape(cl::NDRange(100), cl::NDRange(1));
    CHECK(s.global.get()[0] == 100);
    CHECK(s.local.get()[0] == 1);
    s = k.shape(cl::NDRange(37, 5), cl::NDRange(8, 4));
    REQUIRE(s.local.dimensions() == 2);
    if (most >= 32) {
        CHECK(s.global.get()[0] == 40);
        CHECK(s.global.get()[1] == 8);
        CHECK(s.local.get()[0] == 8);
        CHECK(s.local.get()[1] == 4);
    }
    // A 0 in the table leaves the group to the device and the extent exact.
    s = k.shape(cl::NDRange(37, 5), cl::NDRange(0, 4));
    CHECK(s.local.dimensions() == 0);
    CHECK(s.global.get()[0] == 37);
    CHECK(s.global.get()[1] == 5);
    // A group larger than the kernel can launch is halved, its largest side first, to fit.
    s = k.shape(cl::NDRange(1000, 3, 2), cl::NDRange(most * 4, 2, 1));
    REQUIRE(s.local.dimensions() == 3);
    CHECK(s.local.get()[0] * s.local.get()[1] * s.local.get()[2] <= most);
    CHECK(s.local.get()[0] * s.local.get()[1] * s.local.get()[2] * 2 >
          most); // no smaller than it must be
    for (int d = 0; d < 3; ++d) {
        CHECK(s.global.get()[d] % s.local.get()[d] == 0);
        CHECK(s.global.get()[d] >= (d == 0 ? 1000u : d == 1 ? 3u : 2u));
    }
    CHECK_THROWS_AS(k.shape(cl::NDRange(8, 8), cl::NDRange(8)), Error);

    // Launched: every work-item of the extent runs exactly once, whatever the group.
    const cl_uint w = 37, h = 5;
    for (const cl::NDRange& local :
         {cl::NDRange(8, 4), cl::NDRange(0, 0), cl::NDRange(most * 2, 1), cl::NDRange(3, 3)}) {
        cl::Buffer out = upload(rt, std::vector<cl_uint>(w * h, 0), "shape out");
        const LaunchShape sh = k.shape(cl::NDRange(w, h), local);
        k.launch(sh.global, sh.local, out, w, h).wait();
        CHECK(download<cl_uint>(rt, out, w * h, "shape out") == std::vector<cl_uint>(w * h, 1));
    }
}
