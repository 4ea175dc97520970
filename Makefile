# Makefile: the whole pipeline of the reproduction of da Silva, Marchi, Meneguetto and Foltran
# (2022), "Robust RRE technique for increasing the order of accuracy of SPH numerical solutions",
# Math. Comput. Simul., doi:10.1016/j.matcom.2022.03.016.
#
#   make            install missing Debian packages, configure CMake in build/, build everything
#   make paper      every result: data/, paper/tables/, paper/figures/, paper/main.pdf
#   make check      every test and cross-check, then regenerate the committed artifacts from
#                   scratch in a copy of the sources (build/regen/) and compare them byte for byte
#   make help       the other targets
#
# One file, in sections by stage. Make names every file; every program is a leaf that takes its
# inputs and outputs as explicit paths and runs from the top of the tree, so the provenance lines it
# writes read the same wherever the tree is. Style after The Turing Way's CSV_Wrangling Makefile:
# path variables at the top, one rule per artifact with its generator as a prerequisite, grouped
# targets (&:) for programs that write several files, .DELETE_ON_ERROR, no prompts.
#
# What is written once:
#   - the data layout: the path functions solver_file, rre_file, reference_file,
#     reference_rre_file and solver_timing (section 0), which every rule and option list calls;
#   - the kinds of rule that recur, as templates expanded with $(eval $(call ...)): solver_run,
#     rre_run, numbers_file and figure; three more that one study each uses (st1_case_rules,
#     st2_case_rules, st2_summary_rule); install_missing, the package check's recipe;
#   - about twenty small functions (three_way_options, levels_files, st1_inputs, ...), each
#     beside the rules that use it, which build option lists and file lists from the layout.
#
# How the DAG stays minimal:
#   - The Debian packages: one stamp per set of goals, checked and installed by one apt-get run
#     before anything else (section 1).
#   - Every program under build/bin/ depends on a build stamp. A stamp is out of date when a C++
#     or CMake source of the tree is newer (git's list of files); its recipe runs `cmake --build`,
#     which recompiles and relinks only what changed; make then re-reads each program's time
#     stamp, so an unchanged binary reruns nothing. Touching rre/ relinks build/bin/rre only: the
#     rre outputs and the tables are redone, the solver runs are not.
#   - Three stamps, each one cmake build, under a lock (never two cmake builds in one tree at once,
#     not even from two make runs): for `make paper`, the solver alone, so that its long case III
#     run starts first, then the programs of the pipeline (CMake target pipeline_programs); for
#     `make check`, everything, tests included, in one build that keeps both cores busy.
#   - make -n and make -q tell what would run: the C++ build is a sub-make to them (its recipe
#     lines are `+` lines, which they run), and the rest they only list or question. Right after a
#     complete `make paper`, `make -q paper` returns 0 and `make -n paper` lists one line, the
#     check of the report's title-page facts (build_info.sh, which rewrites its file only when the
#     facts change).
#   - Programs write their outputs atomically (temporary file, then rename); recipes that write
#     a file themselves use a temporary name of their own (mktemp), so that two make runs in one
#     clone never share one; .DELETE_ON_ERROR removes the target of a failed recipe.
#   - The data rules do not depend on this Makefile: editing it reruns nothing. After changing a
#     run's arguments below, remove the files concerned (or `make -B paper`).

.DELETE_ON_ERROR:
.SUFFIXES:
MAKEFLAGS += --no-builtin-rules
# `make paper` as typed uses every core; `make -jN` still decides. Sub-makes share the job server.
ifeq ($(MAKELEVEL),0)
MAKEFLAGS += -j$(shell nproc 2>/dev/null || echo 2)
endif
SHELL := /bin/bash
.SHELLFLAGS := -e -o pipefail -c
.DEFAULT_GOAL := all

# ==== 0. Paths =====================================================================================

BUILD    := build
BIN      := $(BUILD)/bin
STAMPS   := $(BUILD)/stamps
REGEN    := $(BUILD)/regen
# Intermediate files of recipes (not artifacts); check-regen gives its run a scratch of its own.
SCRATCH  := $(BUILD)/scratch
DATA     := data
TABLES   := paper/tables
FIGURES  := paper/figures
TIMING   := $(DATA)/timing
SCRIPTS  := paper/scripts
STUDIES  := $(DATA)/studies
COVERAGE := rre/coverage

CMAKE            := cmake
CTEST            := ctest
GNUPLOT          := gnuplot
LATEXMK          := latexmk
CMAKE_BUILD_TYPE := Release
CTEST_FLAGS      := --output-on-failure -j$(shell nproc 2>/dev/null || echo 2)
# $(call BUILD_LOCK,DIR): two make runs in one clone wait for each other here instead of building
# in one tree at once (DIR defaults to BUILD).
BUILD_LOCK        = flock $(or $(1),$(BUILD))/.build-lock

# ---- Programs (all in build/bin/) -----------------------------------------------------------------

SOLVER        := $(BIN)/solver
RRE           := $(BIN)/rre
TABLE1        := $(BIN)/table1
TABLE2        := $(BIN)/table2
TABLE3        := $(BIN)/table3
TABLE4        := $(BIN)/table4
TABLE5        := $(BIN)/table5
LEDGER        := $(BIN)/ledger
NUMBERS       := $(BIN)/numbers
BEST_ORDERS   := $(BIN)/best_orders
STUDY_SUMMARY := $(BIN)/study_summary
CROSSCHECK    := $(BIN)/crosscheck
SPH_BENCH     := $(BIN)/sph_bench
KERNEL_IDENTITY := $(BIN)/kernel_identity
WORK_PRECISION  := $(BIN)/work_precision
REFERENCE     := $(BIN)/reference
RRE_COVERAGE  := $(BIN)/rre_coverage
PIPELINE_PROGRAMS := $(RRE) $(REFERENCE) $(RRE_COVERAGE) $(TABLE1) $(TABLE2) $(TABLE3) $(TABLE4) $(TABLE5) $(LEDGER) $(NUMBERS) \
                     $(BEST_ORDERS) $(STUDY_SUMMARY) $(CROSSCHECK) $(KERNEL_IDENTITY) $(WORK_PRECISION)

# ---- The runs of the paper (its Section 4) --------------------------------------------------------

# Case n -> the solver's --case; levels N_p = 2^A ... 2^B: 14 levels for the steady cases, 13 for
# case III (docs/paper-notes.md); every run in binary128, the paper's Real*16.
CASES     := 1 2 3
# The cubic and quartic splines assemble the same system at every level (kernel_identity checks it
# coefficient by coefficient, data/solver/kernel_identity.txt): each system is solved once, with the
# cubic spline that the paper's figures show.
KERNELS   := cubic quartic
SOLVE_KERNEL := cubic
# The longest run first: make -j starts jobs in the order of their rules' prerequisites.
LONGEST_CASE := 3
STEADY_CASES := 1 2
VARS      := mid mean
ORDERS    := known apparent
ROMAN_1   := I
ROMAN_2   := II
ROMAN_3   := III
LEVELS_1  := 3:16
LEVELS_2  := 3:16
LEVELS_3  := 3:15
# Table 5 fails unless every benchmark solution is this close to the analytical value.
TABLE5_REQUIRE := 1e-31

# The data layout, named once. $(call solver_file,C): the levels file of case C (the solver, in
# binary128); $(call rre_file,C,VAR,ORDERS): its rre output; $(call reference_file,C) and
# $(call reference_rre_file,C,VAR,ORDERS): the same in exact arithmetic; $(call
# solver_timing,C,PRECISION): the CPU seconds of a run's levels (machine-dependent).
solver_file        = $(DATA)/solver/case$(1)_$(SOLVE_KERNEL).txt
rre_file           = $(DATA)/rre/case$(1)_$(SOLVE_KERNEL)_$(2)_$(3).txt
reference_file     = $(DATA)/reference/case$(1).txt
reference_rre_file = $(DATA)/reference/rre/case$(1)_$(2)_$(3).txt
solver_timing      = $(TIMING)/solver_case$(1)_$(2).txt

empty :=
space := $(empty) $(empty)
comma := ,

# ==== 1. Set-up: Debian packages ==================================================================

# What building and testing need, and what the report needs on top (TeX, gnuplot, pdftoppm, and
# mpmath for the coverage benchmark's sequences).
BUILD_PACKAGES := g++ make cmake libboost-dev libboost-program-options-dev libgsl-dev catch2 \
                  libmpfr-dev libgmp-dev clang libclang-rt-14-dev
