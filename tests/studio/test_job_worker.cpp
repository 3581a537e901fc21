// noc studio's job worker: one job at a time in order, a bounded queue, cancel of a queued or
// running job, a failure's message kept (src/noc/studio/job_worker.hpp).
#include "noc/studio/job_worker.hpp"

#include "noc/runtime/errors.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace noc::studio;

TEST_CASE("job worker: jobs run one at a time, in the order they came", "[studio]") {
    JobWorker w;
    std::mutex mu;
    std::vector<int> order;
    std::atomic<int> running{0}, most{0};
    for (int i = 0; i < 4; ++i)
        w.submit("t", [&, i](JobControl& c) {
            const int now = ++running;
            most = std::max(most.load(), now);
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            c.progress(1, 1, double(i));
            std::lock_guard<std::mutex> lock(mu);
            order.push_back(i);
            --running;
        });
    w.wait_idle();
    CHECK(order == std::vector<int>{0, 1, 2, 3});
    CHECK(most == 1);
    CHECK(w.status().state == "done");
    CHECK(w.status().loss == 3.0);
}

TEST_CASE("job worker: a full queue refuses, a queued job cancels, a running one stops",
          "[studio]") {
    JobWorker w;
    std::atomic<bool> started{false}, release{false};
    const std::uint64_t first = w.submit("t", [&](JobControl& c) {
        started = true;
        for (int i = 0; !release; ++i) {
            c.progress(i, 1000, 0); // throws once cancelled
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    });
    while (!started)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::vector<std::uint64_t> queued;
    for (std::size_t i = 0; i < kMaxQueuedJobs; ++i)
        queued.push_back(w.submit("t", [](JobControl&) {}));
    CHECK_THROWS_AS(w.submit("t", [](JobControl&) {}), noc::Error);
    CHECK(w.status(queued[0]).state == "queued");
    CHECK(w.cancel(queued[0]));
    CHECK(w.status(queued[0]).state == "cancelled");
    CHECK(w.status(first).state == "running");
    CHECK(w.cancel(first));
    w.wait_idle();
    CHECK(w.status(first).state == "cancelled");
    CHECK(w.status(queued[1]).state == "done");
    CHECK_FALSE(w.cancel(first)); // it has ended
    CHECK(w.status(12345).state == "none");
}

TEST_CASE("job worker: a job that throws is failed with its message", "[studio]") {
    JobWorker w;
    const std::uint64_t id =
        w.submit("t", [](JobControl&) { throw std::runtime_error("the device went away"); });
    w.wait_idle();
    CHECK(w.status(id).state == "failed");
    CHECK(w.status(id).error == "the device went away");
}
