#include "noc/studio/job_worker.hpp"

#include "noc/runtime/errors.hpp"

#include <chrono>
#include <exception>

namespace noc::studio {

namespace {
constexpr std::size_t kKeptStatuses = 16;
}

void JobControl::progress(int iteration, int iterations, double loss) {
    std::lock_guard<std::mutex> lock(worker_->mu_);
    JobStatus& s = worker_->status_[id_];
    s.iteration = iteration;
    s.iterations = iterations;
    s.loss = loss;
    if (worker_->cancel_[id_]) throw JobCancelled{};
}

void JobControl::start(double psnr_before) {
    std::lock_guard<std::mutex> lock(worker_->mu_);
    worker_->status_[id_].psnr_before = psnr_before;
}

void JobControl::finish(double psnr_before, double psnr_after, double seconds) {
    std::lock_guard<std::mutex> lock(worker_->mu_);
    JobStatus& s = worker_->status_[id_];
    s.psnr_before = psnr_before;
    s.psnr_after = psnr_after;
    s.seconds = seconds;
}

JobWorker::JobWorker() : thread_([this] { run(); }) {}

JobWorker::~JobWorker() {
    {
        std::lock_guard<std::mutex> lock(mu_);
        stop_ = true;
        if (running_) cancel_[running_] = true;
        queue_.clear();
    }
    wake_.notify_all();
    thread_.join();
}

std::uint64_t JobWorker::submit(const std::string& kind, Job job) {
    std::lock_guard<std::mutex> lock(mu_);
    if (queue_.size() >= kMaxQueuedJobs)
        throw Error(ErrorKind::InvalidArgument,
                    std::to_string(queue_.size()) + " jobs wait already; try again when one ends");
    const std::uint64_t id = next_id_++;
    JobStatus s;
    s.id = id;
    s.kind = kind;
    s.state = "queued";
    status_[id] = s;
    cancel_[id] = false;
    while (status_.size() > kKeptStatuses) {
        cancel_.erase(status_.begin()->first);
        status_.erase(status_.begin());
    }
    queue_.push_back({id, std::move(job)});
    wake_.notify_all();
    return id;
}

JobStatus JobWorker::status(std::uint64_t id) const {
    std::lock_guard<std::mutex> lock(mu_);
    if (id == 0 && !status_.empty()) id = status_.rbegin()->first;
    const auto it = status_.find(id);
    if (it == status_.end()) return {};
    return it->second;
}

bool JobWorker::cancel(std::uint64_t id) {
    std::lock_guard<std::mutex> lock(mu_);
    if (id == 0 && !status_.empty()) id = status_.rbegin()->first;
    const auto it = status_.find(id);
    if (it == status_.end() || (it->second.state != "queued" && it->second.state != "running"))
        return false;
    cancel_[id] = true;
    if (it->second.state == "queued") {
        for (auto q = queue_.begin(); q != queue_.end(); ++q)
            if (q->id == id) {
                queue_.erase(q);
                break;
            }
        it->second.state = "cancelled";
        idle_.notify_all();
    }
    return true;
}

void JobWorker::wait_idle() {
    std::unique_lock<std::mutex> lock(mu_);
    idle_.wait(lock, [this] { return queue_.empty() && running_ == 0; });
}

void JobWorker::run() {
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
        wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        Entry e = std::move(queue_.front());
        queue_.pop_front();
        running_ = e.id;
        status_[e.id].state = "running";
        lock.unlock();
        std::string state = "done", error;
        const auto t0 = std::chrono::steady_clock::now();
        try {
            JobControl control(*this, e.id);
            e.job(control);
        } catch (const JobCancelled&) {
            state = "cancelled";
        } catch (const std::exception& ex) {
            state = "failed";
            error = ex.what();
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        lock.lock();
        if (auto it = status_.find(e.id); it != status_.end()) {
            it->second.state = state;
            it->second.error = error;
            if (state != "done") it->second.seconds = seconds;
        }
        running_ = 0;
        idle_.notify_all();
    }
}

} // namespace noc::studio
