#include "support/test_helpers.hpp"

#include "noc/runtime/cl_error.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace noc;

TEST_CASE("devices are listed and the default is selectable", "[runtime]") {
    std::vector<DeviceInfo> devices = list_devices();
    REQUIRE_FALSE(devices.empty());
    for (std::size_t i = 0; i < devices.size(); ++i) {
        CHECK(devices[i].index == static_cast<int>(i));
        CHECK_FALSE(devices[i].name.empty());
        CHECK(devices[i].compute_units > 0);
        CHECK(devices[i].max_work_group > 0);
    }
    DeviceInfo by_index = select_device("0");
    CHECK(by_index.index == 0);
    // A case-insensitive substring of the device name selects it.
    std::string part = devices[0].name.substr(0, 4);
    for (char& c : part)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    CHECK(select_device(part).index == 0);
}

TEST_CASE("a selection that matches nothing is a clear error", "[runtime][errors]") {
    try {
        select_device("no-such-device-anywhere");
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::NoDevice);
        CHECK(std::string(e.what()).find("no-such-device-anywhere") != std::string::npos);
    }
    CHECK_THROWS_AS(select_device("999"), Error);
}

TEST_CASE("programs are built once per runtime and option string", "[runtime]") {
    Runtime& rt = test::runtime();
    std::size_t before = rt.programs_built();
    build_program(rt, {"render/render_path.cl"}, "-DNOC_CACHE_TEST=1");
    build_program(rt, {"render/render_path.cl"}, "-DNOC_CACHE_TEST=1");
    CHECK(rt.programs_built() == before + 1);
    build_program(rt, {"render/render_path.cl"}, "-DNOC_CACHE_TEST=2");
    CHECK(rt.programs_built() == before + 2);
}

TEST_CASE("a kernel that fails to build reports the device's build log", "[runtime][errors]") {
    Runtime& rt = test::runtime();
    try {
        build_program_from_source(rt, "broken.cl",
                                  "__kernel void k(__global float* x) { x[0] = y; }");
        FAIL("expected a build error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::KernelBuild);
        std::string msg = e.what();
        CHECK(msg.find("broken.cl") != std::string::npos);
        CHECK(msg.find("CL_BUILD_PROGRAM_FAILURE") != std::string::npos);
        CHECK(msg.find("build log") != std::string::npos);
        CHECK(msg.find("y") != std::string::npos);
    }
}

TEST_CASE("unknown embedded sources and OpenCL errors are named", "[runtime][errors]") {
    CHECK_THROWS_WITH(build_program(test::runtime(), {"nope.cl"}), Catch::Contains("nope.cl"));
    CHECK(cl_error_name(-5) == "CL_OUT_OF_RESOURCES");
    CHECK(cl_error_name(-12345) == "CL_ERROR(-12345)");
    try {
        throw_cl_error("clEnqueueNDRangeKernel", -54, "sdf_grid");
    } catch (const Error& e) {
        CHECK(
            std::string(e.what()) ==
            "OpenCL call clEnqueueNDRangeKernel failed with CL_INVALID_WORK_GROUP_SIZE (sdf_grid)");
    }
}
