// python/interrupt.hpp: a long C++ call run with the GIL released, and stopped by Ctrl-C.
//
// Python handles a signal only on its main thread, between bytecodes: a C++ call that runs for
// seconds would otherwise leave Ctrl-C pending until it ends. `run_interruptible` runs the call
// on a thread of its own while the calling (Python) thread waits with the GIL released, and
// every 50 ms takes the GIL back to call PyErr_CheckSignals and the caller's `poll` (a progress
// callback). When either raises, it asks the call to stop (`stop`) and, once the call has
// returned, raises that Python exception (KeyboardInterrupt for Ctrl-C); the call's result is
// discarded.
#pragma once

#include <pybind11/pybind11.h>
#include <tbb/global_control.h>
#include <tbb/task_group.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>

namespace arges::python {

/// Runs `call()` (it returns a value) with the GIL released; see the header comment. `stop` is
/// called on the Python thread, with the GIL held, when a signal handler or `poll` raised; a
/// call that cannot be stopped early is waited for.
template <class F>
std::invoke_result_t<F&> run_interruptible(F&& call, const std::function<void()>& stop = {},
                                           const std::function<void()>& poll = {}) {
  namespace py = pybind11;
  using R = std::invoke_result_t<F&>;
  std::optional<R> result;
  std::exception_ptr failure;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::optional<py::error_already_set> raised;
  const auto check = [&] {  // the GIL held
    try {
      if (poll) poll();
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      if (stop) stop();
    }
  };
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(call());
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard lock(m);
      done = true;
      cv.notify_one();
    });
    std::unique_lock lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      if (raised) continue;  // stopping: wait for the call to return
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        check();
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (!raised) check();  // the last progress, a signal that came at the end
  if (raised) throw std::move(*raised);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

/// `run_interruptible` for a call made of oneTBB parallel loops (a query, the distance matrix):
/// Ctrl-C cancels the loops (they return early, their partial result discarded).
template <class F>
std::invoke_result_t<F&> run_cancellable(F&& call) {
  using R = std::invoke_result_t<F&>;
  std::mutex m;
  tbb::task_group* running = nullptr;
  bool stopped = false;
  return run_interruptible(
      [&] {
        tbb::task_group group;
        {
          const std::lock_guard lock(m);
          running = &group;
          if (stopped) group.cancel();
        }
        R r{};
        group.run_and_wait([&] { r = call(); });  // the loops inside run in group's context
        const std::lock_guard lock(m);
        running = nullptr;
        return r;
      },
      [&] {
        const std::lock_guard lock(m);
        stopped = true;
        if (running) running->cancel();
      });
}

/// The ambient thread limit of one call: all cores for 0.
inline std::unique_ptr<tbb::global_control> thread_limit(std::size_t threads) {
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               threads);
}

}  // namespace arges::python
