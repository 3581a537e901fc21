// PoCL's kernel cache (runtime/pocl_cache and the build's retry in runtime.cpp): damaged cached
// files are recognised by their own lengths, and a program whose cached binary is damaged is
// built again past the cache instead of losing its kernels.
#include "support/test_helpers.hpp"

#include "noc/runtime/launch.hpp"
#include "noc/runtime/pocl_cache.hpp"
#include "noc/runtime/runtime_cl.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace noc;

namespace {

// A kernel no other test builds, so its cache entry is this test's own.
std::string unique_kernel_name() {
    return "noc_cache_probe_" + std::to_string(::getpid()) + "_" +
           std::to_string(std::random_device{}());
}

// Builds `source` on a fresh runtime and runs its one kernel `name`: the int it stores.
int run_probe(const std::string& name, const std::string& source) {
    Runtime rt(test::runtime().info().name);
    cl::Program prog = build_program_from_source(rt, name + ".cl", source, "");
    cl::Buffer out(noc::cl_context(rt), CL_MEM_READ_WRITE, sizeof(int));
    Kernel k(rt, prog, name);
    k.launch(cl::NDRange(1), cl::NullRange, out);
    int v = 0;
    noc::cl_queue(rt).enqueueReadBuffer(out, CL_TRUE, 0, sizeof v, &v);
    return v;
}

// The cache folder holding the program.bc of kernel `name` (PoCL's bitcode names it).
fs::path entry_of(const std::string& name) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(pocl_cache_folder(), ec), end; !ec && it != end;
         it.increment(ec))
        if (it->path().filename() == "program.bc" &&
            test::file_contents(it->path()).find(name) != std::string::npos)
            return it->path().parent_path();
    return {};
}

bool on_pocl_with_cache() {
    const DeviceInfo& info = test::runtime().info(); // first: it may turn the cache off
    const char* off = std::getenv("POCL_KERNEL_CACHE");
    return info.platform.find("Portable Computing Language") != std::string::npos &&
           !(off && std::string(off) == "0");
}

// Removes a cache entry this test damaged, however the test ends: a damaged file left in the
// suite's shared cache would make every later process build without it.
struct RemovedAtEnd {
    fs::path path;
    ~RemovedAtEnd() {
        std::error_code ec;
        if (!path.empty()) fs::remove_all(path, ec);
    }
};

} // namespace

TEST_CASE("damaged PoCL cache files are told from whole ones by their own lengths",
          "[runtime][pocl-cache]") {
    if (!on_pocl_with_cache()) {
        WARN("skipped on " << test::runtime().info().name << ": no PoCL kernel cache");
        return;
    }
    const std::string name = unique_kernel_name();
    REQUIRE(run_probe(name, "kernel void " + name + "(global int* o) { o[0] = 7; }") == 7);
    const fs::path entry = entry_of(name);
    REQUIRE_FALSE(entry.empty());
    fs::path so;
    for (const auto& f : fs::recursive_directory_iterator(entry))
        if (f.path().extension() == ".so") so = f.path();
    REQUIRE_FALSE(so.empty());
    CHECK(pocl_cache_file_damage((entry / "program.bc").string()).empty());
    CHECK(pocl_cache_file_damage(so.string()).empty());

    // Copies, cut short, in a cache-shaped folder of their own.
    const fs::path dir = fs::temp_directory_path() / ("noc-pocl-cache-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir / "AB" / "CDEF" / "k" / "1-1-1");
    const fs::path bc = dir / "AB" / "CDEF" / "program.bc";
    const fs::path obj = dir / "AB" / "CDEF" / "k" / "1-1-1" / "k.so";
    fs::copy_file(entry / "program.bc", bc);
    fs::copy_file(so, obj);
    std::ofstream(dir / "AB" / "CDEF" / "last_accessed"); // empty, and no program
    CHECK(find_pocl_cache_damage(dir.string()).empty());
    const auto bc_size = fs::file_size(bc), so_size = fs::file_size(obj);
    fs::resize_file(obj, so_size / 2);
    CHECK(pocl_cache_file_damage(obj.string()).find("truncated") == 0);
    CHECK(find_pocl_cache_damage(dir.string()).find(obj.string() + ": truncated") == 0);
    fs::copy_file(so, obj, fs::copy_options::overwrite_existing);
    fs::resize_file(bc, bc_size - 4);
    CHECK(pocl_cache_file_damage(bc.string()).find("truncated") == 0);
    fs::resize_file(bc, 0);
    CHECK(pocl_cache_file_damage(bc.string()) == "empty");
    std::ofstream(bc, std::ios::binary) << "not bitcode at all";
    CHECK(pocl_cache_file_damage(bc.string()) == "not LLVM bitcode");
    std::ofstream(obj, std::ios::binary) << "not an object";
    CHECK(pocl_cache_file_damage(obj.string()) == "not an ELF file");
    fs::remove_all(dir);
}

TEST_CASE("a program whose cached PoCL binary is damaged is built again past the cache",
          "[runtime][pocl-cache]") {
    if (!on_pocl_with_cache()) {
        WARN("skipped on " << test::runtime().info().name << ": no PoCL kernel cache");
        return;
    }
    const std::string name = unique_kernel_name();
    const std::string source = "kernel void " + name + "(global int* o) { o[0] = 11; }";
    REQUIRE(run_probe(name, source) == 11);
    const fs::path entry = entry_of(name);
    REQUIRE_FALSE(entry.empty());
    RemovedAtEnd cleanup{entry};
    // Damaged after this process checked the cache at start-up: PoCL loads it for the next
    // build of the same source, which then holds no kernel.
    fs::resize_file(entry / "program.bc", 0);
    CHECK(run_probe(name, source) == 11);
}

// The ELF reading on an object no cache holds (this test binary, a 64-bit little-endian ELF on
// the machines noc runs on): it needs no PoCL, so it holds even where the start-up check has
// turned the cache off, which would make the test above skip.
TEST_CASE("ELF length fields are read from a whole object and its truncation",
          "[runtime][pocl-cache]") {
    const fs::path dir = fs::temp_directory_path() / ("noc-elf-lengths-" + unique_kernel_name());
    fs::create_directories(dir);
    RemovedAtEnd cleanup{dir};
    const fs::path so = dir / "self.so";
    fs::copy_file("/proc/self/exe", so);
    CHECK(pocl_cache_file_damage(so.string()).empty());
    // The last loaded segment ends near the end of the file: half the file cuts it.
    fs::resize_file(so, fs::file_size(so) / 2);
    CHECK(pocl_cache_file_damage(so.string()).find("truncated") == 0);
}
