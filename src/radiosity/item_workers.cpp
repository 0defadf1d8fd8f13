#include "radiosity/item_workers.h"

#include <algorithm>
#include <chrono>

namespace dayflux {

int defaultWorkerCount() {
  const unsigned cores = std::thread::hardware_concurrency();
  return int(std::clamp(cores, 1u, 8u));
}

namespace {
// The workers draw with the main context's kind, so every item buffer comes from one
// rasteriser whichever worker draws it.
gl::Backend backendOf(const gl::Context& context) {
  const std::string& name = context.info().backend;
  if (name == "osmesa") return gl::Backend::OSMesa;
  if (name.rfind("egl", 0) == 0) return gl::Backend::Egl;
  return gl::Backend::Auto;
}
}  // namespace

ItemWorkers::ItemWorkers(ItemScene& main, const gl::Context& main_context, const Scene& scene, int count,
                         const ContextFactory& make_context)
    : main_(main) {
  const gl::Backend backend = backendOf(main_context);
  try {
    for (int k = 1; k < count; ++k) {
      auto t = std::make_unique<Thread>();
      Thread* raw = t.get();
      raw->index = k;
      threads_.push_back(std::move(t));
      raw->thread = std::thread([this, raw, backend, &scene, &make_context] {
        bool failed = false;
        std::string why;
        try {
          raw->context = make_context ? make_context(raw->index) : gl::createOffscreenContext(backend);
          raw->items = std::make_unique<ItemScene>(*raw->context, scene, main_.mesh());
        } catch (const std::exception& e) {
          failed = true;
          why = e.what();
        } catch (...) {
          failed = true;
          why = "unknown error";
        }
        if (failed) {
          raw->items.reset();
          raw->context.reset();
        }
        {
          std::lock_guard lock(mutex_);
          if (failed && start_failure_.empty()) start_failure_ = why.empty() ? "no reason given" : why;
          raw->started = !failed;
          ++started_ready_;
        }
        finished_.notify_all();
        if (!failed) serve(*raw);
        // GL objects go with the context that made them, on the thread where it is current.
        raw->items.reset();
        raw->context.reset();
      });
    }
  } catch (...) {
    // A thread that could not be made (the system's limit): the ones made are stopped.
    for (auto it = threads_.begin(); it != threads_.end();) it = (*it)->thread.joinable() ? it + 1 : threads_.erase(it);
    {
      std::unique_lock lock(mutex_);
      finished_.wait(lock, [&] { return started_ready_ == threads_.size(); });
    }
    stop();
    throw;
  }
  {
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [&] { return started_ready_ == threads_.size(); });
  }
  // A worker that could not make its context is left out: the run is the same on fewer.
  const size_t wanted = threads_.size();
  for (auto it = threads_.begin(); it != threads_.end();) {
    if ((*it)->started) {
      ++it;
      continue;
    }
    (*it)->thread.join();
    it = threads_.erase(it);
  }
  for (size_t i = 0; i < threads_.size(); ++i) threads_[i]->index = int(i + 1);
  if (threads_.size() < wanted) {
    start_failure_ = "only " + std::to_string(size()) + " of " + std::to_string(count) +
                     " GL worker contexts could be made (" + start_failure_ + "); the run goes on with " +
                     std::to_string(size());
  } else {
    start_failure_.clear();
  }
}

ItemWorkers::~ItemWorkers() { stop(); }

void ItemWorkers::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) {
    if (t->thread.joinable()) t->thread.join();
  }
}

void ItemWorkers::serve(Thread& self) {
  size_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    drain(self.index, {});
    {
      std::lock_guard lock(mutex_);
      --busy_;
    }
    finished_.notify_all();
  }
}

void ItemWorkers::keepFirstError() {
  std::lock_guard lock(mutex_);
  if (!error_) error_ = std::current_exception();
}

void ItemWorkers::drain(int worker, const std::function<void(size_t)>& after_item) {
  for (;;) {
    size_t i = 0;
    {
      std::lock_guard lock(mutex_);
      if (error_ || next_ >= count_) return;
      i = next_++;
    }
    try {
      (*work_)(worker, i);
    } catch (...) {
      keepFirstError();
    }
    size_t complete = 0;
    {
      std::lock_guard lock(mutex_);
      complete = ++complete_;
    }
    if (after_item) after_item(complete);
  }
}

void ItemWorkers::forEach(size_t n, const std::function<void(int, size_t)>& work,
                          const std::function<void(size_t)>& done) {
  if (n == 0) return;
  {
    std::lock_guard lock(mutex_);
    work_ = &work;
    count_ = n;
    next_ = complete_ = 0;
    error_ = nullptr;
    busy_ = threads_.size();
    ++generation_;
  }
  wake_.notify_all();
  // The caller's thread works too, and reports progress between its own items. A progress
  // call that throws ends the batch like a failed item: the workers finish first.
  const std::function<void(size_t)> report = [&](size_t complete) {
    if (!done) return;
    try {
      done(complete);
    } catch (...) {
      keepFirstError();
    }
  };
  drain(0, report);
  size_t complete = 0;
  {
    std::unique_lock lock(mutex_);
    while (!finished_.wait_for(lock, std::chrono::milliseconds(200), [&] { return busy_ == 0; })) {
      complete = complete_;
      lock.unlock();
      report(complete);
      lock.lock();
    }
    work_ = nullptr;
    complete = complete_;
  }
  if (!error_) report(complete);
  if (error_) {
    const std::exception_ptr error = error_;
    error_ = nullptr;
    std::rethrow_exception(error);
  }
}

}  // namespace dayflux
