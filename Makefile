# Entry points for a new user: `make demo`, `make test`. Everything builds Release in build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build test demo bench clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

demo: build
	$(BUILD_DIR)/ics demo --out demo-out

bench: build
	$(BUILD_DIR)/benchmarks/ics_benchmarks --benchmark_min_time=0.2

clean:
	rm -rf $(BUILD_DIR)
