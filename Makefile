# Two-command quick start: `make demo` and `make test` (README.md).
BUILD ?= build/release
CLANG_BUILD ?= build/clang
FUZZ_BUILD ?= build/fuzz
SHELL := /bin/bash
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/stand.yaml

.PHONY: deps build demo test clang-build fuzz-build test-gcc test-clang bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD) $(SCENARIO)

# clang 14 with AddressSanitizer + UndefinedBehaviorSanitizer: the whole suite
# again, and the gcc goldens' hashes bit for bit.
clang-build: deps
	@cmake -S . -B $(CLANG_BUILD) -G Ninja -DTERRACE_SANITIZE=ON \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	@cmake --build $(CLANG_BUILD) -j $(JOBS)

fuzz-build: deps
	@cmake -S . -B $(FUZZ_BUILD) -G Ninja -DTERRACE_FUZZ=ON \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS)

test-gcc: build fuzz-build
	@cmake -S . -B $(BUILD) -DTERRACE_FUZZ_DIR=$(abspath $(FUZZ_BUILD)) >/dev/null
	@echo "== gcc Release build: the whole suite"
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-clang: clang-build
	@echo "== clang ASan+UBSan build: the whole suite, goldens bit for bit"
	@. tests/sanitizer/env.sh && cd $(CLANG_BUILD) && ctest --output-on-failure -j $(JOBS)

test: test-gcc test-clang

bench: build
	@bash bench/run.sh $(BUILD)

clean:
	rm -rf build
