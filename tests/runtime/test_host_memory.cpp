// map_large_host_blocks: a large block freed no longer moves glibc's mmap threshold, so the next
// group's buffers are mapped (and returned when freed) instead of taken from the heap.
#include "noc/runtime/host_memory.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NOC_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define NOC_TEST_ASAN 1
#endif

TEST_CASE("large host blocks are mapped after a larger one is freed", "[runtime][memory]") {
#if defined(__GLIBC__) && !defined(NOC_TEST_ASAN)
    noc::map_large_host_blocks();
    // Freeing a mapped 16 MiB block would raise glibc's dynamic threshold to 16 MiB.
    void* big = std::malloc(16u << 20);
    REQUIRE(big != nullptr);
    static_cast<volatile char*>(big)[0] = 1;
    std::free(big);
    const std::size_t before = mallinfo2().hblks;
    void* block = std::malloc(2u << 20);
    REQUIRE(block != nullptr);
    const std::size_t during = mallinfo2().hblks;
    std::free(block);
    CHECK(during == before + 1); // mapped, not carved from the heap
    CHECK(mallinfo2().hblks == before);
#else
    noc::map_large_host_blocks(); // a no-op here: nothing to observe
    SUCCEED("glibc's allocator is not in use");
#endif
}
