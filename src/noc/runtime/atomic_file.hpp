#pragma once
// Output that never leaves a half-written file and never loses an existing one. A target is
// reserved before the work that produces it (its folder checked, a temporary created beside
// it), written to the temporary, flushed to disk and renamed into place, and the folder
// flushed. A failure at any point leaves an existing target as it was; temporaries are
// removed when the output is dropped, on SIGINT, SIGTERM, SIGQUIT and SIGHUP once the
// handlers are installed, and left by dead processes they are removed the next time.
#include "noc/export/noc_base_export.h"
#include "noc/runtime/errors.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace noc {

class NOC_BASE_EXPORT PendingOutput {
  public:
    // Checks now that `path` can be written: its folder exists (or is made, with
    // create_folders), the target is not a folder and not the same file as any of `inputs`,
    // and a temporary can be created beside it. Throws ErrorKind::Io naming the path and why.
    explicit PendingOutput(std::string path, const std::vector<std::string>& inputs = {},
                           bool create_folders = false);
    ~PendingOutput();
    PendingOutput(PendingOutput&& other) noexcept;
    PendingOutput& operator=(PendingOutput&&) = delete;
    PendingOutput(const PendingOutput&) = delete;
    PendingOutput& operator=(const PendingOutput&) = delete;

    const std::string& path() const { return path_; }
    // Where writers put the bytes; it keeps the target's extension (image writers pick the
    // format by it).
    const std::string& temporary() const { return temporary_; }
    bool committed() const { return committed_; }

    // Writes `size` bytes into the temporary, then moves it into place. Throws `kind`.
    void commit(const void* data, std::size_t size, ErrorKind kind = ErrorKind::Io);
    // The same when `write` fills the temporary itself.
    void commit_with(const std::function<void(const std::string& temporary)>& write,
                     ErrorKind kind = ErrorKind::Io);

  private:
    void finish(ErrorKind kind);
    std::string path_, temporary_;
    int slot_ = -1; // in the registry of live temporaries
    bool committed_ = false;
};

// Writes bytes to path atomically; throws ErrorKind::Io.
NOC_BASE_EXPORT void write_file_atomically(const std::string& path, const void* data,
                                           std::size_t size);

// Throws ErrorKind::Io unless `folder` exists (or can be made, with create) and a file can be
// created in it: for commands that write many files into a folder.
NOC_BASE_EXPORT void check_output_folder(const std::string& folder, bool create = true);

// A hidden temporary name in the target's folder that keeps its extension:
// "dir/.stem.tmp<pid>-<n>.ext".
NOC_BASE_EXPORT std::string temporary_path_beside(const std::string& path);

// Renames tmp onto path (flushing the folder); on failure removes tmp and throws `kind`.
NOC_BASE_EXPORT void move_into_place(const std::string& tmp, const std::string& path,
                                     ErrorKind kind);

// Removes, in `folder`, the temporaries of noc processes that no longer run.
NOC_BASE_EXPORT void remove_stale_temporaries(const std::string& folder);

// Makes SIGINT, SIGTERM, SIGQUIT and SIGHUP remove every live temporary and then end the
// process as they would have. Call it first thing in main, before any thread is started.
NOC_BASE_EXPORT void install_temporary_cleanup();

} // namespace noc
