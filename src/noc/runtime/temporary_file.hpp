#pragma once
// The one way noc makes a file it will rename or throw away (docs/design.md, "Temporaries and
// output locks"). A temporary is created with O_EXCL | O_NOFOLLOW | O_CLOEXEC under a name no
// other process can pick (this boot's id, the pid and a counter), so a second noc process, a
// planted file or a symlink can never be opened in its place. Its owner holds an advisory lock on
// it for its whole life; that lock, not a pid, is what proves a leftover dead, so a sweep never
// removes a live temporary of another pid namespace (a container) or a file of another form, and
// never sweeps a folder on a network file system (another host's temporaries live there). Live
// temporaries are registered for removal on SIGINT, SIGTERM, SIGQUIT and SIGHUP.
#include "noc/export/noc_base_export.h"
#include "noc/runtime/errors.hpp"

#include <string>

namespace noc {

class NOC_BASE_EXPORT TemporaryFile {
  public:
    // Creates a new temporary beside `target` (temporary_path_beside), locked and registered.
    // Throws ErrorKind::Io naming `target` when it cannot.
    explicit TemporaryFile(const std::string& target);
    ~TemporaryFile(); // removes the file unless it was moved into place
    TemporaryFile(TemporaryFile&& other) noexcept;
    TemporaryFile& operator=(TemporaryFile&&) = delete;
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    const std::string& path() const { return path_; }
    // The descriptor it was created with (open for reading and writing); owned by this object.
    int fd() const { return fd_; }
    // Flushes the file to disk, checks that its name still leads to the file created (a writer
    // that opened the name cannot have been sent elsewhere), renames it onto `target` and flushes
    // the folder. Throws `kind` naming `target`; the temporary is removed on failure.
    void move_onto(const std::string& target, ErrorKind kind);

  private:
    std::string path_;
    int fd_ = -1;
    int slot_ = -1; // in the registry of live temporaries
    bool moved_ = false;
};

// A scratch file beside `target` that has no name at all once this returns (created exclusively,
// then unlinked): nothing can redirect it, no other process can open it, and it vanishes when the
// descriptor is closed, whatever ends the process (SIGKILL too). Returns the descriptor
// (O_RDWR | O_CLOEXEC); throws ErrorKind::Io naming `target` and `what` when it cannot.
NOC_BASE_EXPORT int open_scratch_file_beside(const std::string& target, const std::string& what);

// A hidden temporary name in the target's folder that keeps its extension:
// "dir/.stem.<boot>-<pid>-<n>.noctmp.ext", <boot> the first 8 hex digits of this boot's id.
NOC_BASE_EXPORT std::string temporary_path_beside(const std::string& path);

// Removes, in `folder`, the temporaries of this machine's noc processes that are provably dead:
// names of exactly the form above with this boot's id, whose owner's lock can be taken, and at
// least a few seconds old. Folders on network file systems are left alone.
NOC_BASE_EXPORT void remove_stale_temporaries(const std::string& folder);

// Makes SIGINT, SIGTERM, SIGQUIT and SIGHUP remove every live temporary (and output lock) and
// then end the process as they would have. Call it first thing in main, before any thread.
NOC_BASE_EXPORT void install_temporary_cleanup();

namespace detail {
// The folder a file path lies in ("." for a bare name): where its temporaries are made, swept
// and synced. One definition for temporary_file and atomic_file, so both agree on the folder.
NOC_BASE_EXPORT std::string folder_of(const std::string& path);
// The registry the signal cleanup walks: a path to unlink, or -1 when full.
int register_for_cleanup(const std::string& path);
void unregister_for_cleanup(int slot);
// True when `folder` lies on a file system other hosts may share (NFS, SMB, Ceph, Lustre, ...).
NOC_BASE_EXPORT bool on_network_file_system(const std::string& folder);
} // namespace detail

} // namespace noc
