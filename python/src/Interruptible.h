#pragma once
// Long C++ work called from Python: run on a worker thread with the GIL released, so other Python
// threads go on, while the calling thread wakes every 100 ms to let Python handle its signals
// (Ctrl-C arrives as a signal, and only the main thread handles them). On KeyboardInterrupt the
// work is asked to stop (StopRequest.h) and, once it has, the interrupt is raised in Python.
// The work must not touch Python objects: it runs without the GIL.
#include "emusim/foundation/StopRequest.h"

#include <pybind11/pybind11.h>

#include <chrono>
#include <exception>
#include <functional>
#include <future>
#include <thread>

namespace emusim::python {

template <class Result>
Result runInterruptibly(const std::function<Result(const StopRequest&)>& work) {
  StopRequest stop;
  std::packaged_task<Result()> task([&] { return work(stop); });
  std::future<Result> result = task.get_future();
  bool interrupted = false;
  {
    pybind11::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (result.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
      pybind11::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {  // the handler raised (KeyboardInterrupt): stop the work
        interrupted = true;
        stop.request();
        break;
      }
    }
    worker.join();
  }
  if (interrupted) throw pybind11::error_already_set();  // the pending KeyboardInterrupt
  return result.get();  // the work's own exception, if it threw
}

}  // namespace emusim::python
