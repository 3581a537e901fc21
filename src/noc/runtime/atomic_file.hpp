#pragma once
// Output that never leaves a half-written file and never loses an existing one. A target is
// reserved before the work that produces it (its folder checked, a temporary created beside
// it), written to the temporary, flushed to disk and renamed into place, and the folder
// flushed. A failure at any point leaves an existing target as it was; temporaries are
// removed when the output is dropped, on SIGINT, SIGTERM, SIGQUIT and SIGHUP once the
// handlers are installed, and left by dead processes they are removed the next time
// (runtime/temporary_file). While reserved, the output is locked (runtime/output_lock): a second
// process reserving the same path is refused.
#include "noc/export/noc_base_export.h"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/output_lock.hpp"
#include "noc/runtime/temporary_file.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace noc {

class NOC_BASE_EXPORT PendingOutput {
  public:
    // Checks now that `path` can be written: its folder exists (or is made, with
    // create_folders), the target is not a folder and not the same file as any of `inputs`,
    // no other process holds it, and a temporary can be created beside it. Throws
    // ErrorKind::Io naming the path and why.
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
    const std::string& temporary() const { return temporary_.path(); }
    bool committed() const { return committed_; }

    // Writes `size` bytes into the temporary, then moves it into place. Throws `kind`.
    void commit(const void* data, std::size_t size, ErrorKind kind = ErrorKind::Io);
    // The same when `write` fills the temporary itself.
    void commit_with(const std::function<void(const std::string& temporary)>& write,
                     ErrorKind kind = ErrorKind::Io);

  private:
    std::string path_;
    OutputLock lock_;
    TemporaryFile temporary_;
    bool committed_ = false;
};

// Writes bytes to path atomically; throws ErrorKind::Io.
NOC_BASE_EXPORT void write_file_atomically(const std::string& path, const void* data,
                                           std::size_t size);

// Throws ErrorKind::Io unless `folder` exists (or can be made, with create) and a file can be
// created in it: for commands that write many files into a folder.
NOC_BASE_EXPORT void check_output_folder(const std::string& folder, bool create = true);

} // namespace noc
