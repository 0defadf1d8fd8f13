#pragma once
// Item buffers drawn on several threads at once. On a CPU renderer (llvmpipe) one GL context
// keeps about one core busy: its rasteriser threads wait while the caller integrates a hemicube,
// and the caller waits while they draw. So the independent hemicubes of a stage (one per sensor,
// per window element, per patch, per sun bin) are spread over workers, each a thread with its
// own context and its own copy of the item scene.
//
// Results never depend on how many workers there are or which one took an item: each item's
// work reads only shared, unchanging state and writes only its own slot, and whatever is summed
// across items is summed afterwards in item order.
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "gl/context.h"
#include "radiosity/item_scene.h"

namespace dayflux {

// The workers a run uses when it is not told (--threads 0): the machine's cores, at most 8
// (past that, contexts on one GPU or one llvmpipe gain little and each holds a scene copy).
int defaultWorkerCount();

class ItemWorkers {
 public:
  // `count` workers in all; the first is the caller's own thread drawing with `main`. The
  // others get a context of the same back-end as `main_context` and their own ItemScene of
  // `main`'s mesh. A worker whose context cannot be made is left out (startWarning() says so).
  // `make_context(worker)`, where given, makes the workers' contexts instead (tests).
  using ContextFactory = std::function<std::unique_ptr<gl::Context>(int worker)>;
  ItemWorkers(ItemScene& main, const gl::Context& main_context, const Scene& scene, int count,
              const ContextFactory& make_context = {});
  ~ItemWorkers();
  ItemWorkers(const ItemWorkers&) = delete;
  ItemWorkers& operator=(const ItemWorkers&) = delete;

  int size() const { return int(1 + threads_.size()); }
  // Empty, or why fewer workers than asked for are running.
  const std::string& startWarning() const { return start_failure_; }
  ItemScene& items(int worker) { return worker == 0 ? main_ : *threads_[size_t(worker - 1)]->items; }

  // Calls work(worker, i) once for every i in [0, n), spread over the workers, and returns when
  // all are done; the first exception thrown by any call is rethrown here (the remaining items
  // are then skipped). `done(k)`, if given, is called on the caller's thread as items complete,
  // with the number complete so far (for progress).
  void forEach(size_t n, const std::function<void(int worker, size_t i)>& work,
               const std::function<void(size_t done)>& done = {});

  // The pattern of every stage whose items add into shared sums: measure(worker, i) for every
  // i in [0, n) on the workers, `per_worker` items each at a time, and take(i, measured) on the
  // caller's thread in item order, so that the sums never depend on who measured what; only one
  // batch of measurements is held at once. take returns false to stop there. `done` as forEach's,
  // over all n.
  template <class Measure, class Take>
  void forEachInOrder(size_t n, size_t per_worker, const Measure& measure, const Take& take,
                      const std::function<void(size_t done)>& done = {}) {
    using Measured = std::invoke_result_t<const Measure&, int, size_t>;
    const size_t batch = per_worker * size_t(size());
    std::vector<Measured> measured;
    for (size_t first = 0; first < n; first += batch) {
      const size_t count = std::min(batch, n - first);
      measured.assign(count, Measured{});
      forEach(
          count, [&](int k, size_t i) { measured[i] = measure(k, first + i); },
          [&](size_t complete) {
            if (done) done(first + complete);
          });
      for (size_t i = 0; i < count; ++i) {
        if (!take(first + i, measured[i])) return;
      }
    }
  }

 private:
  struct Thread {
    std::thread thread;
    std::unique_ptr<gl::Context> context;
    std::unique_ptr<ItemScene> items;
    int index = 0;  // its worker number, once the workers that could not start are left out
    bool started = false;  // made its context and item scene
  };
  void serve(Thread& self);
  void stop();  // ends and joins the threads
  // Takes and runs items of the current batch until none is left, calling after_item (if any)
  // with the number complete after each.
  void drain(int worker, const std::function<void(size_t complete)>& after_item);
  void keepFirstError();  // in a catch block: keeps the exception unless one is kept already

  ItemScene& main_;
  std::vector<std::unique_ptr<Thread>> threads_;

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  size_t generation_ = 0;        // one per forEach
  bool stopping_ = false;
  size_t started_ready_ = 0;     // threads that have made their context (or failed to)
  std::string start_failure_;
  // The current batch.
  const std::function<void(int, size_t)>* work_ = nullptr;
  size_t count_ = 0, next_ = 0, complete_ = 0, busy_ = 0;
  std::exception_ptr error_;
};

}  // namespace dayflux
