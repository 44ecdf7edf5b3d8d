# The two README commands, and helpers. Every target installs what is missing first.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo $(if $(CI),-DSHOAL_WERROR=ON,)
SCENARIO ?=

.PHONY: all deps configure build demo test test-unit test-sanitize bench bench-faults fuzz format format-check docs-check lint clean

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

# The unit and comm tests built with ASan + UBSan in $(BUILD)-sanitize: only
# their targets are built (docs/fuzzing.md). Any report fails the test.
# new_delete_type_mismatch=0: Debian's libfastrtps itself deletes the
# StatisticsWriterImpl its RTPSWriter made with a mismatched sized delete, in
# every participant's teardown; ASan has no suppression file entry for it.
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:strict_init_order=1:detect_stack_use_after_return=1:new_delete_type_mismatch=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

test-sanitize: deps
	@cmake -S . -B $(BUILD)-sanitize $(CMAKE_FLAGS) -DSHOAL_SANITIZE=ON -DSHOAL_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(BUILD)-sanitize -j$(JOBS) --target shoal_unit_tests shoal_comm_tests \
		shoal_monitor_unit_tests
	@cd $(BUILD)-sanitize && $(SANITIZE_ENV) ctest --output-on-failure -j$(JOBS) -L 'unit|comm' \
		--timeout 600

# Every libFuzzer target for FUZZ_SECONDS (600) each, in $(BUILD)-fuzz (clang);
# writes bench/results/fuzz.md.
FUZZ_SECONDS ?= 600
fuzz: deps
	@tests/fuzz/run.sh $(BUILD)-fuzz $(FUZZ_SECONDS) bench/results/fuzz.md

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.h')

# Fails when a tracked C++ file differs from what `make format` would make of it.
format-check:
	@clang-format --dry-run -Werror $$(git ls-files '*.cpp' '*.h')

# Fails when code or docs cite a section of a docs page, by its quoted
# name, that the page does not have (tools/check_doc_refs.py).
docs-check:
	@tools/check_doc_refs.py

# The format check, the docs check, then clang-tidy (.clang-tidy: bugprone, performance, and
# no function over 120 lines) over the product's sources, not the tests. It
# needs the build for compile_commands.json and the generated IDL headers.
LINT_SOURCES = $$(git ls-files 'core/*.cpp' 'comm/*.cpp' 'node/*.cpp' 'agents/*.cpp' \
	'coordinator/*.cpp' 'simulator/*.cpp' 'monitor/*.cpp' 'launcher/*.cpp')
lint: format-check docs-check build
	@run-clang-tidy -p $(BUILD) -j$(JOBS) -quiet $(LINT_SOURCES) >$(BUILD)/lint.log 2>&1 \
		|| { sed 's/\x1b\[[0-9;]*m//g' $(BUILD)/lint.log | grep -aE '(warning|error): ' | sort -u; \
		     echo "lint: clang-tidy findings above (whole log: $(BUILD)/lint.log)"; exit 1; }
	@echo "lint: clean"

clean:
	@rm -rf $(BUILD) $(BUILD)-sanitize $(BUILD)-fuzz
