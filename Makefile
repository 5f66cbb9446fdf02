# mobman: FMI 2.0 co-simulation units for a mobile manipulator.
# `make demo` builds and runs the paper's scenario; `make test` runs every check.

CARGO ?= cargo

.PHONY: all demo test lint cargo-test bench clean

all: demo

## Build in release mode and run the paper's closed-loop scenario (exact and 3-5 % errors).
demo:
	$(CARGO) run --release -q -p mobman-model --example paper

## Everything CI runs: formatting, lints, all tests.
test: lint cargo-test

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --release -- -D warnings

cargo-test:
	$(CARGO) test --workspace --release

## Criterion benchmarks of the model crate (figures only, no assertions).
bench:
	$(CARGO) bench -p mobman-model

clean:
	$(CARGO) clean
	rm -rf dist out
