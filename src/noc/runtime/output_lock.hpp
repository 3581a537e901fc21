#pragma once
// One writer per output at a time. An OutputLock holds an advisory lock (flock) on a hidden file
// beside the output, "dir/.name.noclock", for as long as the job that will write the output runs;
// a second noc process asking for the same output is refused at once with one clear error, before
// any work, instead of the two interleaving their scratch files. The lock dies with its process
// (a killed job leaves at most an unlocked, empty file, taken over by the next job); the file is
// removed when the lock is released.
#include "noc/export/noc_base_export.h"

#include <string>

namespace noc {

class NOC_BASE_EXPORT OutputLock {
  public:
    // Takes the lock for `output`; throws ErrorKind::Io naming the output when another process
    // holds it or the lock file cannot be made.
    explicit OutputLock(const std::string& output);
    ~OutputLock();
    OutputLock(OutputLock&& other) noexcept;
    OutputLock& operator=(OutputLock&&) = delete;
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    // Gives the lock up now (the output is written); the destructor then does nothing.
    void release();

    // The lock file's path: "dir/.name.noclock".
    static std::string path_for(const std::string& output);

  private:
    std::string path_;
    int fd_ = -1;
    int slot_ = -1; // in the signal cleanup's registry
};

} // namespace noc
