# Thin wrapper: every target installs what is missing, configures and builds.
#   make run   - build and launch the app
#   make test  - build and run every test (what CI runs)
#   make bench - build and run the benchmarks
#   make bench-peers - the cut benchmark beside CGAL clip and Blender bisect + fill
#   make fuzz  - build the libFuzzer targets (clang) and run each FUZZ_SECONDS
JOBS ?= $(shell nproc)
BUILD := build/default
SANITIZE_BUILD := build/sanitize
FUZZ_BUILD := build/fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := fuzz_mesh_blob fuzz_composition fuzz_cut_spec fuzz_gui_script fuzz_import

.PHONY: deps build run test test-sanitize bench bench-peers fuzz clean

deps:
	@scripts/install-deps.sh

build: deps
	@cmake --preset default >/dev/null
	@cmake --build --preset default -j $(JOBS)

run: build
	$(BUILD)/app/archcollage $(ARGS)

test: build
	@scripts/run-tests.sh $(BUILD)

test-sanitize: deps
	@cmake --preset sanitize >/dev/null
	@cmake --build --preset sanitize -j $(JOBS) --target tools_tests app_tests content_tests
	@scripts/run-tests.sh $(SANITIZE_BUILD) -L unit

bench: build
	@cmake --build --preset default -j $(JOBS) --target archcollage_bench
	$(BUILD)/tests/archcollage_bench $(ARGS)

bench-peers: build
	@cmake --build --preset default -j $(JOBS) --target archcollage_bench
	scripts/bench-cut-peers.sh $(BUILD)

# New inputs go to build/fuzz/corpus/NAME (the seeds in fuzz/corpus/NAME stay
# as committed), crashes to build/fuzz/findings/; the run fails on a finding.
fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS) --target $(FUZZ_TARGETS)
	@scripts/run-fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

clean:
	rm -rf build
