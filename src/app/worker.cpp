#include "app/worker.h"

#include <algorithm>
#include <cmath>

#include <cstring>

namespace paperfold::app {

FoldWorker::FoldWorker() : thread_([this] { loop(); }) {}

FoldWorker::~FoldWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

std::uint64_t FoldWorker::submit(FoldJob job) {
  std::uint64_t id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = job.id = next_id_++;
    pending_ = std::move(job);
  }
  cv_.notify_all();
  return id;
}

std::optional<FoldOutput> FoldWorker::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<FoldOutput> out = std::move(done_);
  done_.reset();
  return out;
}

bool FoldWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return working_ || pending_.has_value();
}

void FoldWorker::wait_idle() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return !working_ && !pending_; });
}

bool FoldWorker::wait_idle_for(std::chrono::microseconds limit) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(lock, limit, [this] { return !working_ && !pending_; });
}

void FoldWorker::loop() {
  // The tree of the last scene is kept, so stepping through levels does not refold.
  std::optional<FoldJob> last;
  FoldResult last_result;
  for (;;) {
    FoldJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return stop_ || pending_; });
      if (stop_) return;
      job = std::move(*pending_);
      pending_.reset();
      working_ = true;
    }
    FoldOutput out;
    out.id = job.id;
    // The same scene and options: the last result (stepping through levels). A crease pattern refolds
    // from the last state of the same pattern (the fold-amount slider).
    const bool same = last && same_geometry(last->scene, job.scene) && last->options == job.options;
    const bool same_pattern = last && last_result.crease_pattern.solved && last->scene.pattern == job.scene.pattern &&
                              same_creases(last->scene.creases, job.scene.creases);
    out.result = same ? last_result
                      : fold(job.scene, job.options, same_pattern ? &last_result.crease_pattern.state : nullptr);
    if (out.result.ok && job.level >= 0 && job.level < out.result.depth) {
      out.level_mesh = mesh_at_level(out.result.tree, job.level, job.options);
      out.level = job.level;
    }
    last_result = out.result;
    last = std::move(job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = std::move(out);
      working_ = false;
    }
    cv_.notify_all();
  }
}

}  // namespace paperfold::app
