// Progress off a terminal (a log, a pipe): a plain line every logEvery_s seconds or every
// logEveryItems items, the estimate of the time left from the fraction done, and one last line
// from finish(); on a terminal one line rewritten in place. A test clock makes the times exact.
#include "emusim/foundation/Progress.h"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

using emusim::Progress;

namespace {

struct Clock {
  double now = 100;
};

Progress::Options options(std::ostringstream& out, Clock& clock, bool terminal, double every_s, std::size_t everyItems) {
  Progress::Options o;
  o.out = &out;
  o.terminal = terminal;
  o.logEvery_s = every_s;
  o.logEveryItems = everyItems;
  o.clock_s = [&clock] { return clock.now; };
  return o;
}

}  // namespace

TEST_CASE("Progress off a terminal writes a plain line every logEvery_s seconds, then the last", "[progress]") {
  std::ostringstream out;
  Clock clock;
  {
    Progress p("sweep", 4, "runs", options(out, clock, false, 30, 0));
    clock.now = 110;
    p.itemDone(0);  // 10 s: no line yet
    CHECK(out.str().empty());
    clock.now = 130;
    p.itemProgress(1, 0.5);  // 30 s, 1.5 of 4 done: 30 / 0.375 * 0.625 = 50 s left
    CHECK(out.str() == "sweep: 1/4 runs, 37 %, 30 s elapsed, about 50 s left\n");
    clock.now = 140;
    p.itemDone(1);  // 10 s after the last line: none
    p.itemDone(2);
    p.itemDone(3);  // all done: the last line is finish()'s
    CHECK(out.str() == "sweep: 1/4 runs, 37 %, 30 s elapsed, about 50 s left\n");
    clock.now = 145;
    p.finish();
  }
  CHECK(out.str() ==
        "sweep: 1/4 runs, 37 %, 30 s elapsed, about 50 s left\n"
        "sweep: 4/4 runs, 100 %, 45 s elapsed\n");
}

TEST_CASE("Progress off a terminal also writes a line every logEveryItems items", "[progress]") {
  std::ostringstream out;
  Clock clock;
  Progress p("study", 5, "variants", options(out, clock, false, 600, 2));
  clock.now = 102;
  p.itemDone(3);
  CHECK(out.str().empty());
  clock.now = 104;
  p.itemDone(0);  // 2 items done since the start: 4 s for 2 of 5, 6 s left
  CHECK(out.str() == "study: 2/5 variants, 40 %, 4 s elapsed, about 6 s left\n");
  p.itemProgress(0, 0.5);  // a finished item is not undone
  p.itemProgress(7, 1.0);  // no item 7: ignored
  clock.now = 105;
  p.itemDone(1);
  CHECK(out.str() == "study: 2/5 variants, 40 %, 4 s elapsed, about 6 s left\n");
  p.finish();
  p.finish();  // once
  CHECK(out.str() ==
        "study: 2/5 variants, 40 %, 4 s elapsed, about 6 s left\n"
        "study: 3/5 variants, 60 %, 5 s elapsed, about 3 s left\n");
}

TEST_CASE("Progress stopped without finish (an error) writes no last line", "[progress]") {
  std::ostringstream plain, terminal;
  Clock clock;
  {
    Progress p("emusim_task", 2, "conditions", options(plain, clock, false, 30, 0));
    Progress q("emusim_task", 2, "conditions", options(terminal, clock, true, 30, 0));
    clock.now = 101;
    p.itemProgress(0, 0.5);
    q.itemProgress(0, 0.5);
  }
  CHECK(plain.str().empty());
  CHECK(terminal.str() == "\remusim_task: 0/2 conditions, 25 %, 1 s elapsed, about 3 s left\033[K\n");
}

TEST_CASE("Progress says the time left is not known before anything is done", "[progress]") {
  std::ostringstream out;
  Clock clock;
  Progress p("emusim_task", 2, "conditions", options(out, clock, false, 1, 0));
  clock.now = 101;
  p.itemProgress(0, 0.0);
  CHECK(out.str() == "emusim_task: 0/2 conditions, 0 %, 1 s elapsed, time left not yet known\n");
}

TEST_CASE("Progress on a terminal rewrites one line and ends it at finish", "[progress]") {
  std::ostringstream out;
  Clock clock;
  Progress p("emusim_task", 2, "conditions", options(out, clock, true, 30, 0));
  clock.now = 100.1;
  p.itemProgress(0, 0.5);  // within 0.2 s of the start: not redrawn
  CHECK(out.str().empty());
  clock.now = 101;
  p.itemProgress(0, 0.5);
  CHECK(out.str() == "\remusim_task: 0/2 conditions, 25 %, 1 s elapsed, about 3 s left\033[K");
  p.finish();
  CHECK(out.str() ==
        "\remusim_task: 0/2 conditions, 25 %, 1 s elapsed, about 3 s left\033[K"
        "\remusim_task: 0/2 conditions, 25 %, 1 s elapsed, about 3 s left\033[K\n");
}

TEST_CASE("Progress formats durations in s, min and h", "[progress]") {
  CHECK(Progress::formatDuration(0.4) == "0 s");
  CHECK(Progress::formatDuration(42.4) == "42 s");
  CHECK(Progress::formatDuration(185) == "3 min 05 s");
  CHECK(Progress::formatDuration(7620) == "2 h 07 min");
  CHECK(Progress::formatDuration(-5) == "0 s");
}
