# The two commands of the README. Everything else lives in CMake.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

# A compiler cache when one is installed (scripts/setup.sh installs ccache): rebuilds, the sanitizer
# builds that `make test` makes (build/fuzz, build/tsan) and fresh clones of the same sources reuse
# earlier compilations. Paths are rewritten relative to the clone, so clones at other paths hit too.
ifneq ($(shell command -v ccache 2>/dev/null),)
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := true
CMAKE_FLAGS += -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
endif

.PHONY: run test test-sanitize setup configure build bench clean

run: build
	@mkdir -p out
	@$(BUILD)/bin/glint render -o out/default.png
	@echo "$(CURDIR)/out/default.png"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# ASan+UBSan (build-asan, whole suite) and TSan (build-tsan, unit + robustness at 4 threads).
test-sanitize: setup
	./scripts/sanitize.sh

setup:
	@./scripts/setup.sh

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

bench: build
	./bench/run

clean:
	rm -rf $(BUILD)
