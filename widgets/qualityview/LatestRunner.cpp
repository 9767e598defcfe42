#include "qualityview/LatestRunner.h"

#include <memory>

namespace trigrasp::widgets {

LatestRunner::LatestRunner() : thread_([this] { loop(); }) {}

LatestRunner::~LatestRunner() {
    stop_.store(true, std::memory_order_release);
    wake_.store(true, std::memory_order_release);
    wake_.notify_one();
    thread_.join();
    delete next_.exchange(nullptr, std::memory_order_acq_rel);
}

void LatestRunner::post(Job job) {
    busy_.fetch_add(1, std::memory_order_acq_rel);
    // The job it replaces never started: it counts as done.
    if (Job* dropped = next_.exchange(new Job(std::move(job)), std::memory_order_acq_rel)) {
        delete dropped;
        busy_.fetch_sub(1, std::memory_order_acq_rel);
    }
    wake_.store(true, std::memory_order_release);
    wake_.notify_one();
}

void LatestRunner::loop() {
    for (;;) {
        wake_.wait(false, std::memory_order_acquire);
        wake_.store(false, std::memory_order_release);
        if (stop_.load(std::memory_order_acquire)) return;
        std::unique_ptr<Job> job(next_.exchange(nullptr, std::memory_order_acq_rel));
        if (!job) continue;
        (*job)();
        busy_.fetch_sub(1, std::memory_order_acq_rel);
    }
}

}  // namespace trigrasp::widgets
