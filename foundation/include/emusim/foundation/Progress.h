#pragma once
// The progress of long work (a task's conditions, a sweep's runs, a long motion's frames), for
// the person waiting: items done of the total, the time elapsed and an estimate of the time left
// (elapsed / fraction done * fraction left, the fraction counting items part done).
//  - On a terminal: one line, rewritten in place ('\r', at most 5 times a second), ended with a
//    line break by finish().
//  - Otherwise (a log file, a pipe, a Slurm job's output): a plain line every logEvery_s seconds
//    and, if logEveryItems > 0, every logEveryItems items finished; finish() writes the last.
// Programs write it to stderr, so their stdout summaries stay clean; the libraries take it as
// an optional pointer (none: no output). Thread-safe: worker threads may report concurrently.
#include <cstddef>
#include <functional>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace emusim {

class Progress {
public:
  struct Options {
    std::ostream* out = nullptr;  // nullptr: std::cerr
    bool terminal = false;        // one updating line (Progress::stderrIsTerminal() for std::cerr)
    double logEvery_s = 30;       // not a terminal: a line at least this often while work goes on
    std::size_t logEveryItems = 0;
    std::function<double()> clock_s;  // seconds; empty: std::chrono::steady_clock (tests give their own)
  };

  // `what` opens each line ("emusim_task"), `unit` names the items ("conditions").
  Progress(std::string what, std::size_t total, std::string unit, Options options);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Item k (0-based, < total) is `fraction` (clamped to [0, 1]) done.
  void itemProgress(std::size_t k, double fraction);
  void itemDone(std::size_t k) { itemProgress(k, 1.0); }
  // Writes `text` (a whole line, '\n' included) to `to`: on a terminal the progress line is
  // cleared first and drawn again after, so the two do not run into each other.
  void print(std::ostream& to, const std::string& text);
  // The same for whatever `write` prints (to stdout, say): the line cleared before, drawn after.
  void whilePrinting(const std::function<void()>& write);
  // The last line (on a terminal: the line ended). Without it (the work stopped by an error)
  // the destructor writes no last line, only ends an open terminal line.
  void finish();

  // Whether stderr is a terminal (isatty), for Options::terminal.
  static bool stderrIsTerminal();
  // What the programs use: std::cerr, one updating line on a terminal, else a line every
  // logEvery_s seconds.
  static Options onStderr(double logEvery_s = 10);
  // "42 s", "3 min 05 s", "2 h 07 min".
  static std::string formatDuration(double seconds);

private:
  std::string lineLocked(double now) const;
  void writeLocked(double now, bool last);

  std::string what_, unit_;
  Options options_;
  std::vector<double> fraction_;
  std::size_t done_ = 0, doneAtLastLine_ = 0;
  double start_ = 0, lastLine_ = 0;
  bool finished_ = false, lineOpen_ = false;
  mutable std::mutex mutex_;
};

}  // namespace emusim
