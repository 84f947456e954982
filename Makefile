# boidloop: `make run` runs the default simulation, `make test` runs every test. Both install the
# missing Debian packages (scripts/install-deps) and build first.

PRESET ?= release
BUILD := build/$(PRESET)
OUT ?= runs/default
JOBS ?= $(shell nproc)

.PHONY: all deps configure build run test bench format format-check clean

all: build

deps:
	bash scripts/install-deps

configure: deps
	cmake --preset $(PRESET)

build: configure
	cmake --build --preset $(PRESET) -j $(JOBS)

run: build
	$(BUILD)/boidloop run --out $(OUT) --overwrite

test: build format-check
	ctest --preset $(PRESET) -j $(JOBS)

bench: build
	$(BUILD)/bench/step_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

SOURCES = $(shell git ls-files '*.cpp' '*.hpp' 2>/dev/null)

format:
	clang-format -i $(SOURCES)

format-check:
	clang-format --dry-run --Werror $(SOURCES)

clean:
	rm -rf build
