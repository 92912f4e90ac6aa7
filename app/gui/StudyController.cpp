#include "gui/StudyController.h"

#include <algorithm>

#include "spinscape/core/study/ComputationRunner.h"

namespace spinscape::app {

namespace study = core::study;

StudyController::StudyController(QObject* parent) : QObject(parent) {
    worker_ = std::thread([this] { workerLoop(); });
}

StudyController::~StudyController() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        queue_.clear();
    }
    cancel_ = true;
    wake_.notify_all();
    worker_.join();
}

int StudyController::submit(study::Computation computation) {
    const int id = study_.add(std::move(computation));
    emit computationAdded(id);
    {
        std::lock_guard lock(mutex_);
        queue_.push_back({id, ++generation_[id], *study_.find(id)});
    }
    wake_.notify_one();
    return id;
}

void StudyController::resubmit(const study::Computation& computation) {
    {
        std::lock_guard lock(mutex_);
        queue_.erase(std::remove_if(queue_.begin(), queue_.end(),
                                    [&](const Job& j) { return j.id == computation.id; }),
                     queue_.end());
        if (running_ == computation.id) cancel_ = true;
        study_.replace(computation);
        queue_.push_back({computation.id, ++generation_[computation.id], computation});
    }
    emit resultChanged(computation.id);
    wake_.notify_one();
}

void StudyController::cancelCurrent() {
    if (running_ >= 0) cancel_ = true;
}

bool StudyController::busy() const {
    std::lock_guard lock(mutex_);
    return unfinished_ > 0 || !queue_.empty();
}

int StudyController::queuedCount() const {
    std::lock_guard lock(mutex_);
    return static_cast<int>(queue_.size());
}

void StudyController::workerLoop() {
    for (;;) {
        Job job;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
            if (stopping_) return;
            job = std::move(queue_.front());
            queue_.pop_front();
            cancel_ = false;
            running_ = job.id;
            ++unfinished_;
        }
        QMetaObject::invokeMethod(this, [this, id = job.id] { emit runStarted(id); }, Qt::QueuedConnection);
        study::RunControl control;
        control.cancel = &cancel_;
        control.on_partial = [this, &job](const study::Result& partial) { deliver(job, partial, false); };
        study::Result result = study::runComputation(job.computation, control);
        {
            std::lock_guard lock(mutex_);
            running_ = -1;
        }
        deliver(job, std::move(result), true);
    }
}

// Runs on the worker; the study itself is touched only on the GUI thread. A result for a
// computation removed, or re-submitted since this run started, is dropped.
void StudyController::deliver(const Job& job, study::Result result, bool final) {
    QMetaObject::invokeMethod(
        this,
        [this, id = job.id, generation = job.generation, final, r = std::move(result)]() mutable {
            if (final) {
                std::lock_guard lock(mutex_);
                --unfinished_;
            }
            if (!study_.find(id) || generation_[id] != generation) return;
            study_.setResult(id, std::move(r));
            emit resultChanged(id);
            if (final) emit runFinished(id);
        },
        Qt::QueuedConnection);
}

}  // namespace spinscape::app
