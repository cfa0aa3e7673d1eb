#include "prefetch_reader.hpp"

#include "obc/error.hpp"

namespace obc {

PrefetchReader::PrefetchReader(FrameReader& inner)
    : inner_(inner), kind_(inner.kind()), thread_([this] { run(); }) {}

PrefetchReader::~PrefetchReader() {
    stopAndJoin();
}

void PrefetchReader::stopAndJoin() {
    {
        std::lock_guard<std::mutex> lock(m_);
        stop_ = true;
        changed_.notify_all();
    }
    if (thread_.joinable()) thread_.join();
}

void PrefetchReader::run() {
    std::exception_ptr failure;
    Batch batch;
    try {
        // The reader fills one Frame again and again, as it would on one thread (a reader
        // may leave the fields of absent joints as they were); each is then copied out.
        Frame scratch;
        bool more = true;
        while (more) {
            if (batch.frames.size() != kBatchFrames) batch.frames.resize(kBatchFrames);
            batch.count = 0;
            while (batch.count < kBatchFrames && (more = inner_.next(scratch)))
                batch.frames[batch.count++] = scratch;
            std::unique_lock<std::mutex> lock(m_);
            changed_.wait(lock, [&] { return ready_.size() < kMaxBatches || stop_; });
            if (stop_) return;  // the reading side is gone: nobody wants the rest
            if (batch.count > 0) ready_.push_back(std::move(batch));
            changed_.notify_all();
            batch = Batch();
            if (!spare_.empty()) {
                batch = std::move(spare_.back());
                spare_.pop_back();
            }
        }
        batch.count = 0;
    } catch (...) {
        failure = std::current_exception();
    }
    // The frames read before a failure are still delivered (checks further on may have
    // something to say about them first), then the failure is rethrown.
    std::lock_guard<std::mutex> lock(m_);
    if (batch.count > 0 && !stop_) ready_.push_back(std::move(batch));
    done_ = true;
    failure_ = failure;
    changed_.notify_all();
}

bool PrefetchReader::next(Frame& out) {
    if (at_ == current_.count) {
        std::unique_lock<std::mutex> lock(m_);
        if (current_.count > 0 && spare_.size() < kMaxBatches) spare_.push_back(std::move(current_));
        current_ = Batch();
        at_ = 0;
        changed_.wait(lock, [&] { return !ready_.empty() || done_; });
        if (ready_.empty()) {  // everything was delivered; the thread has finished with inner_
            std::exception_ptr failure = failure_;
            lock.unlock();
            if (thread_.joinable()) thread_.join();
            if (failure) std::rethrow_exception(failure);
            return false;
        }
        current_ = std::move(ready_.front());
        ready_.pop_front();
        changed_.notify_all();
    }
    out = current_.frames[at_++];
    return true;
}

}  // namespace obc
