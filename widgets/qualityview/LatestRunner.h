// A worker thread that runs the latest job posted and drops the older ones
// not yet started (latest wins). Posting never waits: the job is handed over
// with one atomic exchange and the thread woken with a notify. A job that
// has a result for the GUI posts it back itself (QMetaObject::invokeMethod,
// queued). The destructor lets a running job finish and drops the rest.
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace trigrasp::widgets {

class LatestRunner {
public:
    using Job = std::function<void()>;

    LatestRunner();
    ~LatestRunner();
    LatestRunner(const LatestRunner&) = delete;
    LatestRunner& operator=(const LatestRunner&) = delete;

    /// Replaces the job waiting to start, if any, by JOB.
    void post(Job job);
    /// True from post() until the thread has finished the latest job.
    bool busy() const { return busy_.load(std::memory_order_acquire) > 0; }

private:
    void loop();

    std::atomic<Job*> next_{nullptr};
    std::atomic<bool> wake_{false}, stop_{false};
    std::atomic<int> busy_{0};  ///< posts not yet finished or dropped
    std::thread thread_;
};

}  // namespace trigrasp::widgets
