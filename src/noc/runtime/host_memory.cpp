#include "noc/runtime/host_memory.hpp"

#include <cstdlib> // defines __GLIBC__ on glibc
#include <exception>
#include <mutex>
#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace noc {

void map_large_host_blocks() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
}

std::uint64_t physical_memory_bytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
}

namespace {
std::mutex g_activity_mutex;
std::string g_activity;
std::string g_left_by_exception; // the innermost activity an exception unwound
} // namespace

std::string current_activity() {
    std::lock_guard<std::mutex> guard(g_activity_mutex);
    return g_activity.empty() ? g_left_by_exception : g_activity;
}

Activity::Activity(std::string what) : exceptions_(std::uncaught_exceptions()) {
    std::lock_guard<std::mutex> guard(g_activity_mutex);
    before_ = std::move(g_activity);
    g_activity = std::move(what);
    g_left_by_exception.clear();
}

Activity::~Activity() {
    std::lock_guard<std::mutex> guard(g_activity_mutex);
    if (std::uncaught_exceptions() > exceptions_ && g_left_by_exception.empty())
        g_left_by_exception = g_activity;
    g_activity = std::move(before_);
}

} // namespace noc
