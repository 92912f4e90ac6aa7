#pragma once
// The study behind the workstation and the job runner that computes it: computations are
// queued and run one at a time on a worker thread through core::study::runComputation (the
// same code a batch caller uses). Partial results stream back through queued signals, so a
// branch grows in the plot while it is computed; cancel stops the current run within a step
// and keeps its points. Exceptions never cross a slot: a failure is a result with a reason.

#include <QObject>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "spinscape/core/study/Study.h"

namespace spinscape::app {

class StudyController : public QObject {
    Q_OBJECT
public:
    explicit StudyController(QObject* parent = nullptr);
    /// Cancels the current run, drops the queue and waits for the worker.
    ~StudyController() override;

    core::study::Study& study() { return study_; }
    const core::study::Study& study() const { return study_; }

    /// Adds the computation to the study and queues it; returns its id.
    int submit(core::study::Computation computation);
    /// Replaces an existing computation's inputs (same id) and queues it again; a queued
    /// run of that id is dropped, a running one cancelled first.
    void resubmit(const core::study::Computation& computation);
    /// Stops the run in progress (its points are kept, status "cancelled").
    void cancelCurrent();
    bool busy() const;
    int runningId() const { return running_; }
    int queuedCount() const;

signals:
    void computationAdded(int id);
    /// A partial or the final result of computation id is in the study.
    void resultChanged(int id);
    void runStarted(int id);
    void runFinished(int id);

private:
    struct Job {
        int id = -1;
        int generation = 0;  ///< a re-submitted computation's earlier runs are stale
        core::study::Computation computation;
    };
    void workerLoop();
    void deliver(const Job& job, core::study::Result result, bool final);

    core::study::Study study_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Job> queue_;
    bool stopping_ = false;
    std::atomic<bool> cancel_{false};
    std::atomic<int> running_{-1};
    /// Runs taken by the worker whose final result the GUI thread has not applied yet:
    /// busy() holds until then, so a caller never reads a result still in flight.
    int unfinished_ = 0;
    std::map<int, int> generation_;  ///< GUI thread only
    std::thread worker_;
};

}  // namespace spinscape::app
