// The texture pool allocates what is asked for, page by page.
#include "support/test_helpers.hpp"

#include "noc/inference/texture_pool.hpp"

#include <catch2/catch.hpp>

using namespace noc;

TEST_CASE("pool pages are as large as the slots asked for", "[pool]") {
    Runtime& rt = test::runtime();
    for (PoolBackend backend : {PoolBackend::Buffer, PoolBackend::Image}) {
        if (backend == PoolBackend::Image && test::lacks(test::Need::Images, "the image pool"))
            continue;
        INFO(pool_backend_name(backend));
        // One 1024² texture takes 4 MiB, not a page of 2048 slots (8 GiB).
        TexturePool big(rt, 1024, backend);
        CHECK(big.bytes() == 0);
        std::vector<PoolSlot> one = big.allocate(1);
        CHECK(big.pages() == 1);
        CHECK(big.page_slots(0) == 1);
        CHECK(big.bytes() == std::size_t(1024) * 1024 * 4);
        // Later requests fill new pages of their own size; slots stay distinct.
        TexturePool pool(rt, 16, backend, 4);
        std::vector<PoolSlot> a = pool.allocate(3), b = pool.allocate(6);
        CHECK(pool.pages() == 3); // 3, then 4 + 2
        CHECK(pool.page_slots(0) == 3);
        CHECK(pool.page_slots(1) == 4);
        CHECK(pool.page_slots(2) == 2);
        CHECK((b[0].page == 1 && b[0].slot == 0));
        CHECK((b[5].page == 2 && b[5].slot == 1));
        // Every slot keeps its own texture.
        std::vector<PoolSlot> all = a;
        all.insert(all.end(), b.begin(), b.end());
        for (std::size_t i = 0; i < all.size(); ++i)
            pool.write(all[i], std::vector<float>(16 * 16, float(i)));
        std::vector<float> back = pool.read(all);
        for (std::size_t i = 0; i < all.size(); ++i)
            CHECK(back[i * 256 + 17] == float(i));
    }
}
