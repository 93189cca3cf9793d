# Two-command quick start: `make demo` and `make test` (README.md).
BUILD ?= build/release
FUZZ_BUILD ?= build/fuzz
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/stand.yaml

.PHONY: deps build demo test fuzz-build bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD) $(SCENARIO)

fuzz-build: deps
	@cmake -S . -B $(FUZZ_BUILD) -G Ninja -DTERRACE_FUZZ=ON \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS)

test: build fuzz-build
	@cmake -S . -B $(BUILD) -DTERRACE_FUZZ_DIR=$(abspath $(FUZZ_BUILD)) >/dev/null
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@bash bench/run.sh $(BUILD)

clean:
	rm -rf build
