# Thin wrapper over CMake. Every target first installs missing Debian packages (scripts/setup-deps.sh).
#   make demo            the main job: blocksim study diagrams/puma560/paper_study.yaml (QUICK=1: --quick)
#   make test            every test, Release build
#   make check-sanitize  every test again under AddressSanitizer + UndefinedBehaviorSanitizer
#   make fuzz            libFuzzer over every input format (FUZZ_SECONDS, default 60, split among them)
#   make bench           the benchmarks (builds them into the same Release folder)
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
CMAKE_GEN  := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")

.PHONY: all deps build blocksim demo test check-sanitize bench clean format fuzz

all: build

deps:
	@scripts/setup-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	@cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

blocksim: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target blocksim

demo: blocksim
	@scripts/demo.sh $(BUILD)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

$(ASAN_BUILD)/CMakeCache.txt: | deps
	@cmake -S . -B $(ASAN_BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
	  -DBLOCKSIM_SANITIZE=ON >/dev/null

check-sanitize: deps $(ASAN_BUILD)/CMakeCache.txt
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@cd $(ASAN_BUILD) && BLOCKSIM_SANITIZED=1 ctest --output-on-failure -j $(JOBS)

bench: deps $(BUILD)/CMakeCache.txt
	@cmake -S . -B $(BUILD) -DBLOCKSIM_BENCH=ON >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	@scripts/bench.sh $(BUILD)

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)

# libFuzzer over the loaders of every input format (tests/fuzz/run.sh), clang build in $(FUZZ_BUILD); skipped with
# a message when clang/libFuzzer is not installed, fails on any crash.
FUZZ_BUILD   ?= build-fuzz-clang
FUZZ_SECONDS ?= 60
fuzz: deps
	@JOBS=$(JOBS) tests/fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)
