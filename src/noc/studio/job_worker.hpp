#pragma once
// The studio's one worker for long work (edits): jobs run one at a time, in the order they came,
// on a thread of their own, so a second request queues behind a running edit instead of touching
// its state. A bounded queue; each job's status (progress, result, error) is kept for the page to
// poll, and a job can be cancelled (it stops at its next progress report).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace noc::studio {

// Jobs waiting behind the running one; more are refused.
constexpr std::size_t kMaxQueuedJobs = 4;

struct JobStatus {
    std::uint64_t id = 0;
    std::string kind;           // "edit"
    std::string state = "none"; // queued, running, done, failed, cancelled (none: no such job)
    int iteration = 0, iterations = 0;
    double loss = 0;
    double psnr_before = 0, psnr_after = 0; // done edits
    double seconds = 0;
    std::string error; // failed: one line
};

// Thrown by JobControl::progress when the job was cancelled; the worker marks it so.
struct JobCancelled {};

class JobControl {
  public:
    // Records progress; throws JobCancelled once the job is cancelled.
    void progress(int iteration, int iterations, double loss);
    // The PSNR before the work, known as it starts (shown while it runs).
    void start(double psnr_before);
    void finish(double psnr_before, double psnr_after, double seconds);

  private:
    friend class JobWorker;
    JobControl(class JobWorker& worker, std::uint64_t id) : worker_(&worker), id_(id) {}
    JobWorker* worker_;
    std::uint64_t id_;
};

class JobWorker {
  public:
    using Job = std::function<void(JobControl&)>;
    JobWorker();
    ~JobWorker(); // cancels the running job, drops queued ones, joins the thread
    JobWorker(const JobWorker&) = delete;
    JobWorker& operator=(const JobWorker&) = delete;

    // Queues `job`; its id. Throws noc::Error (InvalidArgument) when kMaxQueuedJobs wait.
    std::uint64_t submit(const std::string& kind, Job job);
    // The job's status (state "none" for an id never given or long forgotten); id 0: the latest.
    JobStatus status(std::uint64_t id = 0) const;
    // Cancels a queued or running job (id 0: the latest); false when it has ended.
    bool cancel(std::uint64_t id = 0);
    // Blocks until no job is queued or running (tests).
    void wait_idle();

  private:
    friend class JobControl;
    void run();
    struct Entry {
        std::uint64_t id;
        Job job;
    };
    mutable std::mutex mu_;
    std::condition_variable wake_, idle_;
    std::deque<Entry> queue_;
    std::map<std::uint64_t, JobStatus> status_; // the last few jobs
    std::map<std::uint64_t, bool> cancel_;
    std::uint64_t next_id_ = 1, running_ = 0;
    bool stop_ = false;
    std::thread thread_;
};

} // namespace noc::studio
