# Front door of the workspace. Every target sets up (installs missing Debian packages, builds) first.
.PHONY: all setup build demo test bench maps clean

all: build

setup build:
	@scripts/setup

demo: setup
	@scripts/demo

test: setup
	@scripts/run_tests

bench: setup
	@scripts/bench

maps: setup
	@scripts/make_maps

clean:
	rm -rf build devel install .scratch
