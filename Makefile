# Thin wrapper over CMake. `make` installs missing Debian packages (deps),
# configures and builds into build/; `make test` also runs ctest.

BUILD      ?= build
BUILD_ASAN ?= build-asan
JOBS       ?= 2

DEBIAN_PACKAGES := libsimbody-dev libsuitesparse-dev gnuplot-nox libinih-dev \
                   libgsl-dev liblapacke-dev cmake g++ pkg-config

.PHONY: all deps test asan figures bench gaits clean

all: deps
	cmake -S . -B $(BUILD)
	cmake --build $(BUILD) -j$(JOBS)

# Install only the packages that are missing; sudo only when not root.
deps:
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
	    echo "deps: $${sudo:+$$sudo }apt-get install -y$$missing"; \
	    DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y $$missing || exit 1; \
	fi

test: all
	ctest --test-dir $(BUILD) --output-on-failure

# AddressSanitizer + UBSan build in its own directory, then its tests.
asan: deps
	cmake -S . -B $(BUILD_ASAN) -DHORSE_SANITIZE=ON
	cmake --build $(BUILD_ASAN) -j$(JOBS)
	ctest --test-dir $(BUILD_ASAN) --output-on-failure

figures: all
	@if [ -f experiments/figures.sh ]; then \
	    bash experiments/figures.sh; \
	else \
	    echo "figures: no figure exists yet (experiments/figures.sh is not written); nothing was made"; \
	fi

bench: all
	$(BUILD)/horse bench --json-out $(BUILD)/bench.json

# The gait search at every speed of the paper (hours; resumable: rerun it to
# continue). Never part of test or figures. See docs/search.md.
gaits: all
	HORSE=$(BUILD)/horse bash experiments/gaits.sh

clean:
	rm -rf $(BUILD) $(BUILD_ASAN)
