# Entry points for a new user: `make demo`, `make test`. Everything builds Release in build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: deps configure build test demo bench clean test-sanitize fuzz

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@bash scripts/install-deps.sh test
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

demo: build
	$(BUILD_DIR)/ics demo --out demo-out

bench: build
	$(BUILD_DIR)/benchmarks/ics_benchmarks --benchmark_min_time=0.2

# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/).
SAN_FLAGS = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
test-sanitize: deps
	@bash scripts/install-deps.sh test
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DICS_BUILD_BENCHMARKS=OFF \
	  -DICS_BUILD_PYTHON=OFF -DICS_TEST_PACKAGE=OFF -DICS_TEST_TIMEOUT=900 \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS="$(SAN_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SAN_FLAGS)" > /dev/null
	@cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

# libFuzzer (clang): each target runs FUZZ_SECONDS on a copy of its seed corpus in fuzz/corpus/.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS = scene plan kernel certify
fuzz: deps
	@bash scripts/install-deps.sh fuzz
	@cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DICS_BUILD_FUZZERS=ON -DICS_BUILD_TESTS=OFF \
	  -DICS_BUILD_BENCHMARKS=OFF -DICS_BUILD_APPS=OFF -DICS_BUILD_PYTHON=OFF \
	  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" > /dev/null
	@cmake --build build-fuzz -j $(JOBS)
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p build-fuzz/corpus-$$t && cp fuzz/corpus/$$t/* build-fuzz/corpus-$$t/ && \
	  (cd build-fuzz && ./fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=20 -rss_limit_mb=4096 \
	     -print_final_stats=1 corpus-$$t > fuzz-$$t.log 2>&1); status=$$?; \
	  tail -3 build-fuzz/fuzz-$$t.log; \
	  if [ $$status -ne 0 ]; then echo "fuzz_$$t FAILED (see build-fuzz/fuzz-$$t.log)"; exit 1; fi; \
	  echo "fuzz_$$t: $(FUZZ_SECONDS) s without a crash"; \
	done

clean:
	rm -rf $(BUILD_DIR) build-sanitize build-fuzz
