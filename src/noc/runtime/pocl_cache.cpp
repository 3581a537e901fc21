#include "noc/runtime/pocl_cache.hpp"

#include "noc/runtime/text_checks.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace noc {

namespace {

// An open file read at offsets; every read past its end reports failure.
struct File {
    int fd = -1;
    std::uint64_t size = 0;
    explicit File(const std::string& path) {
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
        struct stat st {};
        if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode))
            size = static_cast<std::uint64_t>(st.st_size);
    }
    ~File() {
        if (fd >= 0) ::close(fd);
    }
    File(const File&) = delete;
    File& operator=(const File&) = delete;
    bool read(std::uint64_t at, void* dst, std::size_t n) const {
        if (at > size || n > size - at) return false;
        return ::pread(fd, dst, n, static_cast<off_t>(at)) == static_cast<ssize_t>(n);
    }
};

std::uint64_t little(const unsigned char* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i)
        v = (v << 8) | p[i];
    return v;
}

std::string truncated(std::uint64_t need, std::uint64_t size) {
    return "truncated: " + std::to_string(size) + " of at least " + std::to_string(need) + " bytes";
}

// An ELF shared object: the section header table and every loaded segment lie inside the file
// (dlopen maps the segments; a short file faults when they are touched).
std::string elf_damage(const File& f) {
    unsigned char h[64];
    if (!f.read(0, h, sizeof h) || std::memcmp(h,
                                               "\x7f"
                                               "ELF",
                                               4) != 0)
        return "not an ELF file";
    if (h[4] != 2 || h[5] != 1) return {}; // only 64-bit little-endian objects are measured
    const std::uint64_t phoff = little(h + 32, 8), shoff = little(h + 40, 8);
    const std::uint64_t phentsize = little(h + 54, 2), phnum = little(h + 56, 2);
    const std::uint64_t shentsize = little(h + 58, 2), shnum = little(h + 60, 2);
    const std::uint64_t tables = std::max(phoff + phnum * phentsize, shoff + shnum * shentsize);
    if (tables > f.size) return truncated(tables, f.size);
    if (phentsize < 56 || phnum > 256) return "malformed ELF program headers";
    for (std::uint64_t i = 0; i < phnum; ++i) {
        unsigned char ph[56];
        if (!f.read(phoff + i * phentsize, ph, sizeof ph)) return truncated(tables, f.size);
        if (little(ph, 4) != 1) continue; // PT_LOAD only
        const std::uint64_t end = little(ph + 8, 8) + little(ph + 32, 8);
        if (end > f.size) return truncated(end, f.size);
    }
    return {};
}

// LLVM bitcode: the magic, then top-level blocks, each announcing its length in 32-bit words;
// their lengths must add up to the file (a truncated file ends inside its last block).
std::string bitcode_damage(const File& f) {
    unsigned char magic[4];
    if (!f.read(0, magic, 4) || std::memcmp(magic, "BC\xC0\xDE", 4) != 0) return "not LLVM bitcode";
    const std::uint64_t bits = f.size * 8;
    std::uint64_t pos = 32;
    bool ok = true;
    unsigned char buf[16];
    std::uint64_t buf_at = 0, buf_len = 0; // the bytes read last, so a block header is one read
    // `n` bits from `pos`, least significant first (the stream's order).
    auto get = [&](int n) {
        std::uint64_t v = 0;
        for (int i = 0; i < n && ok; ++i, ++pos) {
            const std::uint64_t byte = pos / 8;
            if (byte < buf_at || byte >= buf_at + buf_len) {
                buf_at = byte;
                buf_len = std::min<std::uint64_t>(sizeof buf, f.size - std::min(f.size, byte));
                if (buf_len == 0 || !f.read(buf_at, buf, buf_len)) {
                    ok = false;
                    break;
                }
            }
            v |= std::uint64_t((buf[byte - buf_at] >> (pos % 8)) & 1) << i;
        }
        return v;
    };
    auto vbr = [&](int n) {
        std::uint64_t v = 0;
        for (int shift = 0; ok && shift < 64; shift += n - 1) {
            const std::uint64_t piece = get(n);
            v |= (piece & ((1u << (n - 1)) - 1)) << shift;
            if (!(piece >> (n - 1))) return v;
        }
        ok = false;
        return v;
    };
    int blocks = 0;
    while (pos < bits) {
        if (bits - pos < 32) break; // the writer's word padding
        if (get(2) != 1) return "malformed bitcode: a top-level record outside a block";
        vbr(8); // block id
        vbr(4); // the block's abbreviation width
        pos = (pos + 31) / 32 * 32;
        const std::uint64_t words = get(32);
        if (!ok) return truncated((pos + 7) / 8, f.size);
        pos += words * 32;
        if (pos > bits) return truncated(pos / 8, f.size);
        ++blocks;
    }
    return blocks > 0 ? std::string() : "no bitcode blocks";
}

} // namespace

std::string pocl_cache_folder() {
    if (const char* d = std::getenv("POCL_CACHE_DIR"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
        return (fs::path(x) / "pocl" / "kcache").string();
    if (const char* h = std::getenv("HOME"); h && *h)
        return (fs::path(h) / ".cache" / "pocl" / "kcache").string();
    return {};
}

std::string pocl_cache_file_damage(const std::string& path) {
    // Only what PoCL loads as code (its temporaries and last_accessed stamps are no program).
    const std::string ext = fs::path(path).extension().string();
    if (ext != ".so" && ext != ".bc") return {};
    File f(path);
    if (f.fd < 0) return {}; // gone or unreadable: PoCL builds afresh then
    if (f.size == 0) return "empty";
    return ext == ".so" ? elf_damage(f) : bitcode_damage(f);
}

std::string find_pocl_cache_damage(const std::string& folder, std::size_t max_files) {
    std::error_code ec;
    std::size_t seen = 0;
    // PoCL's layout: <2 letters>/<hash>/program.bc and <hash>/<kernel>/<sizes>/<kernel>.so.
    for (fs::recursive_directory_iterator it(folder, fs::directory_options::none, ec), end;
         !ec && it != end && seen < max_files; it.increment(ec)) {
        if (it.depth() > 4) {
            it.disable_recursion_pending();
            continue;
        }
        if (!it->is_regular_file(ec)) continue;
        ++seen;
        const std::string path = it->path().string();
        const std::string why = pocl_cache_file_damage(path);
        if (!why.empty()) return path + ": " + why;
    }
    return {};
}

std::string guard_pocl_cache() {
    static std::once_flag once;
    static std::string warning;
    std::call_once(once, [] {
        const char* off = std::getenv("POCL_KERNEL_CACHE");
        if (off && std::strcmp(off, "0") == 0) return; // already bypassed
        const std::string folder = pocl_cache_folder();
        std::error_code ec;
        if (folder.empty() || !fs::is_directory(folder, ec)) return;
        const std::string damage = find_pocl_cache_damage(folder);
        if (damage.empty()) return;
        // PoCL reads POCL_KERNEL_CACHE when the first OpenCL call loads it, which is after this.
        ::setenv("POCL_KERNEL_CACHE", "0", 1);
        warning = "noc: warning: PoCL's kernel cache " + printable(folder) +
                  " holds a damaged file (" + printable(damage) +
                  "); building every program afresh, without the cache, this run (remove the "
                  "folder to rebuild it)";
        std::fprintf(stderr, "%s\n", warning.c_str());
        std::fflush(stderr);
    });
    return warning;
}

} // namespace noc
