# Thin wrapper: every target installs what is missing, configures and builds.
#   make run   - build and launch the app
#   make test  - build and run every test (what CI runs)
#   make bench - build and run the benchmarks
#   make bench-peers - the cut benchmark beside CGAL clip and Blender bisect + fill
JOBS ?= $(shell nproc)
BUILD := build/default
SANITIZE_BUILD := build/sanitize

.PHONY: deps build run test test-sanitize bench bench-peers clean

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

clean:
	rm -rf build
