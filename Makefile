# tpn: `make run` and `make test` set everything up on a fresh Debian 12 machine.
#   make run            install missing packages, build (Release), run the default case: the
#                       standard case (Table 4.1) on the quick preset, ≈ 1 minute on 2 cores
#   make test           same set-up, then the whole test suite (ctest)
#   make bench          same set-up, then the benchmarks in bench/
#   make test-sanitize  the test suite built with -fsanitize=address,undefined (build-sanitize/)
#   make fuzz           the readers of user files under libFuzzer (clang, build-fuzz/), each for
#                       FUZZ_SECONDS (60); what it finds goes to build-fuzz/fuzz-artifacts/
#   make format         clang-format every source file in place
JOBS  ?= $(shell nproc)
BUILD ?= build
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := case_toml tire_toml study_toml footprint_csv record_csv wav
DEFAULT_CASE := data/cases/standard_70kmh.toml

.PHONY: all deps configure build run test bench test-sanitize fuzz format clean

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

test-sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Debug -DTPN_SANITIZE=address,undefined \
	  -DTPN_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	@cd $(SANITIZE_BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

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
	@rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD)
