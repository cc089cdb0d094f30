# The README's two commands: `make render` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
GENERATOR := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")
CMAKE_FLAGS ?=
ifeq ($(CI),true)
CMAKE_FLAGS += -DHAZE_WERROR=ON
endif

.PHONY: all setup build render test bench format clean gallery

all: build

setup:
	@bash scripts/setup.sh

$(BUILD)/CMakeCache.txt: | setup
	cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: setup $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

render: build
	@mkdir -p out
	./$(BUILD)/haze render scenes/smoky-cornell.xml -o out/smoky-cornell.exr -o out/smoky-cornell.png

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	./$(BUILD)/bench/haze_bench

# The seed's scenes at equal time: docs/gallery/ and the table in docs/results.md (long:
# about an hour on 2 cores; see bench/gallery.sh for its settings).
gallery: build
	bench/gallery.sh

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD)
