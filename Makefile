# tpn: `make run` and `make test` set everything up on a fresh Debian 12 machine.
#   make run            install missing packages, build (Release), run the default case: the
#                       standard case (Table 4.1) on the quick preset, ≈ 1 minute on 2 cores
#   make test           same set-up, then the whole test suite (ctest)
#   make bench          same set-up, then the benchmarks in bench/
#   make test-sanitize  make test-asan, then make test-tsan (.ci/run calls it after make test)
#   make test-asan      the test suite built with -fsanitize=address,undefined (build-asan/)
#   make test-tsan      the unit tests of the parallel code built with -fsanitize=thread, against
#                       a oneTBB built the same way (build-tsan/)
#   make fuzz           the readers of user files under libFuzzer (clang, build-fuzz/), each for
#                       FUZZ_SECONDS (60); what it finds goes to build-fuzz/fuzz-artifacts/
#   make format         clang-format every source file in place
JOBS  ?= $(shell nproc)
BUILD ?= build
ASAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := case_toml tire_toml study_toml footprint_csv record_csv wav
DEFAULT_CASE := data/cases/standard_70kmh.toml

.PHONY: all deps configure build run test bench test-sanitize test-asan test-tsan fuzz format clean

all: build

deps:
	@bash tools/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	@$(BUILD)/tools/tpn/tpn run $(DEFAULT_CASE) --preset quick --spl-map --out $(BUILD)/results/standard_70kmh

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

bench: build
	@for b in $(BUILD)/bench/bench_*; do [ -x "$$b" ] && "$$b" || exit 1; done

# The sanitizer builds compile with -O1 and line tables (-g1), with assertions on: -O0 makes Eigen
# too slow for the suite, and -g1 is enough for the reports' file:line. The tests that take 5 s
# or more in Release skip themselves under the sanitizers (tests/support/sanitizers.hpp).
SANITIZER_CMAKE := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DTPN_BUILD_BENCH=OFF
# UBSan's alignment and null checks guard every member access of Eigen's fixed-size matrices and
# slow that code down 1.7 times more; x86-64 does not fault on misaligned doubles, and a null
# dereference still stops the test with ASan's SEGV report and stack, so these two are left out.
ASAN_CXX_FLAGS := -fno-sanitize=alignment,null

test-sanitize: test-asan test-tsan

test-asan: deps
	@cmake -S . -B $(ASAN_BUILD) $(SANITIZER_CMAKE) -DTPN_SANITIZE=address,undefined \
	  -DCMAKE_CXX_FLAGS="$(ASAN_CXX_FLAGS)" >/dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/support/lsan_suppressions.txt \
	  ctest --output-on-failure -j $(JOBS) --timeout 900

test-tsan: deps
	@bash tools/install_deps.sh tsan
	@bash tools/build_tsan_onetbb.sh $(CURDIR)/$(TSAN_BUILD)/onetbb
	@cmake -S . -B $(TSAN_BUILD) $(SANITIZER_CMAKE) -DTPN_SANITIZE=thread \
	  -DTBB_DIR=$(CURDIR)/$(TSAN_BUILD)/onetbb/lib/cmake/TBB >/dev/null
	@cmake --build $(TSAN_BUILD) -j $(JOBS) --target parallel_unit_tests
	@cd $(TSAN_BUILD) && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 900 -L parallel

fuzz:
	@bash tools/install_deps.sh fuzz
	@cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DTPN_FUZZ=ON -DTPN_SANITIZE=address,undefined,fuzzer-no-link -DTPN_WITH_MPI=OFF \
	  -DTPN_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	@bash tools/run_fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD) $(FUZZ_BUILD)