PAPER_PACKAGES := gnuplot-nox fonts-urw-base35 latexmk texlive-latex-recommended texlive-latex-extra \
                  texlive-fonts-recommended poppler-utils python3-mpmath
# What `make check` needs on top: pandas and gnuplot, the readers its loader tests use, mpmath for
# the regenerated coverage sequences, and the figures' font (Helvetica is URW's Nimbus Sans here),
# with which gnuplot redraws the README's figure byte for byte; R, whose read.csv opens rre's CSV.
CHECK_PACKAGES := python3-pandas python3-mpmath gnuplot-nox fonts-urw-base35 r-base-core
# What `make check-report` needs: a real browser to render rre --report, and gnuplot for its plot.
REPORT_PACKAGES := chromium gnuplot-nox
# The goals that need the report's packages, and those that need the checks'; every goal needs the
# build's.
PAPER_GOALS := paper deterministic figures $(FIGURES)/% paper/main.pdf readme deps
CHECK_GOALS := check check-regen check-loaders deps
REPORT_GOALS := check-report

# One stamp per set of packages that the goals on the command line need together: the packages of
# a run are checked, and installed, by ONE apt-get run before anything else (never two at once;
# make runs the recipes of included makefiles in parallel). The lock keeps two make runs from
# installing at the same time; under it, dpkg-query is asked again, so that the second run finds
# what the first installed.
goals         := $(or $(MAKECMDGOALS),$(.DEFAULT_GOAL))
DEPS_SETS     := build $(if $(filter $(PAPER_GOALS),$(goals)),paper) $(if $(filter $(CHECK_GOALS),$(goals)),check) \
                 $(if $(filter $(REPORT_GOALS),$(goals)),report)
DEPS_PACKAGES := $(sort $(BUILD_PACKAGES) $(if $(filter paper,$(DEPS_SETS)),$(PAPER_PACKAGES)) \
                   $(if $(filter check,$(DEPS_SETS)),$(CHECK_PACKAGES)) $(if $(filter report,$(DEPS_SETS)),$(REPORT_PACKAGES)))
DEPS          := $(STAMPS)/deps-$(subst $(space),+,$(strip $(DEPS_SETS)))
DEPS_LOCK     := flock 9

# $(call install_missing,PACKAGES): installs the packages dpkg does not list as installed, with
# one apt-get run when root, else stops with one message naming them. Never prompts (no stdin in
# CI); waits for another apt run's lock rather than failing.
define install_missing
{ $(or $(DEPS_LOCK),:); \
missing=$$(for p in $(1); do \
    dpkg-query -W -f='$${Status}\n' "$$p" 2>/dev/null | grep -qx 'install ok installed' || echo "$$p"; \
  done | tr '\n' ' '); \
if [ -n "$$missing" ]; then \
  if [ "$$(id -u)" = 0 ]; then \
    echo "make: installing missing Debian packages: $$missing"; \
    apt-get update </dev/null; \
    DEBIAN_FRONTEND=noninteractive apt-get install -y -o DPkg::Lock::Timeout=600 $$missing </dev/null; \
  else \
    echo "make: missing Debian packages: $$missing-- install them as root: apt-get install -y $$missing" >&2; \
    exit 1; \
  fi; \
fi; } 9> $(STAMPS)/.deps-lock
endef

# The stamp is a makefile that this Makefile includes: make brings it up to date (checks and
# installs) before it builds anything else. The check runs again only when this Makefile changes
# (the package lists live here) or the stamp is gone (make clean).
$(STAMPS)/deps-%: Makefile
	@mkdir -p $(@D)
	@$(call install_missing,$(DEPS_PACKAGES))
	@echo "# Debian packages checked: $(DEPS_PACKAGES)" > $@

# PREBUILT=yes: the programs exist already (check-regen's run in build/regen/ uses the main
# tree's build): no package check, no cmake.
PREBUILT :=
NO_DEPS_GOALS := clean help
ifeq ($(PREBUILT),)
ifneq ($(filter-out $(NO_DEPS_GOALS),$(goals)),)
include $(DEPS)
endif
else
DEPS :=
endif

# ==== 2. Build: CMake in build/, programs in build/bin/ ===========================================

SOLVER_BUILT   := $(STAMPS)/solver-built
PROGRAMS_BUILT := $(STAMPS)/programs-built
BUILT          := $(STAMPS)/built

# The C++ and CMake sources, every one in the tree (git's list of tracked and new files where there
# is one, else every such file outside the build trees): a build stamp is out of date when one is
# newer. cmake --build then decides what to recompile.
SOURCE_PATTERNS := '*.cpp' '*.hpp' '*.h' '*.in' '*.cmake' CMakeLists.txt '*/CMakeLists.txt'
ifeq ($(PREBUILT),)
SOURCES := $(shell { git ls-files --cached --others --exclude-standard -- $(SOURCE_PATTERNS) 2>/dev/null \
             || find . \( -path ./.git -o -path './$(BUILD)*' -o -path ./$(DATA) \) -prune -o -type f \
                  \( $(patsubst %,-name % -o,$(SOURCE_PATTERNS)) -false \) -print; } | sed 's|^\./||' | LC_ALL=C sort -u)
endif

