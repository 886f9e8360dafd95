# emusim::spartan: the payload study of the thesis (the Spartan payload translation): its report
# (Tables 4.1-4.3, the findings), the sensitivity study, the two starts and readings, the summary
# files, and the break-point search of its findings over sweeps (emusim_sweep --breakpoints). It
# plugs into the sweep as a SweepRunAnalysis (SpartanSweepAnalysis.h): each payload run's
# headline figures and findings, and the collected tables. On top of emusim::sweep.
emusim_add_library(spartan
  SOURCES
    src/BreakPoints.cpp
    src/SensitivityStudy.cpp
    src/SpartanSweepAnalysis.cpp
    src/StudyBreakPoints.cpp
    src/StudyConsoleSummary.cpp
    src/StudyFiles.cpp
    src/StudyReport.cpp
    src/StudyReportMarkdown.cpp
    src/StudyStarts.cpp
  DEPENDS emusim::sweep)
