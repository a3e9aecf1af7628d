# Same targets as ./run (which needs no make on a fresh machine).
.PHONY: all setup demo test bench maps clean
all: setup
setup demo test bench maps:
	@./run $@
clean:
	rm -rf build devel install .scratch
