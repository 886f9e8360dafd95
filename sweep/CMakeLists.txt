# emusim::sweep: sweep files (what varies over a base task file), their expansion into runs, the
# local engine (every run through the task batch's pool, one folder per run, resumable) and the
# tidy CSV collected from the run folders, and the Slurm engine (a job array of the same runs);
# on top of emusim::tasks. A study adds its own files to the run folders and the collected tables
# through SweepRunAnalysis.h (the Spartan study's: studies/spartan).
emusim_add_library(sweep
  SOURCES
    src/RunFolderCheck.cpp
    src/SweepCollect.cpp
    src/SweepFile.cpp
    src/SweepLock.cpp
    src/SweepManifest.cpp
    src/SweepParameter.cpp
    src/SweepPlan.cpp
    src/SweepPrepare.cpp
    src/SweepRunFolder.cpp
    src/SweepRunner.cpp
    src/SweepSummary.cpp
    src/SweepText.cpp
    src/SlurmEngine.cpp
  DEPENDS emusim::tasks
  TARGET emusim_sweep_lib)  # the target emusim_sweep is the program; the file is libemusim_sweep.so

# The tool plugs the Spartan study (its findings per run, --breakpoints) into the sweep: it links
# emusim_spartan (studies/spartan, defined later in the tree; resolved at generation).
emusim_add_tool(emusim_sweep SOURCES tools/emusim_sweep.cpp DEPENDS emusim::sweep emusim_spartan)
