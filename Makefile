# Thin wrapper over CMake. `make` configures and builds into build/ (it installs
# nothing); `make deps` installs the missing Debian packages and builds Simbody from
# Debian's source once per machine; `make test` and `make figures` do both first.

BUILD      ?= build
BUILD_ASAN ?= build-asan
JOBS       ?= 2

DEBIAN_PACKAGES := libsimbody-dev libsuitesparse-dev gnuplot-nox libinih-dev \
                   libgsl-dev liblapacke-dev libmujoco-dev cmake g++ pkg-config \
                   python3 perl parallel dpkg-dev

# Which Simbody: `source` (the default) is Debian's own source package built with
# NDEBUG, as Simbody's CMake builds it by default, once per machine into a prefix outside
# the clone (experiments/scripts/simbody_source.sh; about 5 minutes on 2 cores): the same
# trajectories 1.8 times as fast. `debian` is Debian's libsimbody-dev, built without
# NDEBUG; it is also what the build uses while the source build is missing or failed.
SIMBODY ?= source
SIMBODY_SOURCE := experiments/scripts/simbody_source.sh
ifeq ($(SIMBODY),source)
simbody_prefix = $(shell bash $(SIMBODY_SOURCE) --prefix 2>/dev/null)
simbody_flags = $(if $(wildcard $(simbody_prefix)/horse-simbody.txt),-DSimbody_DIR=$(simbody_prefix)/lib/cmake/simbody,-USimbody_DIR)
else ifeq ($(SIMBODY),debian)
simbody_flags = -USimbody_DIR
else
$(error SIMBODY=$(SIMBODY): it is source or debian)
endif
# -DHORSE_WERROR=ON and the like.
CMAKE_FLAGS ?=

# The report (make paper): pdflatex with booktabs, longtable, hyperref, installed
# without their recommended packages (about 265 MB on Debian 12).
PAPER_PACKAGES := texlive-latex-base texlive-latex-recommended
# Where make figures writes and make paper reads the figures and tables.
FIGURES_OUT ?= figures/out
# The gait table of the figures, the bands and the regression reference: the
# soft-neck table, which reaches all nine of the paper's speeds (docs/search.md;
# experiments/scripts/figure_gaits.sh and CMakeLists.txt name the same).
GAIT_TABLE ?= experiments/gaits/soft-neck

.PHONY: all build deps packages simbody test asan figures bench gaits clean paper paper-deps

all: build

build:
	cmake -S . -B $(BUILD) $(simbody_flags) $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j$(JOBS)
	@echo "build: $(BUILD)/horse on $$(cat $(BUILD)/simbody.txt)"

deps: packages
ifeq ($(SIMBODY),source)
	@$(MAKE) --no-print-directory simbody
endif

# Debian's source built once; where that fails (no network, no compiler) the build
# goes on with Debian's library, and says so.
simbody:
	@bash $(SIMBODY_SOURCE) >/dev/null || \
	    echo "deps: the Simbody source build failed; building with Debian's libsimbody-dev (log: $$(bash $(SIMBODY_SOURCE) --prefix).log)"

