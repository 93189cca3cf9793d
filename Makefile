# Two-command quick start: `make demo` and `make test` (README.md).
BUILD ?= build/release
CLANG_BUILD ?= build/clang
SHELL := /bin/bash
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/faults/camera_dropout.yaml

.PHONY: deps build demo test check clang-build test-gcc test-clang bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD) $(SCENARIO)

# clang 14 with AddressSanitizer + UndefinedBehaviorSanitizer: the suite again
# (without the GCC_ONLY tests, which judge what no sanitizer
# changes), the gcc goldens' hashes bit for bit, and the libFuzzer targets.
clang-build: deps
	@cmake -S . -B $(CLANG_BUILD) -G Ninja -DTERRACE_SANITIZE=ON \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	@cmake --build $(CLANG_BUILD) -j $(JOBS)

test-gcc: build
	@echo "== gcc Release build: the whole suite"
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-clang: clang-build
	@echo "== clang ASan+UBSan build: the suite (less the GCC_ONLY tests), goldens bit for bit"
	@. tests/sanitizer/env.sh && cd $(CLANG_BUILD) && ctest --output-on-failure -j $(JOBS)

# `make test`: the gcc Release build (the one that makes the goldens) and the
# whole suite, in at most 15 minutes from a fresh clone without a compiler cache
# on 2 cores (docs/BENCHMARKS.md). `make test-clang` is the second build and its
# suite; `make check` (CI's .ci/run) is both.
test: test-gcc

check: test test-clang

bench: build
	@cmake --build $(BUILD) -j $(JOBS) --target benches
	@bash bench/run.sh $(BUILD)

clean:
	rm -rf build
