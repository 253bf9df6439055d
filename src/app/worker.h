// Folding off the UI thread: the newest request wins, the window never waits on the engine.
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "core/fold.h"

namespace paperfold::app {

struct FoldJob {
  Scene scene;
  FoldOptions options;
  int level = -1;  // < 0: full
  std::uint64_t id = 0;  // set by submit(): 1, 2, 3, ...
};

struct FoldOutput {
  FoldResult result;
  FoldMesh level_mesh;  // the mesh of `level` when 0 <= level < depth
  int level = -1;
  std::uint64_t id = 0;  // of the job folded
};

class FoldWorker {
 public:
  FoldWorker();
  ~FoldWorker();
  std::uint64_t submit(FoldJob job);  // replaces any job not yet started; returns the job's id
  std::optional<FoldOutput> take();  // the finished output, if any
  bool busy() const;
  // Blocks until the last submitted job is done (for headless screenshots).
  void wait_idle();
  // Waits at most `limit` for that; true when the worker is idle.
  bool wait_idle_for(std::chrono::microseconds limit);

 private:
  void loop();
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<FoldJob> pending_;
  std::optional<FoldOutput> done_;
  bool working_ = false, stop_ = false;
  std::uint64_t next_id_ = 1;
  std::thread thread_;
};

}  // namespace paperfold::app