# Install only the packages that are missing; sudo only when not root.
packages:
	@missing=""; \
	for p in $(DEBIAN_PACKAGES); do \
	    if ! dpkg-query -W -f='$${Status}' "$$p" 2>/dev/null | grep -q 'install ok installed'; then \
	        missing="$$missing $$p"; \
	    fi; \
	done; \
	if [ -z "$$missing" ]; then \
	    echo "deps: all Debian packages present ($(DEBIAN_PACKAGES))"; \
	else \
	    if [ "$$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi; \
	    echo "deps: missing:$$missing"; \
	    echo "deps: $${sudo:+$$sudo }apt-get update"; \
	    $$sudo apt-get update || exit 1; \
	    echo "deps: $${sudo:+$$sudo }apt-get install -y $(APT_FLAGS)$$missing"; \
	    DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y $(APT_FLAGS) $$missing || exit 1; \
	fi

test: deps
	@$(MAKE) --no-print-directory build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# AddressSanitizer + UBSan build in its own directory, then its tests.
asan: deps
	cmake -S . -B $(BUILD_ASAN) -DHORSE_SANITIZE=ON $(simbody_flags) $(CMAKE_FLAGS)
	cmake --build $(BUILD_ASAN) -j$(JOBS)
	ctest --test-dir $(BUILD_ASAN) --output-on-failure -j$(JOBS)

figures: deps
	@$(MAKE) --no-print-directory build
	HORSE=$(BUILD)/horse GAIT_DIR=$(GAIT_TABLE) OUT=$(FIGURES_OUT) bash experiments/scripts/figures.sh

# BENCH_GAIT: the gallop timed (the paper names 6.8 m/s); BENCH_FLAGS=--figures also
# times experiments/scripts/figures.sh --force (long: it redoes every figure).
BENCH_GAIT ?= $(GAIT_TABLE)/gallop-6.8.ini
BENCH_FLAGS ?=
bench: all
	$(BUILD)/horse bench $(BENCH_GAIT) --all $(BENCH_FLAGS) --json-out $(BUILD)/bench.json

# tests/reference/results.csv, what test_regression checks: the gait metrics and
# energy residual of every committed gait with tolerances (docs/regression.md).
# Rerun it after a deliberate change of the model, the numerics or the gaits.
REFERENCE_GAITS ?= $(sort $(wildcard $(GAIT_TABLE)/gallop-*.ini))
REFERENCE_RESULTS ?= tests/reference/results.csv
.PHONY: reference
reference: all
	$(BUILD)/horse regress --write $(REFERENCE_RESULTS) $(REFERENCE_GAITS)

# The gait search at every speed of the paper (hours; resumable: rerun it to
# continue), then the soft-neck table searched from it (experiments/gaits/soft-neck,
# about an hour). Never part of test or figures. See docs/search.md.
gaits: all
	HORSE=$(BUILD)/horse bash experiments/scripts/gaits.sh
	HORSE=$(BUILD)/horse bash experiments/scripts/gaits_soft_neck.sh

# The fastest gallop (the paper's footnote 6): the table's 7.8 m/s gait
# searched on at 8.0, 8.2, ... m/s until no gait passes or an aerial phase opens
# between the hind and fore contacts (experiments/gaits/fastest/, docs/search.md).
# Resumable; not part of test or figures, which plot its committed summary.csv.
# The gait table on ground with friction (ground.mu = 0.8), searched for feet that
# meet the ground at its speed (experiments/scripts/gaits_friction.sh, docs/search.md).
# Hours; resumable from the checkpoints beside the gaits. Not part of test or figures.
.PHONY: gaits-friction
gaits-friction: all
	HORSE=$(BUILD)/horse bash experiments/scripts/gaits_friction.sh

.PHONY: fastest
fastest: all
	HORSE=$(BUILD)/horse bash experiments/scripts/fastest_gallop.sh

# The period-1 gallop followed across speed (pseudo-arclength continuation,
# docs/orbit.md): experiments/continuation/gallop-branch.csv, which make figures
# plots. About an hour; resumable (rerun it to continue an interrupted branch).
# It follows the paper-valued table's family (experiments/gaits), not the gait
# table's: from 6.8 m/s the soft-neck family's first step already changes a footfall's
# order (docs/orbit.md, "Continuation across speed").
CONTINUATION_GAITS ?= $(sort $(wildcard experiments/gaits/gallop-*.ini))
CONTINUATION_BRANCH ?= experiments/continuation/gallop-branch.csv
.PHONY: continuation
continuation: all
	$(BUILD)/horse continue $(CONTINUATION_GAITS) --from 5.2 --to 7.8 --points 40 \
	    --out $(CONTINUATION_BRANCH) $(if $(wildcard $(CONTINUATION_BRANCH)),--resume)

# The branch's multipliers checked (docs/orbit.md, "Are the branch's multipliers
# numerical?"): at each point of CONTINUATION_VERIFY_POINTS (empty: all) the monodromy
# matrix again at FD steps 1e-5, 1e-4 and 1e-6 (accuracy 1e-8) and 1e-5 at 1e-10,
# without Newton, and the leading multipliers fitted to 40 simulated strides after two
# disturbances; into experiments/continuation/gallop-branch-verified.csv, which make
# figures draws. Each point is a job (about 2 minutes of one core;
# experiments/scripts/continuation_verify.sh): JOBS at a time, HORSE_JOBS_ON spreads
# them; resumable (points already done are kept).
CONTINUATION_VERIFIED ?= experiments/continuation/gallop-branch-verified.csv
CONTINUATION_VERIFY_POINTS ?=
.PHONY: continuation-verify
continuation-verify: all
	HORSE=$(BUILD)/horse BRANCH=$(CONTINUATION_BRANCH) VERIFIED=$(CONTINUATION_VERIFIED) \
	    POINTS=$(CONTINUATION_VERIFY_POINTS) \
	    bash experiments/scripts/continuation_verify.sh $(CONTINUATION_GAITS)

# Where the verified branch crosses |multiplier| = 1, to 0.02 m/s: the multiplier fitted to
# simulated strides of the family's cycle at each U of a grid around the crossings that
# continuation-verify brackets (experiments/scripts/crossing_scan.sh; about 25 s of one
# core a speed; resumable), into experiments/continuation/gallop-crossings.csv.
CONTINUATION_CROSSINGS_U ?= 6.18 6.20 6.22 6.24 6.26 6.28 6.30 6.42 6.44 6.46 6.48 6.50 6.52 \
                            6.72 6.74 6.76 6.78 6.80 6.82
.PHONY: continuation-crossings
continuation-crossings: all
	HORSE=$(BUILD)/horse OUT=experiments/continuation/gallop-crossings.csv \
	    bash experiments/scripts/crossing_scan.sh $(CONTINUATION_CROSSINGS_U)

# The branch points continuation-verify could not verify, and the speeds around point 18,
# estimated again after settling onto the cycle (horse scan at the family's own k_neck,
# experiments/scripts/settle_scan.sh; about 80 s of one core an item; resumable), into
# experiments/continuation/gallop-branch-settled.csv, which fig_continuation draws.
CONTINUATION_SETTLE ?= point-18 point-23 point-24 point-25 point-26 point-27 point-28 point-29 \
                       point-30 u-6.54 u-6.56 u-6.58 u-6.60 u-6.62 u-6.64 u-6.66 u-6.68 u-6.70
.PHONY: continuation-settle
continuation-settle: all
	HORSE=$(BUILD)/horse BRANCH=$(CONTINUATION_BRANCH) \
	    bash experiments/scripts/settle_scan.sh $(CONTINUATION_SETTLE)

# The soft-neck table's family at every 0.1 m/s (docs/orbit.md, "A family of gallops"):
# a chain of local refinements from 5.0 to 7.8 m/s, each speed seeded by its neighbours
# (experiments/scripts/family_chain.sh; a local search where the interpolated unknowns do
# not hold), into experiments/gaits/soft-neck-family/ (the table's gaits linked in).
# Sequential, resumable; about half an hour on 2 cores.
.PHONY: family-soft-neck
family-soft-neck: all
	HORSE=$(BUILD)/horse TABLE=experiments/gaits/soft-neck FAMILY=experiments/gaits/soft-neck-family \
	    bash experiments/scripts/family_chain.sh

# That family's period-1 branch (as make continuation), and each of its points settled
# onto the cycle and estimated twice from simulation (as make continuation-settle), which
# fig_continuation_soft_neck draws and horse gait --family soft-neck reads.
SOFT_FAMILY ?= experiments/gaits/soft-neck-family
SOFT_BRANCH ?= experiments/continuation/soft-neck-branch.csv
SOFT_SETTLED ?= experiments/continuation/soft-neck-branch-settled.csv
.PHONY: continuation-soft-neck
continuation-soft-neck: all
	$(BUILD)/horse continue $(sort $(wildcard $(SOFT_FAMILY)/gallop-*.ini)) --from 5.0 --to 7.8 \
	    --out $(SOFT_BRANCH) $(if $(wildcard $(SOFT_BRANCH)),--resume)
	HORSE=$(BUILD)/horse BRANCH=$(SOFT_BRANCH) TABLE=$(SOFT_FAMILY) OUT=$(SOFT_SETTLED) \
	    bash experiments/scripts/settle_scan.sh \
	    $$(awk -F, '/^#/ { next } h++ { printf "point-%s ", $$1 }' $(SOFT_BRANCH))

# Where in (speed, stance neck spring) the period-1 gallop is stable (docs/orbit.md, "The
# stability map"): for each column, a speed of the paper-valued family (its cycle from
# horse gait --unverified) or a gait of a table, horse scan moves controller.k_neck over
# 300-1200 N m/rad (steps of 100, boundaries bisected to +-25) and fits the leading
# multiplier to simulated strides twice; each column is a job (7-17 minutes on a shared 2-core machine;
# experiments/scripts/stability_map.sh: JOBS at a time, HORSE_JOBS_ON spreads them;
# resumable). Into experiments/continuation/stability-map-{paper,soft-neck}.csv and their
# -boundary.csv, which make figures draws (fig_stability_map).
# The committed maps hold these columns; add speeds (or gait files) to map more.
STABILITY_MAP_PAPER ?= experiments/gaits/gallop-5.0.ini 5.2 5.4 5.6 5.8 6.0 6.2 6.4 6.6 6.8 7.0 7.2 \
                       experiments/gaits/gallop-7.4.ini experiments/gaits/gallop-7.6.ini
STABILITY_MAP_SOFT ?= $(foreach u,5.0 5.2 5.6 6.0 6.4 6.8 7.2 7.4 7.6 7.8,experiments/gaits/soft-neck/gallop-$(u).ini)
.PHONY: stability-map
stability-map: all
	HORSE=$(BUILD)/horse OUT=experiments/continuation/stability-map-paper.csv \
	    bash experiments/scripts/stability_map.sh $(STABILITY_MAP_PAPER)
	HORSE=$(BUILD)/horse OUT=experiments/continuation/stability-map-soft-neck.csv \
	    bash experiments/scripts/stability_map.sh $(STABILITY_MAP_SOFT)
	for m in paper soft-neck; do \
	    bash experiments/scripts/stability_boundary.sh experiments/continuation/stability-map-$$m.csv \
	        > experiments/continuation/stability-map-$$m-boundary.csv.tmp && \
	    mv experiments/continuation/stability-map-$$m-boundary.csv.tmp \
	        experiments/continuation/stability-map-$$m-boundary.csv || exit 1; \
	done

# Robustness along the paper-valued family (docs/figures.md, "Robustness along the
# branch"): the four searches of fig_robustness (horse cut: stiffness cut, push, pull, step)
# at speeds of the family's verified stable range (gaits from horse gait) and at the
# table's own gaits; each item a job (about 25 s of one core;
# experiments/scripts/robustness_branch.sh; resumable), into
# experiments/continuation/robustness-branch-paper.csv, which fig_robustness draws; and
# at the soft-neck family's 29 members (make family-soft-neck), each from its own start,
# into experiments/continuation/robustness-family-soft-neck.csv.
ROBUSTNESS_BRANCH_ITEMS ?= $(foreach u,5.20 5.25 5.30 5.35 5.40 5.45 5.50 5.55 5.60 5.65 5.70 \
                              5.75 5.80 5.85 5.90 5.95 6.00 6.05 6.10 6.15 6.68 6.72,u-$(u)) \
                          $(CONTINUATION_GAITS)
.PHONY: robustness-branch
robustness-branch: all
	HORSE=$(BUILD)/horse OUT=experiments/continuation/robustness-branch-paper.csv \
	    bash experiments/scripts/robustness_branch.sh $(ROBUSTNESS_BRANCH_ITEMS)
	HORSE=$(BUILD)/horse OUT=experiments/continuation/robustness-family-soft-neck.csv \
	    bash experiments/scripts/robustness_branch.sh $(sort $(wildcard $(SOFT_FAMILY)/gallop-*.ini))

# Two verdicts for every gait of a table (#36's robust verdicts): horse check's trend p
# in both windows, marked borderline within a factor 2 of 0.05, beside the leading
# multiplier of the gait's cycle from simulation (horse scan at its own k_neck);
# experiments/scripts/gait_verdicts.sh, a job a gait (about a minute of one core),
# resumable. VERDICT_TABLE names the output's suffix.
VERDICT_TABLE ?= friction
VERDICT_GAITS ?= $(sort $(wildcard experiments/gaits/$(VERDICT_TABLE)/gallop-*.ini))
.PHONY: gait-verdicts
gait-verdicts: all
	HORSE=$(BUILD)/horse OUT=experiments/continuation/verdicts-$(VERDICT_TABLE).csv \
	    bash experiments/scripts/gait_verdicts.sh $(VERDICT_GAITS)

# The reproduction report, paper/reproduction.pdf, from paper/reproduction.tex and the
# figures and tables of make figures (FIGURES_OUT). See paper/README.md.
paper-deps:
	@$(MAKE) --no-print-directory packages DEBIAN_PACKAGES="$(PAPER_PACKAGES)" \
	    APT_FLAGS=--no-install-recommends

paper: paper-deps figures
	HORSE=$(BUILD)/horse GAIT_DIR=$(GAIT_TABLE) FIGURES_OUT=$(FIGURES_OUT) bash paper/build.sh

# The lab (paper/lab/README.md): make lab regenerates the handout's pictures
# (paper/lab/img/, from runs in paper/lab/build/; under a minute); make lab-check
# ANSWERS=FILE checks a student's answers; make lab-key reruns the worked solutions
# (paper/lab/scratch/solutions/) and rewrites the key's expected values from them.
# None of them installs anything: they need a built build/horse.
ANSWERS ?=
.PHONY: lab lab-check lab-key
lab:
	HORSE=$(BUILD)/horse sh paper/lab/pictures.sh
lab-check:
	@$(if $(ANSWERS),sh paper/lab/check.sh $(ANSWERS),echo "usage: make lab-check ANSWERS=FILE (the filled-in copy of paper/lab/answers.txt)" >&2; exit 2)
lab-key:
	HORSE=$(BUILD)/horse sh paper/lab/solutions/solve.sh paper/lab/scratch/solutions
	sh paper/lab/solutions/update_key.sh paper/lab/scratch/solutions/solution.txt

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) paper/build
