# The two README commands, and helpers. Every target installs what is missing first.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo $(if $(CI),-DSHOAL_WERROR=ON,)
SCENARIO ?=

.PHONY: all deps configure build demo test test-unit bench bench-faults format clean

all: build

deps:
	@./deploy/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# Runs the default scenario through real processes and prints the summary.
demo: build
	@$(BUILD)/bin/shoal run $(SCENARIO)

# Every test: ctest labels unit, comm, system, install, netns (network
# namespaces and tshark: root) and container (podman: root).
test: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 600

test-unit: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS) -L unit

bench: build
	@bench/run.sh $(BUILD) bench/results

# The fault matrix alone (also part of bench): bench/results/faults.{md,json}.
bench-faults: build
	@bench/faults.sh $(BUILD) bench/results

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	@rm -rf $(BUILD)