ifeq ($(PREBUILT),)
# The C++ build is to this Makefile what a sub-make is: its recipe lines are `+` lines, which make
# -n and make -q run too, so that they bring the programs up to date and then say what of the
# pipeline would run.
$(BUILD)/CMakeCache.txt: | $(DEPS)
	+@mkdir -p $(BUILD) && $(BUILD_LOCK) $(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(CMAKE_BUILD_TYPE)

# $(call cmake_build,DIR[,TARGET]): cmake's own make joins this make's job server (`+`), so the
# build uses every core. It gets this make's job flags and nothing else (not -n, not -q), under
# a lock: never two cmake builds in one tree at once, not even from two make runs.
cmake_build = MAKEFLAGS='$(filter -j% --jobserver-auth=% --jobserver-fds=%,$(MAKEFLAGS))' \
  $(call BUILD_LOCK,$(1)) $(CMAKE) --build $(1)$(if $(2), --target $(2)) -- --no-print-directory

$(SOLVER_BUILT): $(BUILD)/CMakeCache.txt $(SOURCES)
	+@$(call cmake_build,$(BUILD),solver)
	+@mkdir -p $(@D) && touch $@

$(PROGRAMS_BUILT): $(SOLVER_BUILT) $(SOURCES)
	+@$(call cmake_build,$(BUILD),pipeline_programs)
	+@for p in $(PIPELINE_PROGRAMS); do [ -x "$$p" ] || { \
	  echo "make: the build did not produce $$p (is it in CMakeLists.txt's pipeline_programs?)" >&2; \
	  exit 1; }; done; touch $@

$(BUILT): $(BUILD)/CMakeCache.txt $(SOURCES)
	+@$(call cmake_build,$(BUILD))
	+@touch $@

# After a build stamp, make re-reads each program's time stamp: a program the build left alone
# reruns nothing. The recipe is an empty `+` line, not none: make -n and make -q then re-read the
# time stamp too, instead of taking every program for new.
$(SOLVER): $(SOLVER_BUILT) ; @+
$(PIPELINE_PROGRAMS): $(PROGRAMS_BUILT) ; @+
else
$(SOLVER) $(PIPELINE_PROGRAMS):
	@test -x $@ || { echo "make: PREBUILT=yes but $@ is missing (run make build first)" >&2; exit 1; }
endif

# ==== 3. The paper's solver runs: data/solver/ ====================================================

# $(call solver_run,TARGET,ARGUMENTS[,PROGRAM[,TIMING]]): TARGET is the levels file
# `PROGRAM ARGUMENTS` writes; PROGRAM is the solver (the default), or the exact-arithmetic
# reference. With TIMING the same run also writes the CPU seconds of each level there
# (--timing; machine-dependent, under data/timing/): Table 2 and the work-precision charts come
# from the pipeline's own runs, nothing is solved twice.
define solver_run
$(1) $(4) &: $(or $(3),$(SOLVER))
	@mkdir -p $(dir $(1)) $(dir $(4))
	$(or $(3),$(SOLVER)) $(2) -o $(1)$(if $(4), --timing $(4))
endef

# data/solver/caseN_cubic.txt (columns Np h psi_mid psi_mean exact_mid exact_mean) and the CPU
# seconds of its levels, data/timing/solver_caseN_float128.txt. Case III first: its run is the
# longest job, and make -j starts jobs in this order.
SOLVER_FILES := $(foreach c,$(LONGEST_CASE) $(filter-out $(LONGEST_CASE),$(CASES)),$(call solver_file,$(c)))
$(foreach c,$(CASES),$(eval $(call solver_run,$(call solver_file,$(c)),\
  --case $(ROMAN_$(c)) --kernel $(SOLVE_KERNEL) --levels $(LEVELS_$(c)) --precision float128,,\
  $(call solver_timing,$(c),float128))))

# The two kernels' systems, compared entry by entry and bit for bit at every level of the three
# cases (assembly only): the program fails unless every entry is identical.
KERNEL_IDENTITY_FILE := $(DATA)/solver/kernel_identity.txt
$(KERNEL_IDENTITY_FILE): $(KERNEL_IDENTITY)
	@mkdir -p $(@D)
	$(KERNEL_IDENTITY) --kernels $(subst $(space),$(comma),$(KERNELS)) --steady-levels $(LEVELS_1) \
	  --unsteady-levels $(LEVELS_3) --precision float128 -o $@

# ==== 4. RRE runs: data/rre/ ======================================================================

# $(call rre_run,TARGET,LEVELS_FILE,ARGUMENTS): TARGET is `rre LEVELS_FILE ARGUMENTS`.
define rre_run
$(1): $(2) $(RRE)
	@mkdir -p $$(@D)
	$(RRE) $(2) $(3) -o $$@
endef

# data/rre/caseN_KERNEL_VAR_ORDERS.txt: rre of psi_VAR with known (Eq. 33) or apparent (Eq. 35-36)
# orders, with the analytical value from the levels file (|E|, p_E).
RRE_FILES := $(foreach c,$(CASES),$(foreach v,$(VARS),$(foreach o,$(ORDERS),$(call rre_file,$(c),$(v),$(o)))))
$(foreach c,$(CASES),$(foreach v,$(VARS),$(foreach o,$(ORDERS),$(eval $(call rre_run,\
  $(call rre_file,$(c),$(v),$(o)),$(call solver_file,$(c)),\
  --var psi_$(v) --orders $(o) --exact-column exact_$(v))))))

# ==== 5. The exact-arithmetic reference: data/reference/ =========================================
# The same discrete scheme in exact arithmetic: closed forms of the discrete solutions (420-bit MPFR,
# 100 digits; reference/README.md), and their RRE in 100 digits, the scheme's own discretization
# error in every cell, without round-off. The ledger's `exact` column.

REFERENCE_FILES := $(foreach c,$(CASES),$(call reference_file,$(c)))
$(foreach c,$(CASES),$(eval $(call solver_run,$(call reference_file,$(c)),\
  --case $(ROMAN_$(c)) --levels $(LEVELS_$(c)),$(REFERENCE))))
REFERENCE_RRE_FILES := $(foreach c,$(CASES),$(foreach v,$(VARS),$(foreach o,$(ORDERS),$(call reference_rre_file,$(c),$(v),$(o)))))
$(foreach c,$(CASES),$(foreach v,$(VARS),$(foreach o,$(ORDERS),$(eval $(call rre_run,\
  $(call reference_rre_file,$(c),$(v),$(o)),$(call reference_file,$(c)),\
  --var psi_$(v) --orders $(o) --exact-column exact_$(v))))))

# ==== 6. Tables: paper/tables/tableN.txt (text twin) and tableN.tex (booktabs) ======================
# The generators take each input as KEY=FILE (paper/README.md): --rre CASE:VAR:ORDERS=FILE ours,
# --exact-rre the same in exact arithmetic, --levels CASE=FILE and --exact-levels the levels files.

DET_TABLES  := $(foreach n,1 3 4 5,$(TABLES)/table$(n).txt $(TABLES)/table$(n).tex)
TIME_TABLES := $(TABLES)/table2.txt $(TABLES)/table2.tex

# $(call three_way_options,CASES,VARS,ORDERS): the --rre/--exact-rre options, three_way_files their
# files; $(call levels_options,CASES) and levels_files: the --levels/--exact-levels ones.
three_way_options = $(foreach c,$(1),$(foreach v,$(2),$(foreach o,$(3),\
  --rre $(ROMAN_$(c)):$(v):$(o)=$(call rre_file,$(c),$(v),$(o)) \
  --exact-rre $(ROMAN_$(c)):$(v):$(o)=$(call reference_rre_file,$(c),$(v),$(o)))))
three_way_files = $(foreach c,$(1),$(foreach v,$(2),$(foreach o,$(3),\
  $(call rre_file,$(c),$(v),$(o)) $(call reference_rre_file,$(c),$(v),$(o)))))
levels_options = $(foreach c,$(1),--levels $(ROMAN_$(c))=$(call solver_file,$(c)) \
  --exact-levels $(ROMAN_$(c))=$(call reference_file,$(c)))
levels_files = $(foreach c,$(1),$(call solver_file,$(c)) $(call reference_file,$(c)))

# In a grouped rule, $@ is whichever of its targets make asked for: $(basename $@) names the pair.
$(TABLES)/table1.txt $(TABLES)/table1.tex &: $(TABLE1) $(call rre_file,1,mid,known)
	@mkdir -p $(@D)
	$(TABLE1) --rre $(word 2,$^) --txt $(basename $@).txt --tex $(basename $@).tex

$(TABLES)/table3.txt $(TABLES)/table3.tex &: $(TABLE3) $(call three_way_files,2,mean,$(ORDERS)) $(call levels_files,2)
	@mkdir -p $(@D)
	$(TABLE3) $(call three_way_options,2,mean,apparent known) $(call levels_options,2) \
	  --txt $(basename $@).txt --tex $(basename $@).tex

$(TABLES)/table4.txt $(TABLES)/table4.tex &: $(TABLE4) $(call three_way_files,$(CASES),$(VARS),$(ORDERS)) \
                                             $(call levels_files,$(CASES))
	@mkdir -p $(@D)
	$(TABLE4) $(call three_way_options,$(CASES),$(VARS),$(ORDERS)) $(call levels_options,$(CASES)) \
	  --txt $(basename $@).txt --tex $(basename $@).tex

$(TABLES)/table5.txt $(TABLES)/table5.tex &: $(TABLE5) $(call three_way_files,$(CASES),mid,known) \
                                             $(call levels_files,$(CASES))
	@mkdir -p $(@D)
	$(TABLE5) $(call three_way_options,$(CASES),mid,known) $(call levels_options,$(CASES)) \
	  --require $(TABLE5_REQUIRE) --txt $(basename $@).txt --tex $(basename $@).tex

# Fig. 15's data: at each m, the level that decides the order criterion, ours beside exact.
$(TABLES)/fig15_best_orders.txt: $(BEST_ORDERS) $(call three_way_files,3,$(VARS),known) $(call levels_files,3)
	@mkdir -p $(@D)
	$(BEST_ORDERS) $(call three_way_options,3,$(VARS),known) $(call levels_options,3) -o $@

# The reproduction ledger: every number the paper prints, beside ours and the exact-arithmetic
# value, with a verdict; in text, LaTeX, the report's summary and the Table 1 verdict grid; each set's
# verdict at fixed tolerances; the paper's own p_E from its printed errors.
LEDGER_OUTPUTS := $(TABLES)/ledger.txt $(TABLES)/ledger.tex $(TABLES)/ledger_sets.tex $(TABLES)/ledger_summary.tex \
                  $(TABLES)/fig_ledger_table1.txt \
                  $(TABLES)/ledger_sensitivity.txt $(TABLES)/ledger_sensitivity.tex $(TABLES)/paper_orders.txt \
                  $(TABLES)/paper_orders.tex
$(LEDGER_OUTPUTS) &: $(LEDGER) paper/paper_values.txt $(call three_way_files,$(CASES),$(VARS),$(ORDERS)) \
                     $(call levels_files,$(CASES))
	@mkdir -p $(@D)
	$(LEDGER) --paper paper/paper_values.txt $(call three_way_options,$(CASES),$(VARS),$(ORDERS)) \
	  $(call levels_options,$(CASES)) --txt $(TABLES)/ledger.txt --tex $(TABLES)/ledger.tex --sets-tex $(TABLES)/ledger_sets.tex \
	  --summary $(TABLES)/ledger_summary.tex --grid $(TABLES)/fig_ledger_table1.txt \
	  --sensitivity $(TABLES)/ledger_sensitivity.txt --sensitivity-tex $(TABLES)/ledger_sensitivity.tex \
	  --paper-orders $(TABLES)/paper_orders.txt --paper-orders-tex $(TABLES)/paper_orders.tex

# The GSL cross-checks (double precision, independent of our numerics): the program exits 1 when a
# check fails, after writing the table whose FAIL rows say which.
CROSSCHECK_LEVELS := $(foreach c,$(CASES),$(call solver_file,$(c)))
$(TABLES)/gsl_crosscheck.txt $(TABLES)/gsl_crosscheck.tex &: $(CROSSCHECK) $(SOLVER) $(RRE) $(CROSSCHECK_LEVELS)
	@mkdir -p $(@D) $(SCRATCH)
	work=$$(mktemp -d $(SCRATCH)/crosscheck.XXXXXX) && trap 'rm -rf "$$work"' EXIT && \
	$(CROSSCHECK) --solver $(SOLVER) --rre $(RRE) --work "$$work" \
	  $(foreach c,$(CASES),--levels-file $(ROMAN_$(c)):$(SOLVE_KERNEL):$(call solver_file,$(c))) \
	  --txt $(basename $@).txt --tex $(basename $@).tex

# The paper's headline claims as the ledger judges them: the README's first screen quotes it.
$(TABLES)/headline.txt: $(SCRIPTS)/headline.sh $(TABLES)/ledger.txt
	bash $(SCRIPTS)/headline.sh $(TABLES)/ledger.txt $@

# rre on a user's levels (a Heun ODE solver written in double, from the coverage suite): the
# README's sample of what rre --best says about data it was not written for.
$(eval $(call rre_run,$(DATA)/examples/heun_logistic_best.txt,$(COVERAGE)/data/heun_logistic_double.txt,\
  --best --var value --p0 2 --dp 1))

# $(call numbers_file,TARGET,SPEC[,TEMPLATE]): TARGET is `numbers --spec SPEC`, the \Num{KEY}
# definitions the report's text quotes (followed by TEMPLATE's text, which quotes them). Every file
# the spec names (data:PATH, tables:PATH) is bound to its place here, read from the spec itself so
# that the list cannot go stale.
HASH := \#
spec_names = $(sort $(filter data:% tables:%,$(shell grep -v '^[[:space:]]*$(HASH)' $(1) 2>/dev/null)))
spec_file = $(patsubst data:%,$(DATA)/%,$(patsubst tables:%,$(TABLES)/%,$(1)))
define numbers_file
$(1): $(NUMBERS) $(2) $(3) paper/paper_values.txt $(foreach n,$(call spec_names,$(2)),$(call spec_file,$(n)))
	@mkdir -p $$(@D)
	$(NUMBERS) --spec $(2) --paper paper/paper_values.txt \
	  $(foreach n,$(call spec_names,$(2)),--input $(n)=$(call spec_file,$(n))) $(if $(3),--template $(3)) -o $$@
endef
$(eval $(call numbers_file,$(TABLES)/numbers.tex,paper/numbers_spec.txt))
# The report's sentence on the two kernels, from the kernel-identity check.
$(eval $(call numbers_file,$(TABLES)/kernel_identity.tex,paper/kernel_identity_spec.txt,paper/kernel_identity.tex.in))

REPORT_TABLES := $(LEDGER_OUTPUTS) $(TABLES)/kernel_identity.tex $(TABLES)/headline.txt $(DATA)/examples/heun_logistic_best.txt $(TABLES)/numbers.tex $(TABLES)/fig15_best_orders.txt \
                 $(TABLES)/gsl_crosscheck.txt $(TABLES)/gsl_crosscheck.tex

# ==== 7. Failure studies: data/studies/ (studies/README.md) ======================================
# Each study runs only the levels and precisions its figure needs.

# rre outputs of the studies: known orders p_m = 2, 4, 6, ... with the exact value, unless a rule
# says otherwise.
$(STUDIES)/%_mid_known.txt: $(STUDIES)/%.txt $(RRE)
	$(RRE) $< --var psi_mid --exact-column exact_mid -o $@

# ---- Study 1: precision ---------------------------------------------------------------------------
# Case I and II psi(1/2) on N_p = 8 .. 65536 in double, long double, 50 and 100 digits; case III on
# N_p = 8 .. 4096 (its cost grows like N_p^2) in double, long double and 100 digits. binary128 is
# the paper's run, data/solver/caseN_cubic.txt.
ST1            := $(STUDIES)/precision
ST1_PRECISIONS_1 := double long-double 50 100
ST1_PRECISIONS_2 := double long-double 50 100
ST1_PRECISIONS_3 := double long-double 100
ST1_LEVELS_1   := 3:16
ST1_LEVELS_2   := 3:16
ST1_LEVELS_3   := 3:12
ST1_ALL_PRECISIONS := double long-double float128 50 100
# Table 1 cells classified: the paper's printed |E| below this (every cell above 1e-26
# reproduces); discretization error when within 25 % of the 100-digit |E|, noise beyond a factor 10.
ST1_BELOW      := 1e-26
ST1_CLOSE      := 0.25
ST1_FAR        := 10

ST1_LEVELS_FILES := $(foreach c,$(CASES),$(foreach p,$(ST1_PRECISIONS_$(c)),$(ST1)/case$(c)_$(p).txt))
ST1_RRE_FILES    := $(patsubst %.txt,%_mid_known.txt,$(ST1_LEVELS_FILES))
# The triangle of case C in precision P: ours, or the paper's binary128 run.
st1_rre = $(if $(filter float128,$(2)),$(call rre_file,$(1),mid,known),$(ST1)/case$(1)_$(2)_mid_known.txt)
st1_precisions = $(filter $(ST1_PRECISIONS_$(1)) float128,$(ST1_ALL_PRECISIONS))
st1_inputs = $(foreach p,$(call st1_precisions,$(1)),$(call st1_rre,$(1),$(p)))
st1_labelled = $(foreach p,$(call st1_precisions,$(1)),$(2)$(p)=$(call st1_rre,$(1),$(p)))

$(foreach c,$(CASES),$(foreach p,$(ST1_PRECISIONS_$(c)),$(eval $(call solver_run,$(ST1)/case$(c)_$(p).txt,\
  --case $(ROMAN_$(c)) --kernel $(SOLVE_KERNEL) --levels $(ST1_LEVELS_$(c)) --precision $(p),,$(call solver_timing,$(c),$(p))))))

ST1_SUMMARIES := $(ST1)/summary.txt $(foreach c,$(CASES),$(ST1)/floors_case$(c).txt $(ST1)/orders_case$(c).txt) \
                 $(ST1)/table1_cells.txt $(ST1)/table1_summary.txt

$(ST1)/summary.txt: $(STUDY_SUMMARY) $(foreach c,$(CASES),$(call st1_inputs,$(c)))
	$(STUDY_SUMMARY) triangles --p0 2 --dp 2 -o $@ $(foreach c,$(CASES),$(call st1_labelled,$(c),c$(c)-))

define st1_case_rules
$(ST1)/floors_case$(1).txt: $(STUDY_SUMMARY) $(call st1_inputs,$(1))
	$(STUDY_SUMMARY) floors -o $$@ $(call st1_labelled,$(1),)

$(ST1)/orders_case$(1).txt: $(STUDY_SUMMARY) $(call st1_inputs,$(1))
	$(STUDY_SUMMARY) orders --p0 2 --dp 2 -o $$@ $(call st1_labelled,$(1),)
endef
$(foreach c,$(CASES),$(eval $(call st1_case_rules,$(c))))

# the cells of the paper's Table 1 that are discretization error, input by failure_studies.tex
$(ST1)/table1_cells.txt $(ST1)/table1_summary.txt $(TABLES)/failure_studies_table1.tex &: $(STUDY_SUMMARY) \
    paper/paper_values.txt $(ST1)/case1_100_mid_known.txt $(call rre_file,1,mid,known)
	@mkdir -p $(ST1) $(TABLES)
	$(STUDY_SUMMARY) table1 --paper paper/paper_values.txt --reference $(ST1)/case1_100_mid_known.txt \
	  --ours $(call rre_file,1,mid,known) --below $(ST1_BELOW) --close $(ST1_CLOSE) --far $(ST1_FAR) \
	  -o $(ST1)/table1_cells.txt --summary $(ST1)/table1_summary.txt --latex $(TABLES)/failure_studies_table1.tex

ST1_DATA := $(ST1_LEVELS_FILES) $(ST1_RRE_FILES) $(ST1_SUMMARIES)

# ---- Study 2: wrong orders in known-order RRE -----------------------------------------------------
# The paper's binary128 levels of cases I and II, extrapolated with p_m = 1, 2, 3, ... and
# p_m = 2, 3, 4, ...; the right orders and the apparent ones are the paper's rre outputs.
ST2          := $(STUDIES)/orders
ST2_VARIANTS := p1d1 p2d1
ST2_P0_p1d1 := 1
ST2_DP_p1d1 := 1
ST2_P0_p2d1 := 2
ST2_DP_p2d1 := 1
ST2_P0_known := 2
ST2_DP_known := 2
ST2_P0_apparent := 2
ST2_DP_apparent := 2
ST2_LEVEL    := 4096

ST2_RRE_FILES := $(foreach c,$(STEADY_CASES),$(foreach v,$(ST2_VARIANTS),$(ST2)/case$(c)_mid_$(v).txt))
$(foreach c,$(STEADY_CASES),$(foreach v,$(ST2_VARIANTS),$(eval $(call rre_run,$(ST2)/case$(c)_mid_$(v).txt,\
  $(call solver_file,$(c)),--var psi_mid --p0 $(ST2_P0_$(v)) --dp $(ST2_DP_$(v)) --exact-column exact_mid))))

# The triangle of case C for variant V: the paper's rre outputs for known and apparent orders.
st2_file = $(if $(filter known apparent,$(2)),$(call rre_file,$(1),mid,$(2)),$(ST2)/case$(1)_mid_$(2).txt)
st2_variants := known apparent $(ST2_VARIANTS)

define st2_case_rules
$(ST2)/level_case$(1).txt: $(STUDY_SUMMARY) $(foreach v,$(st2_variants),$(call st2_file,$(1),$(v)))
	$(STUDY_SUMMARY) level --Np $(ST2_LEVEL) -o $$@ $(foreach v,$(st2_variants),$(v)=$(call st2_file,$(1),$(v)))
endef
$(foreach c,$(STEADY_CASES),$(eval $(call st2_case_rules,$(c))))

# One summary per variant: each has its own a-priori orders.
define st2_summary_rule
$(ST2)/summary_case$(1)_$(2).txt: $(STUDY_SUMMARY) $(call st2_file,$(1),$(2))
	$(STUDY_SUMMARY) triangles --p0 $(ST2_P0_$(2)) --dp $(ST2_DP_$(2)) -o $$@ c$(1)-$(2)=$(call st2_file,$(1),$(2))
endef
$(foreach c,$(STEADY_CASES),$(foreach v,$(st2_variants),$(eval $(call st2_summary_rule,$(c),$(v)))))

ST2_DATA := $(ST2_RRE_FILES) $(foreach c,$(STEADY_CASES),$(ST2)/level_case$(c).txt \
              $(foreach v,$(st2_variants),$(ST2)/summary_case$(c)_$(v).txt))

# ---- Study 3: jittered particles ------------------------------------------------------------------
# Case I, cubic spline, binary128, N_p = 8 .. 16384; interior particles moved by A dx u, u uniform
# in [-1/2, 1/2), seed fixed. A = 0 is the paper's run.
ST3            := $(STUDIES)/jitter
ST3_AMPLITUDES := 0.01 0.1 0.3
ST3_LEVELS_FILES := $(foreach a,$(ST3_AMPLITUDES),$(ST3)/case1_jitter$(a).txt)
$(foreach a,$(ST3_AMPLITUDES),$(eval $(call solver_run,$(ST3)/case1_jitter$(a).txt,\
  --case I --kernel $(SOLVE_KERNEL) --levels 3:14 --precision float128 --jitter $(a) --seed 1)))

ST3_INPUTS := $(call rre_file,1,mid,known) $(ST3_LEVELS_FILES:.txt=_mid_known.txt)
ST3_LABELLED := A0=$(call rre_file,1,mid,known) \
                $(foreach a,$(ST3_AMPLITUDES),A$(a)=$(ST3)/case1_jitter$(a)_mid_known.txt)

$(ST3)/summary.txt: $(STUDY_SUMMARY) $(ST3_INPUTS)
	$(STUDY_SUMMARY) triangles --p0 2 --dp 2 -o $@ $(ST3_LABELLED)
$(ST3)/column0.txt: $(STUDY_SUMMARY) $(ST3_INPUTS)
	$(STUDY_SUMMARY) column --m 0 -o $@ $(ST3_LABELLED)

ST3_DATA := $(ST3_LEVELS_FILES) $(ST3_LEVELS_FILES:.txt=_mid_known.txt) $(ST3)/summary.txt $(ST3)/column0.txt

# ---- Study 4: wider kernels and k > 1 -------------------------------------------------------------
# Case I, binary128, N_p = 8 .. 16384: the quintic spline, Wendland C2 and the truncated Gaussian at
# h = dx, and the cubic and quartic splines at h = 2 dx; the field of the quintic spline at three
# levels shows where its error comes from. The cubic spline at h = dx is the paper's run.
ST4          := $(STUDIES)/kernels
ST4_RUNS     := quintic_K1 wendland-c2_K1 gaussian_K1 cubic_K2 quartic_K2
ST4_FIELD_LEVELS := 6 7 8
st4_kernel = $(firstword $(subst _K, ,$(1)))
st4_ratio  = $(lastword $(subst _K, ,$(1)))
st4_ratio_option = $(if $(filter 1,$(call st4_ratio,$(1))),,--smoothing-ratio $(call st4_ratio,$(1)))
ST4_LEVELS_FILES := $(foreach r,$(ST4_RUNS),$(ST4)/case1_$(r).txt)
ST4_FIELD_FILES  := $(foreach g,$(ST4_FIELD_LEVELS),$(ST4)/field_quintic_$(g).txt)
$(foreach r,$(ST4_RUNS),$(eval $(call solver_run,$(ST4)/case1_$(r).txt,\
  --case I --kernel $(call st4_kernel,$(r)) --levels 3:14 --precision float128 $(call st4_ratio_option,$(r)))))
$(foreach g,$(ST4_FIELD_LEVELS),$(eval $(call solver_run,$(ST4)/field_quintic_$(g).txt,\
  --case I --kernel quintic --levels $(g):$(g) --precision float128 --field)))

ST4_INPUTS := $(call rre_file,1,mid,known) $(ST4_LEVELS_FILES:.txt=_mid_known.txt)
ST4_LABELLED := cubic_K1=$(call rre_file,1,mid,known) \
                $(foreach r,$(ST4_RUNS),$(r)=$(ST4)/case1_$(r)_mid_known.txt)

$(ST4)/summary.txt: $(STUDY_SUMMARY) $(ST4_INPUTS)
	$(STUDY_SUMMARY) triangles --p0 2 --dp 2 -o $@ $(ST4_LABELLED)
$(ST4)/column0.txt: $(STUDY_SUMMARY) $(ST4_INPUTS)
	$(STUDY_SUMMARY) column --m 0 -o $@ $(ST4_LABELLED)

ST4_DATA := $(ST4_LEVELS_FILES) $(ST4_LEVELS_FILES:.txt=_mid_known.txt) $(ST4_FIELD_FILES) \
            $(ST4)/summary.txt $(ST4)/column0.txt

# ---- Study 5: case III with a fixed time step -----------------------------------------------------
# binary128, N_p = 8 .. 2048, dt = 1/64 and 1/1024 (N_t = 64, 1024 steps at every level) instead of
# dt = h; the paper's dt = h run is data/solver/case3_cubic.txt. --dt takes the decimal of 1/N_t.
ST5          := $(STUDIES)/fixed_dt
ST5_STEPS    := 64 1024
ST5_DT_64    := 0.015625
ST5_DT_1024  := 0.0009765625
ST5_LEVELS_FILES := $(foreach n,$(ST5_STEPS),$(ST5)/case3_dt$(n).txt)
$(foreach n,$(ST5_STEPS),$(eval $(call solver_run,$(ST5)/case3_dt$(n).txt,\
  --case III --kernel $(SOLVE_KERNEL) --levels 3:11 --precision float128 --dt $(ST5_DT_$(n)))))

$(ST5)/cn_floor_dt%.txt: $(STUDY_SUMMARY)
	@mkdir -p $(@D)
	$(STUDY_SUMMARY) cn-floor --steps $* -o $@

ST5_INPUTS := $(call rre_file,3,mid,known) $(ST5_LEVELS_FILES:.txt=_mid_known.txt)
$(ST5)/summary.txt: $(STUDY_SUMMARY) $(ST5_INPUTS)
	$(STUDY_SUMMARY) triangles --p0 2 --dp 2 -o $@ dt_h=$(call rre_file,3,mid,known) \
	  $(foreach n,$(ST5_STEPS),dt$(n)=$(ST5)/case3_dt$(n)_mid_known.txt)

# rre --best on the dt = 1/64 levels: the uncertainty it reports beside the true error
$(eval $(call rre_run,$(ST5)/case3_dt64_best.txt,$(ST5)/case3_dt64.txt,--best --var psi_mid --exact-column exact_mid))

ST5_DATA := $(ST5_LEVELS_FILES) $(ST5_LEVELS_FILES:.txt=_mid_known.txt) \
            $(foreach n,$(ST5_STEPS),$(ST5)/cn_floor_dt$(n).txt) $(ST5)/summary.txt $(ST5)/case3_dt64_best.txt

# ---- Study 6: Crank-Nicolson on a step ------------------------------------------------------------
# Case III with psi(x, 0) a step (1 on |x - 1/2| < 1/4), binary128, N_p = 8 .. 2048, dt = h (the
# paper's step) and dt = h/4; the smooth initial value at dt = h is the paper's run.
ST6          := $(STUDIES)/step
ST6_RATIOS   := 1 4
st6_ratio_option = $(if $(filter 1,$(1)),,--time-steps-per-h $(1))
ST6_LEVELS_FILES := $(foreach r,$(ST6_RATIOS),$(ST6)/case3_step_R$(r).txt)
$(foreach r,$(ST6_RATIOS),$(eval $(call solver_run,$(ST6)/case3_step_R$(r).txt,\
  --case III --kernel $(SOLVE_KERNEL) --levels 3:11 --precision float128 --initial step $(call st6_ratio_option,$(r)))))

ST6_INPUTS := $(call rre_file,3,mid,known) $(ST6_LEVELS_FILES:.txt=_mid_known.txt)
$(ST6)/summary.txt: $(STUDY_SUMMARY) $(ST6_INPUTS)
	$(STUDY_SUMMARY) triangles --p0 2 --dp 2 -o $@ sine=$(call rre_file,3,mid,known) \
	  $(foreach r,$(ST6_RATIOS),step_R$(r)=$(ST6)/case3_step_R$(r)_mid_known.txt)

ST6_DATA := $(ST6_LEVELS_FILES) $(ST6_LEVELS_FILES:.txt=_mid_known.txt) $(ST6)/summary.txt

# ---- The report's section: paper/tables/failure_studies.tex --------------------------------------
# The numbers (studies/studies_numbers.txt) followed by the text of studies/failure_studies.tex.in,
# which quotes them as \Num{KEY} and never types one.
STUDIES_DATA := $(ST1_DATA) $(ST2_DATA) $(ST3_DATA) $(ST4_DATA) $(ST5_DATA) $(ST6_DATA)

$(eval $(call numbers_file,$(TABLES)/failure_studies.tex,studies/studies_numbers.txt,studies/failure_studies.tex.in))

STUDIES_TABLES := $(TABLES)/failure_studies.tex $(TABLES)/failure_studies_table1.tex

# ==== 8. The coverage benchmark of rre's error bar (rre/coverage/README.md) ======================
# Sequences with known limits, written by an independent generator (mpmath at 90 digits), and the
# table of rre --best and --lsq on them: |E| against U for every sequence. `make check` holds the
# targets (CTest rre_coverage_targets).
COVERAGE_DATA  := $(COVERAGE)/data/sequences.txt
COVERAGE_TABLE := $(COVERAGE)/coverage.txt
PYTHON         := /usr/bin/python3

# The generator writes every sequence file beside the manifest sequences.txt, which stands for them;
# a rule that reads one sequence file names it here, so that make knows where it comes from.
$(COVERAGE_DATA): $(COVERAGE)/generate.py
	$(PYTHON) $(COVERAGE)/generate.py $(COVERAGE)/data
$(COVERAGE)/data/heun_logistic_double.txt: $(COVERAGE_DATA) ; @+

$(COVERAGE_TABLE) $(TABLES)/rre_coverage.tex &: $(RRE_COVERAGE) $(COVERAGE_DATA)
	$(RRE_COVERAGE) --data $(COVERAGE)/data -o $(COVERAGE_TABLE) --tex $(TABLES)/rre_coverage.tex

# ==== 9. Timings: Table 2 and the work-precision charts (data/timing/, not committed) =============
# Machine-dependent: process CPU time, medians of repeats; the load average is recorded with them.
# Nothing here is in `deterministic`.

# The work-precision data: for every run that has a timing file (the paper's binary128 runs and
# study 1's runs in the other precisions), |E| against CPU seconds for plain refinement and RRE
# (the RRE's own cost measured in-process), the cost-to-target table and the report's section.
WP_RUNS   := $(foreach c,$(CASES),$(foreach p,$(call st1_precisions,$(c)),$(c):$(p)))
wp_levels = $(if $(filter float128,$(2)),$(call solver_file,$(1)),$(ST1)/case$(1)_$(2).txt)
wp_pair   = $(call wp_levels,$(word 1,$(subst :, ,$(1))),$(word 2,$(subst :, ,$(1))))=$(call \
              solver_timing,$(word 1,$(subst :, ,$(1))),$(word 2,$(subst :, ,$(1))))
WP_POINTS := $(TIMING)/work_precision.txt
WP_RRE    := $(TIMING)/rre_timing.txt
WP_COSTS  := $(TIMING)/work_precision_costs.txt
WP_TEX    := $(TABLES)/work_precision.tex
# Every machine-dependent output: never committed, never compared.
MACHINE_DEPENDENT := $(foreach r,$(WP_RUNS),$(call solver_timing,$(word 1,$(subst :, ,$(r))),$(word 2,$(subst :, ,$(r))))) \
                     $(WP_POINTS) $(WP_RRE) $(WP_COSTS) $(WP_TEX) $(TIME_TABLES)
$(WP_POINTS) $(WP_RRE) $(WP_COSTS) $(WP_TEX) &: $(WORK_PRECISION) $(subst =, ,$(foreach r,$(WP_RUNS),$(call wp_pair,$(r))))
	@mkdir -p $(TIMING) $(TABLES)
	$(WORK_PRECISION) $(foreach r,$(WP_RUNS),--run $(call wp_pair,$(r))) --points $(WP_POINTS) \
	  --rre-timing $(WP_RRE) --txt $(WP_COSTS) --tex $(WP_TEX)

# Table 2: the CPU seconds of case I's levels (binary128) and of its RRE.
$(TIME_TABLES) &: $(TABLE2) $(call solver_timing,1,float128) $(WP_RRE)
	$(TABLE2) --timing $(word 2,$^) --rre-timing $(word 3,$^) --txt $(basename $@).txt --tex $(basename $@).tex

# ==== 10. Figures: paper/figures/NAME.pdf (and .png on request) ====================================

# $(call figure,NAME,DATA...): paper/scripts/NAME.gp draws NAME from the data files, given in the
# order the script takes them (its header says what each is); it loads figlib.gp and the shared
# files listed in FIGURE_LIBS_NAME. The extension of the output picks the terminal. gnuplot writes
# a temporary file of a name of its own (two make runs in one clone never share one), renamed when
# it succeeded.
define figure
FIGURE_NAMES += $(1)
$(FIGURES)/$(1).pdf $(FIGURES)/$(1).png: $(SCRIPTS)/$(1).gp $(SCRIPTS)/figlib.gp $(FIGURE_LIBS_$(1)) $(2) | $(DEPS)
	@mkdir -p $$(@D)
	temp=$$$$(mktemp --suffix=.tmp$$(suffix $$@) $$(basename $$@).XXXXXX) && \
	  { $(GNUPLOT) -c $(SCRIPTS)/$(1).gp $(2) "$$$$temp" && chmod a+r "$$$$temp" && mv -f "$$$$temp" $$@ \
	    || { rm -f "$$$$temp"; exit 1; }; }
endef
FIGURE_NAMES :=

# Figures 3-14: |E| from the known-order RRE (Eq. 33); orders: (a) p_U of the apparent-order RRE
# (Eq. 35-36), (b) p_E of the known-order RRE.
FIG_ERROR  := fig03_case1_mid_error fig05_case2_mid_error fig07_case3_mid_error \
              fig09_case1_mean_error fig11_case2_mean_error fig13_case3_mean_error
FIG_ORDERS := fig04_case1_mid_orders fig06_case2_mid_orders fig08_case3_mid_orders \
              fig10_case1_mean_orders fig12_case2_mean_orders fig14_case3_mean_orders
# figNN_caseC_VAR_KIND: word 2 is caseC, word 3 is VAR
fig_rre = $(call rre_file,$(patsubst case%,%,$(word 2,$(subst _, ,$(1)))),$(word 3,$(subst _, ,$(1))),$(2))
$(foreach f,$(FIG_ERROR),$(eval FIGURE_LIBS_$(f) := $(SCRIPTS)/errorplot.gp))
$(foreach f,$(FIG_ORDERS),$(eval FIGURE_LIBS_$(f) := $(SCRIPTS)/ordersplot.gp))
$(foreach f,$(filter-out fig03_case1_mid_error,$(FIG_ERROR)),$(eval $(call figure,$(f),$(call fig_rre,$(f),known))))
# Fig. 3 draws the paper's own Table 1 values over ours.
$(eval $(call figure,fig03_case1_mid_error,$(call fig_rre,fig03_case1_mid_error,known) $(TABLES)/fig_ledger_table1.txt))
$(foreach f,$(FIG_ORDERS),$(eval $(call figure,$(f),$(call fig_rre,$(f),apparent) $(call fig_rre,$(f),known))))
$(eval $(call figure,fig15_case3_best_orders,$(TABLES)/fig15_best_orders.txt))
$(eval $(call figure,fig_ledger_table1,$(TABLES)/fig_ledger_table1.txt))
$(eval $(call figure,fig_coverage_ratios,$(COVERAGE_TABLE)))

# The failure studies' figures
$(eval $(call figure,fig_study1_precision,$(foreach c,$(CASES),$(ST1)/floors_case$(c).txt $(ST1)/orders_case$(c).txt)))
$(eval $(call figure,fig_study1_table1_cells,$(ST1)/table1_cells.txt))
$(eval $(call figure,fig_study2_wrong_orders,$(ST2)/level_case1.txt))
$(eval $(call figure,fig_study3_jitter,$(ST3)/column0.txt $(call rre_file,1,mid,known) \
  $(ST3)/case1_jitter0.1_mid_known.txt))
$(eval $(call figure,fig_study4_kernels,$(ST4)/column0.txt $(ST4_FIELD_FILES)))
$(eval $(call figure,fig_study5_fixed_dt,$(ST5)/case3_dt64_mid_known.txt $(ST5)/cn_floor_dt64.txt \
  $(ST5)/case3_dt1024_mid_known.txt $(ST5)/cn_floor_dt1024.txt $(call rre_file,3,mid,known)))
$(eval $(call figure,fig_study6_step,$(ST6)/case3_step_R1_mid_known.txt $(ST6)/case3_step_R4_mid_known.txt))

# The work-precision charts (timings)
$(foreach c,$(CASES),$(eval FIGURE_LIBS_fig_work_precision_case$(c) := $(SCRIPTS)/fig_work_precision_chart.gp))
$(foreach c,$(CASES),$(eval $(call figure,fig_work_precision_case$(c),$(WP_POINTS))))

FIGURES_PDF := $(foreach f,$(FIGURE_NAMES),$(FIGURES)/$(f).pdf)
FIGURES_PNG := $(foreach f,$(FIGURE_NAMES),$(FIGURES)/$(f).png)

# ==== 11. The report: paper/main.pdf =================================================================
# latexmk works in a scratch directory under build/ (its auxiliary files never touch the source
# tree), under a lock (two make runs in one clone take turns); the finished PDF is copied beside
# main.tex under a temporary name of its own and renamed. \TablesDir and \FiguresDir tell main.tex
# where the generated files are, as paths from paper/ (latexmk runs there), so that no directory
# above the clone, a name with a space in it say, reaches TeX.

LATEX_DIR := $(BUILD)/paper-latex
REPORT_INPUTS := $(FIGURES_PDF) $(DET_TABLES) $(TIME_TABLES) $(REPORT_TABLES) $(STUDIES_TABLES) $(WP_TEX) \
                 $(TABLES)/rre_coverage.tex

# The title page's commit, date and tool versions: rewritten only when they change.
BUILD_INFO := $(BUILD)/report/build_info.tex
# `+`: make -n and make -q run it too, and then ask of main.pdf whether the file changed.
$(BUILD_INFO): FORCE
	+@bash $(SCRIPTS)/build_info.sh $@
FORCE:

from_paper = $(shell realpath -m --relative-to=paper '$(1)')
paper/main.pdf: paper/main.tex $(REPORT_INPUTS) $(BUILD_INFO) | $(DEPS)
	@mkdir -p $(LATEX_DIR)
	flock $(LATEX_DIR).lock bash -c 'cd paper && $(LATEXMK) -pdf -interaction=nonstopmode -halt-on-error -quiet \
	  -outdir=$(call from_paper,$(LATEX_DIR)) -usepretex="\def\TablesDir{$(call from_paper,$(TABLES))}\def\FiguresDir{$(call \
	  from_paper,$(FIGURES))}\def\BuildInfoFile{$(call from_paper,$(BUILD_INFO))}" main.tex \
	  && temp=$$(mktemp main.XXXXXX.tmp.pdf) && cp -f $(call from_paper,$(LATEX_DIR))/main.pdf "$$temp" \
	  && chmod a+r "$$temp" && mv -f "$$temp" main.pdf'

# ==== 12. Goals ======================================================================================

.PHONY: all deps build data tables studies figures paper deterministic check check-ctest check-regen \
        check-readme check-loaders check-sanitize check-includes FORCE crosscheck hostile fuzz fuzz-build fuzz-replay readme bench clean help

all: build
build: $(BUILT)
deps: $(DEPS)
data: $(SOLVER_FILES) $(RRE_FILES)
tables: $(DET_TABLES) $(TIME_TABLES) $(REPORT_TABLES)
studies: $(STUDIES_DATA) $(STUDIES_TABLES)
figures: $(FIGURES_PDF)

# Every committed, machine-independent artifact: what `make check` regenerates and compares.
deterministic: $(SOLVER_FILES) $(KERNEL_IDENTITY_FILE) $(RRE_FILES) $(REFERENCE_FILES) $(REFERENCE_RRE_FILES) $(COVERAGE_DATA) \
               $(COVERAGE_TABLE) $(TABLES)/rre_coverage.tex $(DET_TABLES) $(REPORT_TABLES) $(STUDIES_DATA) $(STUDIES_TABLES)

paper: deterministic paper/main.pdf

# ==== 13. Checks ======================================================================================

check: check-ctest check-regen check-readme check-loaders fuzz-replay

check-ctest: $(BUILT)
	cd $(BUILD) && $(CTEST) $(CTEST_FLAGS)

# Regenerates every deterministic artifact from scratch in build/regen/, a copy of the sources
# without the committed artifacts, with the same relative paths and the programs of build/bin/,
# then compares it with the committed tree. The machine-dependent outputs (the timings, Table 2) are
# made there too, for check-loaders, and are not compared: whatever git ignores under data/ and
# paper/tables/, in either tree, is left out of the comparison.
# The sub-make finds the programs by a path relative to the copy (a clone's absolute path may hold a
# space, which make cannot take in a file name). Under make -n the copy is made too (`+`), so that
# the sub-make can say what it would regenerate.
COMMITTED_OUTPUTS := $(DATA) $(TABLES) $(COVERAGE)/data $(COVERAGE_TABLE)
README_FIGURE        := docs/figures/ledger_table1.png
README_FIGURE_SOURCE := $(FIGURES)/fig_ledger_table1.png
check-regen: $(BUILT)
	+@rm -rf $(REGEN) && mkdir -p $(REGEN) && \
	{ if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then git ls-files -z; \
	  else find . -path './$(BUILD)' -prune -o -type f -print0; fi; } \
	  | grep -zv '^\(\./\)\?\($(subst $(space),\|,$(COMMITTED_OUTPUTS))\)\(/\|$$\)' \
	  | xargs -0 cp --parents -t $(REGEN)
	+$(MAKE) -C $(REGEN) --no-print-directory PREBUILT=yes BUILD=$(shell realpath -m --relative-to='$(REGEN)' '$(BUILD)') \
	  SCRATCH=.scratch deterministic $(TIME_TABLES) $(WP_POINTS) $(README_FIGURE_SOURCE)
	{ find $(DATA) $(TABLES) -mindepth 1 \( -type d -printf '%p/\n' -o -printf '%p\n' \); \
	  cd $(REGEN) && find $(DATA) $(TABLES) -mindepth 1 \( -type d -printf '%p/\n' -o -printf '%p\n' \); } \
	  | { git check-ignore --no-index --stdin 2>/dev/null || true; } | sed 's|/$$||; s|.*/||' | sort -u > $(REGEN).exclude
	diff -r -X $(REGEN).exclude $(DATA) $(REGEN)/$(DATA)
	diff -r -X $(REGEN).exclude $(TABLES) $(REGEN)/$(TABLES)
	diff -r $(COVERAGE)/data $(REGEN)/$(COVERAGE)/data
	diff $(COVERAGE_TABLE) $(REGEN)/$(COVERAGE_TABLE)
	cmp $(README_FIGURE) $(REGEN)/$(README_FIGURE_SOURCE)
	@echo "check-regen: $(COMMITTED_OUTPUTS) $(README_FIGURE) regenerate byte-identically"

# Every text table loads in one call of the usual readers: pandas (column names and row count checked
# against the file's own lines) and gnuplot (a column read by its header name). pandas reads the
# regenerated tree, which holds the committed tables (check-regen compares them) and the timings.
LOADED_TABLES = $(sort $(wildcard $(addprefix $(REGEN)/,$(DATA)/solver/*.txt $(DATA)/rre/*.txt $(DATA)/reference/*.txt \
                  $(DATA)/reference/rre/*.txt $(STUDIES)/*/*.txt $(TIMING)/*.txt)) \
                  $(addprefix $(REGEN)/,$(foreach n,1 2 3 4 5,$(TABLES)/table$(n).txt) $(TABLES)/ledger.txt))
check-loaders: check-regen | $(DEPS)
	/usr/bin/python3 tests/loaders/load_tables.py $(LOADED_TABLES)
	bash tests/loaders/gnuplot_header.sh $(call rre_file,1,mid,known) abs_error
	bash tests/loaders/gnuplot_header.sh $(call rre_file,3,mid,apparent) p_U
	bash tests/loaders/rre_formats.sh $(RRE) $(call solver_file,1)

# rre --report rendered by headless Chromium (rre/tests/report_browser.sh): the page has its plot,
# its triangle grid and its numbers, and the screenshot is not blank. Not in `check`: Chromium is
# heavy; .ci/run runs it.
.PHONY: check-report
check-report: $(RRE) | $(DEPS)
	bash rre/tests/report_browser.sh $(RRE) $(call solver_file,1) $(SCRATCH)/report

# README.md quotes generated files verbatim between marker lines (paper/scripts/readme_quotes.sh
# says which lines); the quotes must match the committed files, which check-regen compares.
README_QUOTES := $(TABLES)/headline.txt $(TABLES)/table4.txt $(TABLES)/table5.txt $(TABLES)/ledger.txt \
                 $(TABLES)/ledger_sensitivity.txt $(TABLES)/paper_orders.txt $(DATA)/examples/heun_logistic_best.txt
check-readme:
	bash $(SCRIPTS)/readme_quotes.sh check README.md

# Refreshes the quotes and the figure of README.md (a maintainer's step after the results change):
# the figure is the PNG of fig_ledger_table1, committed under docs/figures/ (check-regen redraws and
# compares it).
readme: $(README_QUOTES) $(README_FIGURE_SOURCE)
	cp -f $(README_FIGURE_SOURCE) $(README_FIGURE)
	bash $(SCRIPTS)/readme_quotes.sh update README.md

# `make crosscheck`: rerun the GSL checks and show the table.
crosscheck: $(TABLES)/gsl_crosscheck.txt
	@cat $<

# The hostile-input CTests alone (label "hostile"; `make check` runs them with the rest).
hostile: $(BUILT)
	cd $(BUILD) && $(CTEST) -L hostile $(CTEST_FLAGS)

# libFuzzer on the levels-file parser (clang): `make fuzz` for FUZZ_TIME seconds; new inputs go to
# build-fuzz/corpus (not committed), crashes to build-fuzz/artifacts/; `make fuzz-replay` runs the
# committed corpus once through the fuzzing binary (ASan + UBSan).
FUZZ_BUILD := $(BUILD)-fuzz
FUZZ_TIME  := 20
fuzz-build: | $(DEPS)
	+@test -f $(FUZZ_BUILD)/CMakeCache.txt || $(CMAKE) -S fuzz -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++
	+@$(call cmake_build,$(FUZZ_BUILD))
fuzz: fuzz-build
	@mkdir -p $(FUZZ_BUILD)/corpus $(FUZZ_BUILD)/artifacts
	$(FUZZ_BUILD)/fuzz_levels -max_total_time=$(FUZZ_TIME) -print_final_stats=1 \
	  -artifact_prefix=$(FUZZ_BUILD)/artifacts/ $(FUZZ_BUILD)/corpus fuzz/corpus
fuzz-replay: fuzz-build
	$(FUZZ_BUILD)/fuzz_levels $(sort $(wildcard fuzz/corpus/*))

# The whole test suite built with -DSPH_SANITIZE=ON (ASan + UBSan, no recovery) in its own tree.
ASAN_BUILD := $(BUILD)-asan
check-sanitize: | $(DEPS)
	+@$(CMAKE) -S . -B $(ASAN_BUILD) -DSPH_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
	+@$(call cmake_build,$(ASAN_BUILD))
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(CTEST) $(CTEST_FLAGS)

# Every target built once without the precompiled headers (at -O0: only the compile matters), so
# that a missing #include cannot hide behind the forced include of the precompiled copy.
NOPCH_BUILD := $(BUILD)-nopch
check-includes: | $(DEPS)
	+@$(CMAKE) -S . -B $(NOPCH_BUILD) -DSPH_PRECOMPILED_HEADERS=OFF -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O0
	+@$(call cmake_build,$(NOPCH_BUILD))

# ==== 14. The benchmark: make bench (bench/README.md) ==============================================
# The race of our case III solver against the paper-style baseline at N_p = 4096 and 8192
# (binary128), ns per particle-step beside the floor, the share of RRE in every case; then
# data/timing/bench_report.txt with those results, Table 2 and the cost-to-target table.
BENCH_REPEATS := 3
BENCH_RACE    := $(TIMING)/bench.txt
BENCH_SUMMARY := $(TIMING)/bench_summary.txt
BENCH_STEADY  := $(TIMING)/bench_steady.txt
BENCH_REPORT  := $(TIMING)/bench_report.txt
bench: $(BUILT) $(TIME_TABLES) $(WP_COSTS) $(SOLVER_FILES)
	$(SPH_BENCH) race --data $(DATA) -o $(BENCH_RACE) --summary $(BENCH_SUMMARY) --repeats $(BENCH_REPEATS)
	$(SPH_BENCH) steady -o $(BENCH_STEADY)
	temp=$$(mktemp $(BENCH_REPORT).XXXXXX.tmp) && \
	{ cat $(BENCH_RACE); echo; cat $(BENCH_STEADY); echo; echo "# ---- Table 2 ($(TABLES)/table2.txt) ----"; \
	  cat $(TABLES)/table2.txt; echo; echo "# ---- Cost of reaching a target error ($(WP_COSTS)) ----"; cat $(WP_COSTS); \
	  } > "$$temp" && chmod a+r "$$temp" && mv -f "$$temp" $(BENCH_REPORT)
	@echo "make bench: results in $(BENCH_RACE) and $(BENCH_STEADY); report in $(BENCH_REPORT)"

# ==== 15. Housekeeping ================================================================================

# Committed artifacts (data/, the deterministic tables) stay; build outputs go, and so do the
# temporary files an interrupted program or recipe may have left.
clean:
	rm -rf $(BUILD) $(FUZZ_BUILD) $(ASAN_BUILD) $(NOPCH_BUILD) $(FIGURES) $(MACHINE_DEPENDENT) $(TIMING) paper/main.pdf
	find . -path ./.git -prune -o -type f \( -name '*.tmp.*' -o -name '.sphrre-*.tmp' \) -print -delete

help:
	@echo "make             set-up (Debian packages) and build into $(BUILD)/ (programs in $(BIN)/)"
	@echo "make paper       every result: $(DATA)/, $(TABLES)/, $(FIGURES)/, paper/main.pdf"
	@echo "make data        the solver levels files and rre outputs under $(DATA)/"
	@echo "make tables      $(TABLES)/: Tables 1-5, the ledger, the cross-checks, the report's numbers"
	@echo "make studies     the failure studies under $(STUDIES)/"
	@echo "make figures     $(FIGURES)/*.pdf (make $(FIGURES)/NAME.png for a preview)"
	@echo "make check       build, ctest, fuzz replay, regenerate into $(REGEN)/ and diff"
	@echo "make check-sanitize   the tests under ASan + UBSan"
	@echo "make check-includes   build everything without the precompiled headers (in $(NOPCH_BUILD)/)"
	@echo "make bench       the benchmark (machine-dependent; $(TIMING)/bench_report.txt)"
	@echo "make deps        check (and as root install) the Debian packages"
	@echo "make readme      refresh the quotes of generated results in README.md"
	@echo "make clean       remove $(BUILD)/ and the uncommitted outputs"
